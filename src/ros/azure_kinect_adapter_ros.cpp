#include "skeleton_fusion/ros/azure_kinect_adapter_ros.h"

#include <tf2/exceptions.h>

#include <algorithm>
#include <stdexcept>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/config/joint_map_file.h"
#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/package_files.h"
#include "skeleton_fusion/ros/param_reading.h"
#include "skeleton_fusion/ros/topic_names.h"

namespace skeleton_fusion {

namespace {

constexpr uint8_t kBackground = 255;  // the driver's background value

bool hasBodyPixel(const sensor_msgs::Image& map) {
  for (uint32_t row = 0; row < map.height; ++row) {
    const uint8_t* pixels = map.data.data() + static_cast<size_t>(row) * map.step;
    if (std::any_of(pixels, pixels + map.width, [](uint8_t v) { return v != kBackground; })) {
      return true;
    }
  }
  return false;
}

// Empty when the image can be read as an 8-bit label image, else why not.
std::string labelImageProblem(const sensor_msgs::Image& map) {
  if (map.encoding != "mono8" && map.encoding != "8UC1") {
    return "encoding " + map.encoding + " (mono8 expected)";
  }
  if (map.width == 0 || map.height == 0) return "no pixels";
  if (map.step < map.width) {
    return "step " + std::to_string(map.step) + " shorter than the width " + std::to_string(map.width);
  }
  if (map.data.size() < static_cast<size_t>(map.step) * map.height) {
    return std::to_string(map.data.size()) + " bytes for " + std::to_string(map.height) +
           " rows of " + std::to_string(map.step);
  }
  return "";
}


}  // namespace

AzureKinectAdapterRos::AzureKinectAdapterRos(ros::NodeHandle nh, ros::NodeHandle pnh,
                                             const std::string& name)
    : nh_(nh), pnh_(pnh), name_(name) {
  const std::string map_file =
      stringParam(pnh_, "joint_map", packageFile("config/joint_map_azure_kinect.yaml"));
  map_ = loadJointMap(map_file);  // JointMapError names the file, line and key
  confidence_ = numberParam(pnh_, "confidence", confidence_);
  if (!(confidence_ > 0.0 && confidence_ <= 1.0)) {
    throw std::invalid_argument("~confidence " + std::to_string(confidence_) +
                                " is not in (0, 1]");
  }
  pnh_.param("use_body_index_map", use_masks_, true);
  values_ = adapters::bodyIndexMapValuesFromName(
      stringParam(pnh_, "body_index_map_values", "id"));
  output_frame_ = withoutLeadingSlash(stringParam(pnh_, "output_frame", ""));
  queue_size_ = integerParam(pnh_, "queue_size", queue_size_, 1, 100);

  const std::string sensor = stringParam(pnh_, "sensor_name", "azure1");
  if (sensor.empty()) throw std::invalid_argument("~sensor_name is empty");
  const std::string markers_topic = stringParam(pnh_, "body_tracking_topic", "body_tracking_data");
  const std::string map_topic = stringParam(pnh_, "body_index_map_topic", "body_index_map/image_raw");
  const std::string info_topic = stringParam(pnh_, "camera_info_topic", "depth/camera_info");

  // Names are resolved in the loader's namespace, whichever manager runs the nodelet.
  const auto named = [this](const std::string& name) {
    return nameInNamespaceOf(pnh_.getNamespace(), name);
  };
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
  skeletons_publisher_ = nh_.advertise<SkeletonArray>(named(sensor + "/skeletons"), 5);
  if (use_masks_) {
    mask_publisher_ = nh_.advertise<sensor_msgs::Image>(named(sensor + "/user_mask"), 5);
    info_publisher_ = nh_.advertise<sensor_msgs::CameraInfo>(named(sensor + "/camera_info"), 5);
    map_subscriber_ = nh_.subscribe(named(map_topic), 5, &AzureKinectAdapterRos::onBodyIndexMap, this);
    info_subscriber_ = nh_.subscribe(named(info_topic), 5, &AzureKinectAdapterRos::onCameraInfo, this);
  }
  markers_subscriber_ = nh_.subscribe(named(markers_topic), 5, &AzureKinectAdapterRos::onMarkers, this);
  ROS_INFO_NAMED(name_, "azure kinect adapter: %s -> %s (joint map %s, %s)",
                 markers_subscriber_.getTopic().c_str(), skeletons_publisher_.getTopic().c_str(),
                 map_file.c_str(),
                 use_masks_ ? ("masks from " + map_subscriber_.getTopic()).c_str()
                            : "no masks");
}

void AzureKinectAdapterRos::onMarkers(const visualization_msgs::MarkerArray::ConstPtr& markers) {
  BodyFrame frame;
  std::vector<adapters::BodyMarker> body_markers;
  for (const visualization_msgs::Marker& marker : markers->markers) {
    if (marker.action != visualization_msgs::Marker::ADD) continue;  // DELETE/DELETEALL
    if (!frame.stamp) {
      frame.stamp = marker.header.stamp;
      frame.frame_id = withoutLeadingSlash(marker.header.frame_id);
    }
    body_markers.push_back({marker.id, Eigen::Vector3d(marker.pose.position.x,
                                                       marker.pose.position.y,
                                                       marker.pose.position.z)});
  }
  std::vector<std::string> problems;
  frame.bodies = adapters::bodiesFromMarkers(body_markers, map_.sourceCount(), &problems);
  if (!problems.empty()) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_, "azure kinect adapter: %zu markers left out of %s: %s",
                            problems.size(), markers_subscriber_.getTopic().c_str(),
                            problems.front().c_str());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!use_masks_) {
    if (!frame.stamp) frame.stamp = ros::Time::now();
    publish(frame, nullptr);
    return;
  }
  pending_frames_.push_back(std::move(frame));
  while (static_cast<int>(pending_frames_.size()) > queue_size_) pending_frames_.pop_front();
  pairPending();
}

