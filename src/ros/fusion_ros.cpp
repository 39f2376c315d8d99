#include "skeleton_fusion/ros/fusion_ros.h"

#include <geometry_msgs/TransformStamped.h>

#include <boost/bind/bind.hpp>
#include <chrono>
#include <stdexcept>

#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/fusion_params_io.h"
#include "skeleton_fusion/ros/skeleton_markers.h"

namespace skeleton_fusion {

FusionRos::FusionRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  pnh_.param("sensors", sensor_names_, std::vector<std::string>{"xtion1", "xtion2", "xtion3"});
  pnh_.param<std::string>("world_frame", world_frame_, "world");
  pnh_.param<std::string>("tf_prefix", tf_prefix_, "fused/");
  pnh_.param("publish_sensor_markers", publish_sensor_markers_, true);
  core::FrameGrouper<SensorFrame>::Params grouping;
  try {
    if (sensor_names_.empty() || sensor_names_.size() > 16) {
      throw std::invalid_argument("~sensors lists " + std::to_string(sensor_names_.size()) +
                                  " sensors; 1 to 16 are supported");
    }
    grouping.sync_window = numberParam(pnh_, "sync_window", grouping.sync_window);
    grouping.max_wait = numberParam(pnh_, "max_wait", grouping.max_wait);
    fusion_params_ = loadFusionParams(pnh_);
    grouper_ = std::make_unique<core::FrameGrouper<SensorFrame>>(
        static_cast<int>(sensor_names_.size()), grouping);
    engine_ = std::make_unique<core::FusionEngine>(fusion_params_);
  } catch (const std::exception& error) {
    ROS_FATAL("fusion: %s; the fusion does not start", error.what());
    return;
  }
  if (!tf_prefix_.empty() && tf_prefix_.front() == '/') tf_prefix_.erase(0, 1);

  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
  skeletons_publisher_ = nh_.advertise<SkeletonArray>("fusion/skeletons", 10);
  smoothed_publisher_ = nh_.advertise<SkeletonArray>("fusion/skeletons_smoothed", 10);
  markers_publisher_ = nh_.advertise<visualization_msgs::MarkerArray>("fusion/markers", 10);
  subscriptions_.resize(sensor_names_.size());
  for (size_t k = 0; k < sensor_names_.size(); ++k) {
    SensorSubscription& sub = subscriptions_[k];
    sub.name = sensor_names_[k];
    sub.skeletons = std::make_unique<message_filters::Subscriber<SkeletonArray>>(nh_, sub.name + "/skeletons", 5);
    sub.mask = std::make_unique<message_filters::Subscriber<sensor_msgs::Image>>(nh_, sub.name + "/user_mask", 5);
    sub.info = std::make_unique<message_filters::Subscriber<sensor_msgs::CameraInfo>>(nh_, sub.name + "/camera_info", 5);
    sub.synchronizer = std::make_unique<Synchronizer>(*sub.skeletons, *sub.mask, *sub.info, 10);
    sub.synchronizer->registerCallback(
        boost::bind(&FusionRos::onCapture, this, static_cast<int>(k), boost::placeholders::_1,
                    boost::placeholders::_2, boost::placeholders::_3));
  }
  worker_ = std::thread(&FusionRos::work, this);
  ROS_INFO("fusion: %zu sensors, method %s, window %d, lag %d, sync window %.1f ms, max wait %.0f ms",
           sensor_names_.size(), core::fusionMethodName(fusion_params_.method).c_str(),
           fusion_params_.window, fusion_params_.lag, 1e3 * grouping.sync_window,
           1e3 * grouping.max_wait);
}

