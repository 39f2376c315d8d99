// How a NiTE user tracker errs, per sensor and frame, for each person in its view. It sees only
// the truth, the sensor's pose and the sensor's own depth render of everyone (for occlusion),
// never the fusion.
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
// With several people (each tracked on its own, with errors of its own):
//  * user ids are the sensor's own: numbered in the order the sensor meets people (nearest first
//    among those met in the same frame), so the same person's id differs between sensors; a
//    person lost and found again gets a new id, and ids are not reused soon (1..255, cycling);
//  * a person hidden behind another loses the hidden joints (as for self-occlusion) and, when
//    mostly hidden for a while, the tracking;
//  * two people close together may merge into one user for a while: one label on both, one
//    skeleton, of the more visible one pulled towards the other; the other's id is lost;
//  * a person who enters the scene is tracked only after a detection delay (NiTE needs a few
//    frames to segment a new user and fit its skeleton); people there when the recording starts
//    are tracked at first sight (a recording starts once its subjects are tracked).
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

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
  // Several people. NiTE segments users in depth and tracks each on its own; the figures are
  // observations of NiTE 2 / OpenNI user trackers with several people, not published figures.
  double detection_delay = 1.0;         // s in view before a person who entered is tracked:
                                        // segmenting a new user and fitting its skeleton takes
                                        // NiTE some frames (0.5-2 s in practice)
  double occlusion_lost_fraction = 0.2; // 0..1: a person of whom fewer of the pixels than this
                                        // are in front of everyone else is "mostly hidden" ...
  double occlusion_lost_time = 0.3;     // s ... and loses tracking after this long so (NiTE
                                        // holds a user through a short occlusion, not a long one)
  double merge_distance = 0.5;          // m between two torsos within which the sensor may take
                                        // both people for one user (their depth blobs touch)
  double merge_rate = 0.3;              // 1/s, onsets of a merge while two people are so close
  double merge_mean_duration = 1.5;     // s, a merge ends at the rate 1 / this (and when they
                                        // move apart)
  double merge_blend = 0.3;             // 0..1, a merged user's skeleton: the more visible
                                        // person's joints moved this fraction to the other's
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

// One user of one sensor in one frame: NiTE's skeleton and its label in the user map.
struct NiteOutput {
  bool tracked = false;
  uint16_t user_id = 0;       // label of the person in this sensor's user map (its own numbering)
  core::Skeleton skeleton;    // in the sensor's optical frame (m), with confidences
  bool mirrored = false;      // left and right swapped this frame (for tests and statistics)
  std::array<bool, core::kJointCount> hidden{};  // joints hidden in the depth render
  // SIMULATION TRUTH ONLY, for tests and statistics; the fusion must never read them: which of
  // the scene's people this user is, and the one merged into it (-1: none).
  int person = 0;
  int merged_person = -1;
};

// One person as one sensor sees them in one frame, from the simulator's z-buffer of everyone.
struct PersonView {
  int person = 0;                   // the scene's index (0 .. kMaxScenePeople - 1)
  core::Skeleton truth;             // world frame
  double visible_fraction = 1.0;    // of the person's pixels when alone, those still in front
  int visible_pixels = 0;           // of the person in the z-buffer of everyone
  bool present_from_start = true;   // there when the recording began (no detection delay)
};

// What a sensor's tracker makes of a frame.
struct NiteFrame {
  std::vector<NiteOutput> users;    // the tracked users, in ascending user id
  std::vector<uint16_t> labels;     // per PersonView given: the label of its pixels in the user
                                    // map (its user id, also while its skeleton is not tracked:
                                    // NiTE segments a user before and after it has a skeleton;
                                    // a merged person's pixels carry the other's label)
};

class NiteErrorModel {
 public:
  // `seed`: this sensor's random stream; `run_seed`: shared by every sensor of a run, for the
  // bias part common to all of them.
  NiteErrorModel(const NiteErrorParams& params, const core::PinholeCamera& camera,
                 double min_range, double max_range, unsigned seed, unsigned run_seed);

  // One frame at time t (s): the people present (each person index at most once; people absent
  // from a frame have left) and this sensor's depth render of all of them.
  NiteFrame observe(double t, const std::vector<PersonView>& people, const DepthImage& depth);
  // One person alone (person 0, there from the start): its user, tracked or not.
  NiteOutput observe(double t, const core::Skeleton& truth, const DepthImage& depth);
  // The sensor's stamp for a frame captured at t: its clock offset plus jitter.
  double stamp(double t);
  double clockOffset() const { return clock_offset_; }
  uint16_t userId(int person = 0) const;  // 0 while the person is absent
  // This sensor's bias of each joint in the body frame (out, forward, up), m: fixed, common
  // and own parts summed.
  const std::array<Eigen::Vector3d, core::kJointCount>& bias() const { return bias_; }
  // Whether joint's burst covers time t for person 0 (for tests and statistics).
  bool inBurst(int joint, double t) const;

 private:
  // One person's tracking and error state in this sensor.
  struct PersonTrack {
    bool present = false;     // in the scene at the last frame
    uint16_t user_id = 0;     // its label in the user map
    bool tracked = false;
    double delay = 0.0;       // s trackable before the next acquisition
    bool trackable = false;   // in view, visible enough and not merged, since trackable_since
    double trackable_since = 0.0;
    bool occluded = false;    // mostly hidden by others since occluded_since
    double occluded_since = 0.0;
    int merged_into = -1;     // the person whose user this one is merged into
    int merged_with = -1;     // the person merged into this one's user
    bool turned_away = false;
    bool mirroring = false;
    std::array<Eigen::Vector3d, core::kJointCount> jitter;   // AR(1) state, optical frame
    std::array<Eigen::Vector3d, core::kJointCount> drift;    // hidden-joint random walk
    // Person 0 draws from the sensor's stream (so that one person's run is what it was before
    // several people existed), the others from streams of their own.
    std::mt19937 own_random;
    // Bursts draw from a stream of their own, so that the default model (without them) draws
    // from the person's stream exactly as before they existed.
    std::mt19937 burst_random;
    std::array<double, core::kJointCount> burst_end;         // s; a burst covers t < this
    std::array<Eigen::Vector3d, core::kJointCount> burst_shift;  // optical frame
    double last_time = 0.0;
    bool observed = false;    // last_time is set
  };

  bool torsoInView(const core::Skeleton& truth) const;
  // The body-frame bias rotated into this sensor's optical frame, per joint.
  std::array<Eigen::Vector3d, core::kJointCount> cameraBias(const core::Skeleton& truth) const;
  PersonTrack& track(int person);
  std::mt19937& randomOf(int person);
  uint16_t newUserId();
  // Ends merges whose people moved apart (or whose time is up) and starts new ones.
  void startMerges(double dt, const std::vector<PersonView>& people);
  void updateTracking(double t, const PersonView& view);
  // The tracked skeleton of a person (its truth, or the blend of a merged user).
  NiteOutput measure(double t, int person, const core::Skeleton& truth, const DepthImage& depth);
  void updateBursts(PersonTrack* track, double t, double dt);

  NiteErrorParams params_;
  core::PinholeCamera camera_;
  double min_range_, max_range_;
  unsigned seed_;
  std::mt19937 random_;
  double clock_offset_;
  std::array<Eigen::Vector3d, core::kJointCount> bias_;     // body frame, shared by all people
  std::vector<PersonTrack> tracks_;                         // per person index
  uint16_t next_user_id_ = 1;
  std::mt19937 merge_random_;   // merges draw only with two people close together
  double last_frame_time_ = 0.0;
  bool has_frame_ = false;
};

}  // namespace skeleton_fusion::sim
