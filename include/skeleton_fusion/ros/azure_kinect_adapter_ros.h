// The Azure Kinect ROS driver's body tracking (or Orbbec Femto's, under the Azure Kinect SDK
// wrapper) as one sensor of the fusion: skeletons, user_mask and camera_info of each body
// frame, all three with the body frame's stamp. The conversion is adapters/azure_kinect_bodies.h
// (what the driver publishes, and why, is told there).
//
// Subscribes ~body_tracking_topic (body_tracking_data: visualization_msgs/MarkerArray),
// ~body_index_map_topic (body_index_map/image_raw: sensor_msgs/Image mono8) and
// ~camera_info_topic (depth/camera_info), the driver's. Publishes ~sensor_name/skeletons
// (SkeletonArray: one Skeleton per body, user_id = body id mod 255 + 1), ~sensor_name/user_mask
// (mono8, 0 background, else the user_id of the body) and ~sensor_name/camera_info (the
// driver's depth camera_info, restamped with the mask's stamp), all three with one stamp and
// frame. Topic names are resolved in the loader's namespace (the parent of the private one),
// not the manager's: launch/azure_kinect_adapter.launch sets them.
//
// Pairing: markers and index map of one body frame carry the same stamp; an empty MarkerArray
// (nobody tracked: no marker, so no stamp) goes with the next index map without body pixels.
// Until a depth camera_info has come, only skeletons are published.
// Frame: the output frame is ~output_frame, else the camera_info's, else the markers'
// (depth_camera_link, an optical frame: x right, y down, z forward); joints in another frame
// are moved to it by tf2 at their stamp. With masks, ~output_frame must be the depth camera's
// optical frame under another name: the mask is that camera's image.
//
// Parameters (private): ~sensor_name (azure1), ~body_tracking_topic, ~body_index_map_topic,
// ~camera_info_topic (as above), ~joint_map (the package's config/joint_map_azure_kinect.yaml: 32 K4ABT
// joints -> 15), ~confidence (1.0: of every joint, (0, 1]; the markers carry no K4ABT
// confidence), ~use_body_index_map (true; false: skeletons only, published as the markers
// come, an empty frame stamped with the arrival time), ~body_index_map_values ("id": the
// driver's body id mod 255; "index": the SDK's raw body index), ~output_frame (""),
// ~queue_size (5: unpaired messages kept per topic).
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "skeleton_fusion/adapters/azure_kinect_bodies.h"
#include "skeleton_fusion/core/joint_map.h"

namespace skeleton_fusion {

class AzureKinectAdapterRos {
 public:
  AzureKinectAdapterRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name);

 private:
  struct BodyFrame {
    std::optional<ros::Time> stamp;  // none: an empty MarkerArray
    std::string frame_id;
    std::vector<adapters::AzureKinectBody> bodies;
  };

  void onMarkers(const visualization_msgs::MarkerArray::ConstPtr& markers);
  void onBodyIndexMap(const sensor_msgs::Image::ConstPtr& map);
  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& info);
  void pairPending();  // under mutex_
  void publish(const BodyFrame& frame, const sensor_msgs::Image* map);

  ros::NodeHandle nh_, pnh_;
  std::string name_;
  core::JointMap map_;
  double confidence_ = 1.0;
  bool use_masks_ = true;
  adapters::BodyIndexMapValues values_ = adapters::BodyIndexMapValues::kBodyId;
  std::string output_frame_;
  int queue_size_ = 5;

  ros::Subscriber markers_subscriber_, map_subscriber_, info_subscriber_;
  ros::Publisher skeletons_publisher_, mask_publisher_, info_publisher_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  std::mutex mutex_;
  std::deque<BodyFrame> pending_frames_;
  std::deque<sensor_msgs::Image::ConstPtr> pending_maps_;
  sensor_msgs::CameraInfo::ConstPtr camera_info_;
};

}  // namespace skeleton_fusion