void AzureKinectAdapterRos::onBodyIndexMap(const sensor_msgs::Image::ConstPtr& map) {
  const std::string problem = labelImageProblem(*map);
  if (!problem.empty()) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_, "azure kinect adapter: body index map on %s refused: %s",
                            map_subscriber_.getTopic().c_str(), problem.c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  pending_maps_.push_back(map);
  while (static_cast<int>(pending_maps_.size()) > queue_size_) pending_maps_.pop_front();
  pairPending();
}

void AzureKinectAdapterRos::onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& info) {
  std::lock_guard<std::mutex> lock(mutex_);
  camera_info_ = info;
}

void AzureKinectAdapterRos::pairPending() {
  for (auto map = pending_maps_.begin(); map != pending_maps_.end();) {
    auto frame = std::find_if(pending_frames_.begin(), pending_frames_.end(),
                              [&](const BodyFrame& f) { return f.stamp == (*map)->header.stamp; });
    if (frame == pending_frames_.end() && !hasBodyPixel(**map)) {
      frame = std::find_if(pending_frames_.begin(), pending_frames_.end(),
                           [](const BodyFrame& f) { return !f.stamp; });
    }
    if (frame == pending_frames_.end()) {
      ++map;
      continue;
    }
    BodyFrame paired = std::move(*frame);
    pending_frames_.erase(frame);
    paired.stamp = (*map)->header.stamp;
    if (paired.frame_id.empty()) paired.frame_id = withoutLeadingSlash((*map)->header.frame_id);
    publish(paired, map->get());
    map = pending_maps_.erase(map);
  }
}

void AzureKinectAdapterRos::publish(const BodyFrame& frame, const sensor_msgs::Image* map) {
  const std::string output_frame =
      !output_frame_.empty() ? output_frame_
      : camera_info_ && !camera_info_->header.frame_id.empty()
          ? withoutLeadingSlash(camera_info_->header.frame_id)
          : frame.frame_id;
  Eigen::Isometry3d to_output = Eigen::Isometry3d::Identity();
  if (!frame.frame_id.empty() && frame.frame_id != output_frame && !frame.bodies.empty()) {
    try {
      to_output = fromMsg(tf_buffer_.lookupTransform(output_frame, frame.frame_id, *frame.stamp,
                                                     ros::Duration(0.05)).transform);
    } catch (const tf2::TransformException& error) {
      ROS_WARN_THROTTLE_NAMED(5.0, name_,
                              "azure kinect adapter: body frame at %.3f dropped: joints in %s "
                              "not moved to %s (%s)",
                              frame.stamp->toSec(), frame.frame_id.c_str(), output_frame.c_str(),
                              error.what());
      return;
    }
  }
  std_msgs::Header header;
  header.stamp = *frame.stamp;
  header.frame_id = output_frame;

  SkeletonArray skeletons;
  skeletons.header = header;
  for (const adapters::AzureKinectBody& body : frame.bodies) {
    const core::Skeleton skeleton =
        core::transformed(adapters::skeletonOfBody(body, map_, confidence_), to_output);
    skeletons.skeletons.push_back(toMsg(skeleton, adapters::userIdOfBody(body.body_id)));
  }
  skeletons_publisher_.publish(skeletons);
  if (map == nullptr) return;
  if (!camera_info_) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_,
                            "azure kinect adapter: no camera_info on %s yet: skeletons "
                            "published without user_mask and camera_info",
                            info_subscriber_.getTopic().c_str());
    return;
  }
  const adapters::UserMask labels = adapters::userMaskFromBodyIndexMap(
      map->data.data(), map->width, map->height, map->step, values_, frame.bodies);
  if (labels.unknown_pixels > 0) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_,
                            "azure kinect adapter: %ld body pixels at %.3f of no body in the "
                            "markers (%zu bodies)",
                            labels.unknown_pixels, frame.stamp->toSec(), frame.bodies.size());
  }
  sensor_msgs::Image mask;
  mask.header = header;
  mask.width = map->width;
  mask.height = map->height;
  mask.encoding = "mono8";
  mask.step = map->width;
  mask.data = labels.labels;
  sensor_msgs::CameraInfo info = *camera_info_;
  info.header = header;
  mask_publisher_.publish(mask);
  info_publisher_.publish(info);
}

}  // namespace skeleton_fusion
