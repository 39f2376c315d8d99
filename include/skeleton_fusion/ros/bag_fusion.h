// Offline fusion of a recorded (or simulated) bag, as fast as the machine can: the same
// per-sensor pairing, grouping by stamp and core engine as the nodelet, with the bag's time as
// the arrival clock, so that the same bag always gives the same output.
// The output holds /fusion/skeletons (the main method), /fusion/<method>/skeletons for each
// extra method, and a copy of the input's /mocap/skeletons, sensor skeletons and /tf_static,
// so that evaluating the output alone gives every row.
#pragma once

#include <rosbag/view.h>

#include <functional>
#include <string>
#include <vector>

#include "skeleton_fusion/core/frame_grouper.h"
#include "skeleton_fusion/core/fusion_engine.h"
#include "skeleton_fusion/core/person_fusion.h"
#include "skeleton_fusion/core/input_plausibility.h"

namespace skeleton_fusion {

struct BagFusionOptions {
  std::string input;
  std::string output;
  std::vector<std::string> sensors;         // empty: every <name>/skeletons topic of the bag
  // Sensors whose masks are ignored (fused from their skeletons alone), by name, or "all": to
  // measure what the masks bring. A sensor without a user_mask topic is so anyway.
  std::vector<std::string> sensors_without_masks;
  std::string world_frame = "world";
  core::FusionParams params;                // the main method's; extra methods share the rest
  std::vector<std::string> extra_methods;   // e.g. kalman0, viterbi_only
  core::FrameGrouperParams grouping;
  double max_joint_distance = core::kDefaultMaxJointDistance;  // m; farther joints are refused
  // Non-empty: the sensors' poses from this rig file (e.g. calibrate_rig's) instead of the
  // bag's TF; the output's /tf_static then holds the rig file's poses in place of the bag's.
  std::string rig_file;
};

struct BagFusionSummary {
  std::vector<std::string> sensors;
  // Those without a user_mask topic in the bag: fused from their skeletons alone (no
  // observation term), never waited on for a mask.
  std::vector<std::string> sensors_without_masks;
  long captures = 0;         // paired (skeletons, user_mask, camera_info) of one stamp, or
                             // skeletons alone of a sensor without masks
  long unpaired = 0;         // messages whose partners never came
  long no_transform = 0;     // captures without a transform to the world frame
  long bad_captures = 0;     // captures refused (bad encoding, camera_info with zeros)
  long far_joints = 0;       // joints refused: farther than max_joint_distance from their sensor
  long refused_masks = 0;    // masks left out: not camera_info's aspect ratio
  long withheld_joints = 0;  // fused joints withheld by the last check (none, unless a bug)
  long unlabelled_users = 0;      // skeletons fused without a mask: user_id 0 or over 255
  long users_without_pixels = 0;  // skeletons fused without a mask: no pixel of their user_id
                                  // in the user map (no observation term from that sensor)
  std::string first_far_joint;     // the first of each, naming the sensor, stamp and value
  std::string first_refused_mask;
  std::string first_unlabelled_user;
  std::string first_user_without_pixels;
  core::TrackingStats tracking;    // of the main method: tracks started and ended
  long groups = 0;
  long fused = 0;            // groups with a fused skeleton for the main method (the others
                             // are written as empty arrays)
  double bag_seconds = 0.0;  // span of the input
};

// The sensors of a bag: every <name>/skeletons topic of SkeletonArrays but /mocap's and the
// fusion's, sorted by name.
std::vector<std::string> bagSensors(rosbag::View& view);

// The sensors to take from the bag at `path` whose sensors are `bag_sensors`: `requested`, or
// all of them when it is empty. Throws std::invalid_argument naming the bag: without sensors,
// a sensor named twice, or one the bag does not have (listing those it has).
std::vector<std::string> chosenBagSensors(const std::string& path,
                                          const std::vector<std::string>& bag_sensors,
                                          const std::vector<std::string>& requested);

// progress(done, total) is called now and then with message counts. Throws std::exception
// subclasses naming the bag, topic or value at fault; std::invalid_argument, before writing
// anything, for a sensor of options.sensors that the bag does not have (listing those it has).
BagFusionSummary fuseBag(const BagFusionOptions& options,
                         const std::function<void(long, long)>& progress = nullptr);

}  // namespace skeleton_fusion
