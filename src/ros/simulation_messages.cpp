#include "skeleton_fusion/ros/simulation_messages.h"

#include <sensor_msgs/image_encodings.h>

#include <cstring>

#include "skeleton_fusion/ros/conversions.h"

namespace skeleton_fusion {

namespace {
constexpr double kSimulationEpoch = 1.6e9;  // s, 2020-09-13: any fixed instant will do

std_msgs::Header header(double stamp, const std::string& frame) {
  std_msgs::Header result;
  result.stamp = simulationTime(stamp);
  result.frame_id = frame;
  return result;
}
}  // namespace

ros::Time simulationTime(double t) { return ros::Time(kSimulationEpoch + t); }

SkeletonArray skeletonsMessage(const sim::SensorCapture& capture, const sim::SensorConfig& sensor) {
  SkeletonArray message;
  message.header = header(capture.stamp, sensor.opticalFrame());
  if (capture.nite.tracked) {
    message.skeletons.push_back(toMsg(capture.nite.skeleton, capture.nite.user_id));
  }
  return message;
}

sensor_msgs::Image userMaskMessage(const sim::SensorCapture& capture, const sim::SensorConfig& sensor) {
  sensor_msgs::Image image;
  image.header = header(capture.stamp, sensor.opticalFrame());
  image.width = capture.width;
  image.height = capture.height;
  image.encoding = sensor_msgs::image_encodings::MONO8;
  image.step = capture.width;
  image.data = capture.user_map;
  return image;
}

sensor_msgs::Image depthMessage(const sim::SensorCapture& capture, const sim::SensorConfig& sensor) {
  sensor_msgs::Image image;
  image.header = header(capture.stamp, sensor.opticalFrame());
  image.width = capture.depth.width;
  image.height = capture.depth.height;
  image.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  image.step = capture.depth.width * sizeof(float);
  image.data.resize(capture.depth.depth.size() * sizeof(float));
  std::memcpy(image.data.data(), capture.depth.depth.data(), image.data.size());
  return image;
}

sensor_msgs::CameraInfo cameraInfoMessage(const sim::SensorCapture& capture,
                                          const sim::SensorConfig& sensor) {
  sensor_msgs::CameraInfo info;
  info.header = header(capture.stamp, sensor.opticalFrame());
  const core::CameraIntrinsics& k = sensor.intrinsics;
  info.width = k.width;
  info.height = k.height;
  info.distortion_model = "plumb_bob";
  info.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  info.K = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return info;
}

std::vector<geometry_msgs::TransformStamped> sensorTransforms(const sim::RigConfig& rig,
                                                              const ros::Time& stamp) {
  std::vector<geometry_msgs::TransformStamped> transforms;
  for (const sim::SensorConfig& sensor : rig.sensors) {
    const Eigen::Isometry3d camera_to_world = sensor.camera().worldToCamera().inverse();
    const Eigen::Quaterniond rotation(camera_to_world.rotation());
    geometry_msgs::TransformStamped transform;
    transform.header.stamp = stamp;
    transform.header.frame_id = rig.world_frame;
    transform.child_frame_id = sensor.opticalFrame();
    transform.transform.translation.x = camera_to_world.translation().x();
    transform.transform.translation.y = camera_to_world.translation().y();
    transform.transform.translation.z = camera_to_world.translation().z();
    transform.transform.rotation.x = rotation.x();
    transform.transform.rotation.y = rotation.y();
    transform.transform.rotation.z = rotation.z();
    transform.transform.rotation.w = rotation.w();
    transforms.push_back(transform);
  }
  return transforms;
}

SkeletonArray mocapMessage(const core::Skeleton& truth, double t, const std::string& world_frame) {
  SkeletonArray message;
  message.header = header(t, world_frame);
  message.skeletons.push_back(toMsg(truth, 1));
  return message;
}

}  // namespace skeleton_fusion
