// How a single NiTE user tracker errs, per sensor and frame. It sees only the truth, the
// sensor's pose and the sensor's own depth render (for occlusion), never the fusion.
// Every parameter is in config/nite_error_model.yaml with its unit and default; the random
// generator is seeded.
//  * jitter: Gaussian per axis, std growing with the square of the depth, temporally
//    correlated (NiTE smooths its output);
//  * outliers: a fraction of joints thrown uniformly within a cube (Kinect-class trackers'
//    joint errors are well described by a Gaussian plus uniform outliers);
//  * hidden joints (behind the body in this sensor's depth render) stick towards the nearest
//    visible joint and drift, with low confidence;
//  * the whole skeleton mirrored (left and right swapped) with a set probability while the
//    torso faces away from the sensor, decided once per time it turns away;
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
  double jitter_at_2m = 0.015;          // m, per-axis std at 2 m depth; times (z / 2 m)^2
  double jitter_correlation = 0.5;      // AR(1) coefficient of the jitter between frames, 0..1
  double outlier_probability = 0.02;    // per joint and frame
  double outlier_range = 0.3;           // m, half-size of the cube outliers fall in
  double occlusion_margin = 0.15;       // m, a joint is hidden when the surface at its pixel
                                        // is nearer than its depth minus this
  double hidden_stick_weight = 0.6;     // 0..1, pull of a hidden joint to the nearest visible one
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
// and the key for an unknown key, a non-number, or a value out of its range.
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
  NiteErrorModel(const NiteErrorParams& params, const core::PinholeCamera& camera,
                 double min_range, double max_range, unsigned seed);

  // One frame at time t (s): the truth in the world frame and this sensor's depth render.
  NiteOutput observe(double t, const core::Skeleton& truth, const DepthImage& depth);
  // The sensor's stamp for a frame captured at t: its clock offset plus jitter.
  double stamp(double t);
  double clockOffset() const { return clock_offset_; }
  uint16_t userId() const { return user_id_; }

 private:
  bool torsoInView(const core::Skeleton& truth) const;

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
};

}  // namespace skeleton_fusion::sim
