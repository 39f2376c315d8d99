// openni_tracker / openni2_tracker (TF frames head_1, left_hand_1, ... per user) as one sensor
// of the fusion, skeletons only (the trackers publish no mask). The frames and conventions are
// told in adapters/openni_tracker_frames.h.
//
// Subscribes /tf (tf2_msgs/TFMessage) for the trackers' joint frames "<~tf_prefix><joint>_<n>"
// (joint = a source joint of ~joint_map) child of ~parent_frame. Publishes, every 1/~rate s,
// ~sensor_name/skeletons (SkeletonArray; the name resolved in the loader's namespace, the
// parent of the private one, not the manager's): one Skeleton per user n with a joint
// updated within ~max_age (user_id = n; fresh joints confidence 1, staler ones 0; positions in
// ~output_frame, else the parent frame), stamped with the newest joint used (ros::Time::now()
// when nobody is tracked: an empty array says nobody is seen; no joint newer than the last
// capture's: nothing is published, a capture goes out once). Joints are moved from the parent
// frame to ~output_frame by tf2's latest transform (a sensor's mount is static).
//
// Parameters (private): ~sensor_name (xtion1), ~joint_map (the package's
// config/joint_map_openni.yaml), ~tf_prefix
// ("": the trackers' names as they are; e.g. "xtion1/" for prefixed names),
// ~parent_frame ("openni_depth_frame", the trackers' ~camera_frame_id; "" takes any parent),
// ~output_frame (""), ~rate (30 Hz, up to 120), ~max_age (0.2 s), ~swap_left_right (false).
#pragma once

#include <ros/ros.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <string>

#include "skeleton_fusion/adapters/openni_tracker_frames.h"
#include "skeleton_fusion/core/joint_map.h"

namespace skeleton_fusion {

class OpenniTrackerAdapterRos {
 public:
  OpenniTrackerAdapterRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name);

 private:
  void onTf(const tf2_msgs::TFMessage::ConstPtr& message);
  void publish();

  ros::NodeHandle nh_, pnh_;
  std::string name_;
  core::JointMap map_;
  std::string tf_prefix_, parent_frame_, output_frame_;
  double max_age_ = 0.2;
  bool swap_left_right_ = false;

  ros::Subscriber tf_subscriber_;
  ros::Publisher skeletons_publisher_;
  ros::Timer timer_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  std::mutex mutex_;
  adapters::TrackerFrameCollector collector_;
  std::string seen_parent_;  // the parent of the joint frames taken
  double last_stamp_ = 0.0;  // s, of the last skeletons published
};

}  // namespace skeleton_fusion
