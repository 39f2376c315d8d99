// openni_tracker / openni2_tracker's TF frames as this package's skeletons, ROS-free.
//
// What the trackers publish (ros-drivers/openni_tracker src/openni_tracker.cpp,
// ros-drivers/openni2_tracker src/openni2_tracker_nodelet.cpp): per tracked user n and joint, a
// TF frame "<joint>_<n>" (head_1, neck_1, torso_1, left_shoulder_1, ..., right_foot_1: NiTE's 15
// joints, names as msg/Skeleton.msg's) child of ~camera_frame_id (default
// "openni_depth_frame"), stamped ros::Time::now() at publication, ~30 Hz; openni_tracker also
// "<joint>" without a number for its default user (not read here). The names carry no sensor:
// several trackers need prefixed names ("xtion1/head_1": old tf's tf_prefix, or a relay).
// No confidence is published.
// Positions: both give (Z, -X, Y) / 1000 m of NiTE's (X, Y, Z) mm (openni_tracker negates X then
// rotates by RPY (90, 0, 90) deg; openni2_tracker swaps Y and Z then rotates by RPY
// (180, 180, 90) deg), so openni_depth_frame is x forward, y left, z up (a REP 103 body frame,
// not an optical one) for NiTE's unmirrored X (image right).
// Left/right: openni_tracker (OpenNI 1, NiTE 1) publishes XN_SKEL_LEFT_* as right_* frames and
// XN_SKEL_RIGHT_* as left_*, and negates X: it undoes a mirrored image (its OpenNI 1 context
// comes from its openni_tracker.xml), the renaming meant to make left_* the person's left.
// openni2_tracker (NiTE 2) publishes JOINT_LEFT_* as left_* unchanged and X as NiTE gives it.
// Which side a real device's left_* is on was not checked here (no device): the adapter's
// ~swap_left_right exchanges left and right for a tracker whose labels come out mirrored.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "skeleton_fusion/core/joint_map.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::adapters {

struct TrackerFrameName {
  int source_joint = -1;  // index into the map's source_joints
  int user_id = 0;        // 1..65535
};

// "left_hand_3" (after `tf_prefix`, e.g. "xtion1/"; a leading '/' of the child frame and of the
// prefix is ignored, as old tf wrote "/head_1") -> {index of "left_hand" in source_joints, 3}.
// Nothing when the frame is not one of a numbered user's joints: another prefix, a joint not in
// source_joints, no "_<number>" suffix, user 0 or above 65535.
std::optional<TrackerFrameName> parseTrackerFrame(const std::string& child_frame,
                                                  const std::string& tf_prefix,
                                                  const std::vector<std::string>& source_joints);

// The latest position of each user's joints, as the TF messages bring them, and the skeletons
// of the users still being updated.
class TrackerFrameCollector {
 public:
  explicit TrackerFrameCollector(int source_count) : source_count_(source_count) {}

  // A joint's position (m, in the trackers' parent frame) at `stamp` (s). An older stamp than
  // the one kept for that joint is ignored.
  void add(const TrackerFrameName& name, const Eigen::Vector3d& position, double stamp);

  struct UserSkeleton {
    uint16_t user_id = 0;
    core::Skeleton skeleton;
    double newest_stamp = 0.0;  // s, of the freshest joint used
  };
  // At `now` (s): every user with a joint updated within max_age (s), in user id order, through
  // `map` (sourceCount() = the collector's source count): fresh joints with confidence 1,
  // staler ones (or never seen) 0. Users with no fresh joint are left out and forgotten.
  std::vector<UserSkeleton> skeletons(const core::JointMap& map, double now, double max_age);

 private:
  struct Joint {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double stamp = 0.0;
    bool seen = false;
  };
  int source_count_;
  std::map<int, std::vector<Joint>> users_;
};

}  // namespace skeleton_fusion::adapters