FusionRos::~FusionRos() {
  // Unsubscribe first, so that no capture reaches the grouper while the worker stops.
  subscriptions_.clear();
  stopping_ = true;
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void FusionRos::onCapture(int sensor, const SkeletonArray::ConstPtr& skeletons,
                          const sensor_msgs::Image::ConstPtr& mask,
                          const sensor_msgs::CameraInfo::ConstPtr& info) {
  SensorSubscription& sub = subscriptions_[sensor];
  const ros::Time stamp = skeletons->header.stamp;
  SensorFrame frame;
  try {
    geometry_msgs::TransformStamped to_world =
        tf_buffer_.lookupTransform(world_frame_, skeletons->header.frame_id, stamp);
    frame = sensorInputFromMessages(*skeletons, *mask, *info, fromMsg(to_world.transform),
                                    &sub.last_user_id);
  } catch (const tf2::TransformException& error) {
    ROS_WARN_THROTTLE(5.0, "fusion: no transform from %s to %s at %.3f (%s); sensor %s skipped",
                      skeletons->header.frame_id.c_str(), world_frame_.c_str(),
                      stamp.toSec(), error.what(), sub.name.c_str());
    return;
  } catch (const std::invalid_argument& error) {
    ROS_WARN_THROTTLE(5.0, "fusion: sensor %s: %s; capture dropped", sub.name.c_str(), error.what());
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    grouper_->add(sensor, stamp.toSec(), std::move(frame), ros::Time::now().toSec());
  }
  wake_.notify_one();
}

void FusionRos::work() {
  while (!stopping_ && ros::ok()) {
    std::vector<core::FrameGrouper<SensorFrame>::Group> groups;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(5));
      groups = grouper_->poll(ros::Time::now().toSec());
    }
    for (const auto& group : groups) fuse(group);
  }
}

void FusionRos::fuse(const core::FrameGrouper<SensorFrame>::Group& group) {
  std::vector<core::SensorInput> inputs(sensor_names_.size());
  for (const auto& member : group.members) inputs[member.first] = member.second;
  const core::FusionOutput output = engine_->process(group.stamp, inputs);
  for (const std::string& warning : output.warnings) {
    ROS_WARN_THROTTLE(5.0, "fusion: %s", warning.c_str());
  }
  if (!output.valid) return;
  const ros::Time stamp(group.stamp);

  SkeletonArray fused;
  fused.header.stamp = stamp;
  fused.header.frame_id = world_frame_;
  fused.skeletons.push_back(toMsg(output.skeleton, track_id_));
  skeletons_publisher_.publish(fused);
  if (output.smoothed_valid) {
    SkeletonArray smoothed;
    smoothed.header.stamp = ros::Time(output.smoothed_stamp);
    smoothed.header.frame_id = world_frame_;
    smoothed.skeletons.push_back(toMsg(output.smoothed, track_id_));
    smoothed_publisher_.publish(smoothed);
  }

  std::vector<geometry_msgs::TransformStamped> joints;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    if (!output.skeleton.isValid(joint)) continue;
    geometry_msgs::TransformStamped transform;
    transform.header = fused.header;
    transform.child_frame_id = tf_prefix_ + core::jointName(joint) + "_" + std::to_string(track_id_);
    transform.transform.translation.x = output.skeleton.positions[joint].x();
    transform.transform.translation.y = output.skeleton.positions[joint].y();
    transform.transform.translation.z = output.skeleton.positions[joint].z();
    transform.transform.rotation.w = 1.0;
    joints.push_back(transform);
  }
  tf_broadcaster_.sendTransform(joints);

  if (markers_publisher_.getNumSubscribers() > 0) {
    visualization_msgs::MarkerArray markers;
    appendSkeletonMarkers(output.skeleton, fused.header, "fused", track_id_,
                          colour(0.1f, 1.0f, 0.3f), 0.2, &markers);
    if (publish_sensor_markers_) {
      for (const auto& member : group.members) {
        if (!member.second.has_skeleton) continue;
        appendSkeletonMarkers(member.second.skeleton, fused.header,
                              sensor_names_[member.first], 0, colour(0.5f, 0.5f, 0.9f, 0.6f), 0.2,
                              &markers);
      }
    }
    markers_publisher_.publish(markers);
  }
}

}  // namespace skeleton_fusion
