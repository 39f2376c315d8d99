// The live evaluation: the fused output and the sensors' raw skeletons against a MoCap system,
// as rows of the same report as the offline `evaluate` (eval/evaluation_session.h).
//
// Ground truth, ~truth/source:
//   skeleton_array  a SkeletonArray topic (~truth/topic, mocap/skeletons: the simulator's)
//   tf              TF frames of a MoCap bridge, one or more per joint (averaged), looked up
//                   in the world frame (the MoCap frame is related to it through tf2)
//   pose / point    geometry_msgs/PoseStamped or PointStamped topics, one or more per joint
//                   (vrpn_client_ros, mocap_optitrack style); the messages of one MoCap frame
//                   share a stamp and make one truth sample, moved to the world frame via tf2
// ~truth/joints maps joint names (head, neck, torso, left_shoulder, ...) to lists of TF frames
// or topics (config/evaluation_mocap_tf.yaml and config/evaluation_mocap_pose.yaml show both).
//
// Estimates: ~estimates (SkeletonArray topics), each a row named as evaluate names it
// (<sensor>/skeletons -> <sensor>, fusion/skeletons -> fusion, fusion/<m>/skeletons -> <m>);
// a sensor's skeletons are moved to the world frame through tf2 at their stamp. Several
// people: every skeleton of an array counts with its user_id (the truth's people, a stream's
// tracks or users), matched per frame to the people within ~match_gate (0.5 m, MPJPE over the
// joints both have; eval/evaluation_session.h), with the tracking figures of each row.
//
// Other parameters: ~world_frame (world), ~latency ("auto", or seconds the estimates are
// stamped after the truth), ~latency_range (0.25 s), ~match_gate (0.5 m, above),
// ~summary_period (5 s), ~json and ~csv (files rewritten at each summary; empty: none).
// Publishes evaluation/summary (std_msgs/String, latched): the JSON report.
#pragma once

#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>

#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/core/skeleton_model.h"
#include "skeleton_fusion/eval/evaluation_session.h"

namespace skeleton_fusion {

class EvaluationRos {
 public:
  // `name` names the log lines (the node's name). Throws std::invalid_argument naming the
  // parameter when the configuration is refused (nothing has started then).
  EvaluationRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name);

 private:
  enum class TruthSource { kSkeletonArray, kTf, kPose, kPoint };
  // The MoCap samples of one stamp (pose / point sources), as they arrive.
  struct PendingTruth {
    std::array<Eigen::Vector3d, core::kJointCount> sums;
    std::array<int, core::kJointCount> counts{};
    std::string frame_id;
    int messages = 0;
  };

  void onTruthArray(const SkeletonArray::ConstPtr& array);
  void onMarker(int joint, const ros::Time& stamp, const std::string& frame_id,
                const Eigen::Vector3d& position);
  void flushPendingTruth(bool all);
  void sampleTfTruth(const ros::TimerEvent&);
  void onEstimate(const std::string& topic, const SkeletonArray::ConstPtr& array);
  void summarise(const ros::TimerEvent&);
  bool toWorld(const std::string& frame, const ros::Time& stamp, Eigen::Isometry3d* transform);

  ros::NodeHandle nh_, pnh_;
  std::string name_;
  std::string world_frame_;
  TruthSource source_ = TruthSource::kSkeletonArray;
  std::string truth_topic_;
  std::array<std::vector<std::string>, core::kJointCount> joint_sources_;  // frames or topics
  int marker_count_ = 0;
  std::string json_path_, csv_path_;

  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::vector<ros::Subscriber> subscribers_;
  ros::Publisher summary_publisher_;
  ros::Timer summary_timer_, tf_timer_;

  std::mutex mutex_;  // the subscriber callbacks and timers may run on several threads
  std::unique_ptr<eval::EvaluationSession> session_;
  std::map<ros::Time, PendingTruth> pending_truth_;
  ros::Time last_truth_stamp_;
  long truth_samples_ = 0, estimates_ = 0, no_transform_ = 0;
};

}  // namespace skeleton_fusion
