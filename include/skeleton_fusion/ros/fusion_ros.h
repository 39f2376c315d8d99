// The fusion of N depth sensors as a ROS component: per sensor, skeletons, user mask and
// camera_info of one capture are paired exactly (message_filters); across sensors, captures are
// grouped by stamp (core/frame_grouper.h, any count of sensors) and each group is fused by the
// core engine of its person, on a worker thread of its own so that the nodelet manager's
// threads never wait for the fusion.
//
// Parameters (private namespace; config/fusion.yaml documents the fusion's own):
//   ~sensors        (string list) sensor namespaces, 1 to 16      [xtion1, xtion2, xtion3]
//   ~world_frame    (string) frame of the fused output             world
//   ~tf_prefix      (string) prefix of the per-joint TF frames     fused/
//   ~sync_window    (double) s, captures of one instant lie within this   1/60
//   ~max_wait       (double) s, a group is fused at most this long after its first capture  0.05
//   ~publish_sensor_markers (bool) each sensor's raw skeleton in fusion/markers   true
//   ~method, ~window, ~lag, ~mu, ~sigma, ~sigma_scale, ~dynamic_noise_floor,
//   ~sensor_jitter_at_2m, ~render_width, ~max_gap, ~max_jump_back, ~kalman_hypothesis,
//   ~kalman/{reference_step, position_process_noise, velocity_process_noise,
//            measurement_noise, velocity_decay, gate}, ~joint_speed_sigmas (15 values)
// Subscribes <sensor>/skeletons, <sensor>/user_mask, <sensor>/camera_info; tf2 for extrinsics.
// Publishes fusion/skeletons (zero lag, world frame), fusion/skeletons_smoothed (fixed lag,
// stamped with its own time), fusion/markers, and TF frames <tf_prefix><joint>_<track id>.
#pragma once

#include <message_filters/subscriber.h>
#include <message_filters/time_synchronizer.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/core/frame_grouper.h"
#include "skeleton_fusion/core/fusion_engine.h"

namespace skeleton_fusion {

class FusionRos {
 public:
  FusionRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~FusionRos();

 private:
  using SensorFrame = core::SensorInput;  // one sensor's capture, ready for the core
  using Synchronizer =
      message_filters::TimeSynchronizer<SkeletonArray, sensor_msgs::Image, sensor_msgs::CameraInfo>;
  struct SensorSubscription {
    std::string name;
    std::unique_ptr<message_filters::Subscriber<SkeletonArray>> skeletons;
    std::unique_ptr<message_filters::Subscriber<sensor_msgs::Image>> mask;
    std::unique_ptr<message_filters::Subscriber<sensor_msgs::CameraInfo>> info;
    std::unique_ptr<Synchronizer> synchronizer;
    uint16_t last_user_id = 0;  // the person's label while NiTE has no skeleton for it
  };

  void onCapture(int sensor, const SkeletonArray::ConstPtr& skeletons,
                 const sensor_msgs::Image::ConstPtr& mask,
                 const sensor_msgs::CameraInfo::ConstPtr& info);
  void work();
  void fuse(const core::FrameGrouper<SensorFrame>::Group& group);

  ros::NodeHandle nh_, pnh_;
  std::vector<std::string> sensor_names_;
  std::string world_frame_, tf_prefix_;
  bool publish_sensor_markers_ = true;
  core::FusionParams fusion_params_;

  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Publisher skeletons_publisher_, smoothed_publisher_, markers_publisher_;
  std::vector<SensorSubscription> subscriptions_;

  // Shared between the subscriber callbacks and the worker, under mutex_.
  std::mutex mutex_;
  std::condition_variable wake_;
  std::unique_ptr<core::FrameGrouper<SensorFrame>> grouper_;
  std::atomic<bool> stopping_{false};
  // The worker's own: one engine per tracked person (one person for now: track 1).
  std::unique_ptr<core::FusionEngine> engine_;
  uint16_t track_id_ = 1;
  std::thread worker_;
};

}  // namespace skeleton_fusion
