// How a single NiTE user tracker errs, per sensor and frame. It sees only the truth, the
// sensor's pose and the sensor's own depth render (for occlusion), never the fusion.
// Every parameter is in config/nite_error_model.yaml with its unit and default; the random
// generator is seeded.
//  * per-joint bias: NiTE's joint centres are not MoCap's (hips higher and wider, shoulders
//    offset); a fixed offset per joint in the body frame, plus a random part common to every
//    sensor of a run (drawn from the run seed) and one of each sensor's own (its seed);
//  * jitter: Gaussian, std growing with the square of the depth, larger along the optical
//    axis (jitter_axial_ratio), temporally correlated (NiTE smooths its output): AR(1) with a
//    per-frame coefficient or, with jitter_time_constant, exp(-dt / tau) for the real spacing;
//  * outliers: a fraction of joints thrown uniformly within a cube (Kinect-class trackers'
//    joint errors are well described by a Gaussian plus uniform outliers);
//  * bursts: a hand or foot latched onto a wrong place for 0.1-0.5 s (onsets at burst_rate);
//  * hidden joints (behind the body in this sensor's depth render) stick towards the nearest
//    visible joint and drift, a hidden limb joint collapses towards the torso, with low
//    confidence;
//  * the whole skeleton mirrored (left and right swapped) with a set probability while the
//    torso faces away from the sensor, decided once per time it turns away (probability 1:
//    every back view, as NiTE assumes a user who faces it);
//  * seen from the side, the far leg collapses onto the near one;
//  * tracking lost when the torso leaves the field of view or range, regained after a delay
//    with a new user id;
//  * a per-sensor clock offset and timestamp jitter.
#pragma once

#include <array>
#include <random>
#include <string>

#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/core/skeleton_model.h"
#include "skeleton_fusion/sim/depth_renderer.h"

namespace skeleton_fusion::sim {

struct NiteErrorParams {
  double jitter_at_2m = 0.015;          // m, std per lateral axis at 2 m depth; times (z / 2 m)^2
  double jitter_axial_ratio = 1.0;      // std along the optical axis / lateral std (>= 0)
  double jitter_correlation = 0.5;      // AR(1) coefficient of the jitter between frames, 0..1
  double jitter_time_constant = 0.0;    // s; > 0: the AR(1) coefficient is exp(-dt / this) for
                                        // frames dt apart (jitter_correlation must not be given)
  double outlier_probability = 0.02;    // per joint and frame
  double outlier_range = 0.3;           // m, half-size of the cube outliers fall in
  // Per-joint bias, in the body frame: out (away from the mid-line, to the person's left for
  // a central joint), forward (where the torso faces), up.
  double bias_hip_out = 0.0;            // m, NiTE's hips wider than MoCap's hip centres
  double bias_hip_forward = 0.0;        // m
  double bias_hip_up = 0.0;             // m, NiTE's hips higher
  double bias_shoulder_out = 0.0;       // m
  double bias_shoulder_forward = 0.0;   // m
  double bias_shoulder_up = 0.0;        // m
  double bias_common_std = 0.0;         // m, per-axis std of each joint's random offset common
                                        // to every sensor of a run (from the run seed)
  double bias_sensor_std = 0.0;         // m, per-axis std of each sensor's own offset per joint
  double bias_other_joints_ratio = 1.0; // the two stds above at joints other than hips and
                                        // shoulders, as a fraction
  double burst_rate = 0.0;              // 1/s, onsets of bursts per hand or foot
  double burst_min_duration = 0.1;      // s, a burst lasts uniform in min..max
  double burst_max_duration = 0.5;      // s
  double burst_offset = 0.3;            // m, a burst moves the joint by a length uniform in
                                        // [this / 2, this], random direction, for its duration
  double occlusion_margin = 0.15;       // m, a joint is hidden when the surface at its pixel
                                        // is nearer than its depth minus this
  double hidden_stick_weight = 0.6;     // 0..1, pull of a hidden joint to the nearest visible one
  double hidden_collapse_weight = 0.0;  // 0..1, then pull of a hidden elbow, hand, knee or foot
                                        // towards the torso (a guessed limb folds onto the body)
  double hidden_drift = 0.01;           // m per frame, random walk of a hidden joint
  double hidden_confidence = 0.5;       // NiTE's confidence of an inferred joint
  double mirror_facing_angle = 110.0;   // degrees between facing and the sensor: turned away
  double mirror_probability = 0.7;      // chance, each time the person turns away, of a swap
  double side_view_band = 20.0;         // degrees around 90: seen from the side
  double collapse_confidence = 0.5;     // confidence of the collapsed far leg
  double reacquire_delay = 1.0;         // s in view before tracking resumes, with a new id
  double clock_offset_max = 0.005;      // s, each sensor's clock offset is uniform in +-this
  double stamp_jitter = 0.001;          // s, std of each frame's stamp error
  double depth_noise_at_2m = 0.006;     // m, per-pixel depth std at 2 m; times (z / 2 m)^2
  double edge_flip_probability = 0.25;  // chance that a mask edge pixel flips (ragged edges)

