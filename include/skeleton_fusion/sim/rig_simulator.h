// The simulated rig: 1 to 6 people (a scene, sim/scene.h) watched by the sensors of a rig file,
// each sensor free-running at its own rate with its own clock, rendering the bodies into its
// depth image (one z-buffer for everyone, so that people hide themselves and each other),
// segmenting them into a user map with ragged edges (one label per user), and tracking them
// with the NiTE error model.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "skeleton_fusion/core/sensor_input.h"
#include "skeleton_fusion/sim/body_capsules.h"
#include "skeleton_fusion/sim/depth_renderer.h"
#include "skeleton_fusion/sim/motion.h"
#include "skeleton_fusion/sim/nite_error_model.h"
#include "skeleton_fusion/sim/rig_config.h"
#include "skeleton_fusion/sim/scene.h"

namespace skeleton_fusion::sim {

struct SimulatorOptions {
  unsigned seed = 1;
  bool depth_images = false;   // also produce each sensor's noisy depth image
  double phase_max = 0.010;    // s, each sensor's capture phase is uniform in [0, phase_max)
  BodyCapsuleRadii radii;      // the simulated body (everyone's)
  std::string scene_name;      // for messages; empty: the first person's motion's name
};

// One capture of one sensor.
struct SensorCapture {
  int sensor = 0;              // index in the rig
  double capture_time = 0.0;   // s, true time of the capture (the motion's clock)
  double stamp = 0.0;          // s, the sensor's stamp: its clock offset and jitter included
  // The users this sensor tracks, in ascending user id, each with its skeleton in the optical
  // frame and its sensor-local user id (one person: at most one entry).
  std::vector<NiteOutput> users;
  int width = 0, height = 0;
  // width x height labels: 0 background, else a user id. A person in view whose skeleton is
  // not tracked (yet, or any more) has a label too, without a skeleton in `users`.
  std::vector<uint8_t> user_map;
  DepthImage depth;            // noisy depth (m), when SimulatorOptions::depth_images
  // SIMULATION TRUTH ONLY (tests, statistics), never for the fusion: per person of the scene,
  // the label of their pixels in user_map (0: absent), and the share of their pixels (rendered
  // alone) that are in front of everyone else (1 with one person or none of them in the image;
  // 0 when absent).
  std::vector<uint16_t> person_labels;
  std::vector<double> person_visible_fraction;
};

// A person present at an instant, with their true skeleton (world frame).
struct PersonTruth {
  int person = 0;          // index in the scene; the MoCap user id is person + 1
  core::Skeleton skeleton;
};

class RigSimulator {
 public:
  // Throws std::invalid_argument for no people or more than kMaxScenePeople, an empty motion
  // or rig, or bad error parameters.
  RigSimulator(const RigConfig& rig, const NiteErrorParams& errors, std::vector<PlacedMotion> people,
               const SimulatorOptions& options = SimulatorOptions());
  // One person, doing `motion` where it is, from the start to its end.
  RigSimulator(const RigConfig& rig, const NiteErrorParams& errors, const Motion& motion,
               const SimulatorOptions& options = SimulatorOptions());

  // The next capture in time order over all sensors; false once the scene is over.
  bool next(SensorCapture* capture);
  // The people present at time t and their true skeletons, in the order of the scene.
  std::vector<PersonTruth> truthAt(double t) const;
  // One person's true skeleton at t (their first or last pose outside their span).
  core::Skeleton personTruthAt(int person, double t) const;
  const RigConfig& rig() const { return rig_; }
  int personCount() const { return static_cast<int>(people_.size()); }
  const Motion& motion(int person = 0) const { return people_.at(person).motion(); }
  const PlacedMotion& person(int index) const { return people_.at(index); }
  double duration() const { return duration_; }  // s: until the last person leaves
  const std::string& sceneName() const {
    return options_.scene_name.empty() ? people_.front().motion().name : options_.scene_name;
  }
  // Captures in all: the sum over sensors of those within the scene.
  long captureCount() const;
  // SIMULATION TRUTH ONLY (tests of the calibration's clock offsets): each sensor's clock
  // offset in seconds, in the rig's order (its stamps read the true time plus this).
  std::vector<double> clockOffsets() const;

 private:
  // The user map: each pixel's nearest person (or none) labelled, with ragged edges.
  void segment(const DepthImage& depth, const SensorConfig& sensor,
               const std::vector<uint16_t>& person_labels, std::vector<uint8_t>* labels);
  // The z-buffer of the people present into `depth` and, with several, each pixel's person.
  void render(const std::vector<PersonTruth>& present, const core::PinholeCamera& camera,
              DepthImage* depth);

  RigConfig rig_;
  std::vector<PlacedMotion> people_;
  double duration_ = 0.0;
  SimulatorOptions options_;
  std::vector<core::PinholeCamera> cameras_;
  std::vector<NiteErrorModel> trackers_;
  std::vector<double> phases_;
  std::vector<long> next_index_;  // next capture of each sensor
  std::mt19937 random_;
  double depth_noise_at_2m_;
  double edge_flip_probability_;
  DepthImage scratch_depth_;
  std::vector<DepthImage> person_depth_;  // each person alone (several people only)
  std::vector<int8_t> owner_;             // per pixel: the nearest person, -1 for none
  std::vector<uint8_t> scratch_mask_;
};

// A capture as the fusion core takes it, for the user at index `user` of capture.users: the
// skeleton moved to the world frame, that user's pixels of the user map as the mask, the
// sensor's camera. Without such a user: no skeleton, and every labelled pixel as the mask (one
// person: theirs). A sensor without masks (SensorConfig::masks false): no mask, and the camera
// without intrinsics. (The ROS fusion nodelet builds the same from the messages and tf2.)
core::SensorInput toSensorInput(const SensorCapture& capture, const SensorConfig& sensor,
                                size_t user = 0);

}  // namespace skeleton_fusion::sim