  // Empty when usable, else the first bad key with its value.
  std::string validationError() const;
};

// Reads the YAML file (any subset of the keys above). Throws std::runtime_error naming the file
// and the key for an unknown key, a non-number, a value out of its range, or both
// jitter_correlation and jitter_time_constant given.
NiteErrorParams loadNiteErrorParams(const std::string& path);
NiteErrorParams parseNiteErrorParams(const std::string& yaml_text, const std::string& source);

// The NiTE skeleton of one sensor for one frame.
struct NiteOutput {
  bool tracked = false;
  uint16_t user_id = 0;       // label of the person in this sensor's user map
  core::Skeleton skeleton;    // in the sensor's optical frame (m), with confidences
  bool mirrored = false;      // left and right swapped this frame (for tests and statistics)
  std::array<bool, core::kJointCount> hidden{};  // joints hidden in the depth render
};

class NiteErrorModel {
 public:
  // `seed`: this sensor's random stream; `run_seed`: shared by every sensor of a run, for the
  // bias part common to all of them.
  NiteErrorModel(const NiteErrorParams& params, const core::PinholeCamera& camera,
                 double min_range, double max_range, unsigned seed, unsigned run_seed);

  // One frame at time t (s): the truth in the world frame and this sensor's depth render.
  NiteOutput observe(double t, const core::Skeleton& truth, const DepthImage& depth);
  // The sensor's stamp for a frame captured at t: its clock offset plus jitter.
  double stamp(double t);
  double clockOffset() const { return clock_offset_; }
  uint16_t userId() const { return user_id_; }
  // This sensor's bias of each joint in the body frame (out, forward, up), m: fixed, common
  // and own parts summed.
  const std::array<Eigen::Vector3d, core::kJointCount>& bias() const { return bias_; }
  // Whether joint's burst covers time t (for tests and statistics).
  bool inBurst(int joint, double t) const;

 private:
  bool torsoInView(const core::Skeleton& truth) const;
  // The body-frame bias rotated into this sensor's optical frame, per joint.
  std::array<Eigen::Vector3d, core::kJointCount> cameraBias(const core::Skeleton& truth) const;
  void updateBursts(double t, double dt);

  NiteErrorParams params_;
  core::PinholeCamera camera_;
  double min_range_, max_range_;
  std::mt19937 random_;
  double clock_offset_;
  uint16_t user_id_ = 1;
  bool tracked_ = false;
  bool in_view_ = false;
  double in_view_since_ = 0.0;
  bool turned_away_ = false;
  bool mirroring_ = false;
  std::array<Eigen::Vector3d, core::kJointCount> jitter_;   // AR(1) state, optical frame
  std::array<Eigen::Vector3d, core::kJointCount> drift_;    // hidden-joint random walk
  std::array<Eigen::Vector3d, core::kJointCount> bias_;     // body frame
  // Bursts and the bias draw from streams of their own, so that the default model (without
  // them) draws from random_ exactly as before they existed.
  std::mt19937 burst_random_;
  std::array<double, core::kJointCount> burst_end_;         // s; a burst covers t < this
  std::array<Eigen::Vector3d, core::kJointCount> burst_shift_;  // optical frame
  double last_time_ = 0.0;
  bool observed_ = false;   // last_time_ is set
};

}  // namespace skeleton_fusion::sim
