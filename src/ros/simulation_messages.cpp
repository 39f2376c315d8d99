#include "skeleton_fusion/ros/simulation_messages.h"

#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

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

// Metres to the nearest millimetre; 0 (no reading) for none, negative, NaN or out of range.
uint16_t depthMillimetres(float metres) {
  const double millimetres = std::round(1000.0 * static_cast<double>(metres));
  return millimetres >= 1.0 && millimetres <= 65535.0 ? static_cast<uint16_t>(millimetres) : 0;
}

sensor_msgs::CameraInfo cameraInfo(const std_msgs::Header& header, const core::CameraIntrinsics& k) {
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = k.width;
  info.height = k.height;
  info.distortion_model = "plumb_bob";
  info.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  info.K = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return info;
}
}  // namespace

ros::Time simulationTime(double t) { return ros::Time(kSimulationEpoch + t); }

SkeletonArray skeletonsMessage(const sim::SensorCapture& capture, const sim::SensorConfig& sensor) {
  SkeletonArray message;
  message.header = header(capture.stamp, sensor.opticalFrame());
  for (const sim::NiteOutput& user : capture.users) {
    message.skeletons.push_back(toMsg(user.skeleton, user.user_id));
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
  image.encoding = sensor_msgs::image_encodings::TYPE_16UC1;
  image.is_bigendian = 0;
  image.step = capture.depth.width * sizeof(uint16_t);
  std::vector<uint16_t> millimetres(capture.depth.depth.size());
  std::transform(capture.depth.depth.begin(), capture.depth.depth.end(), millimetres.begin(),
                 depthMillimetres);
  image.data.resize(millimetres.size() * sizeof(uint16_t));
  std::memcpy(image.data.data(), millimetres.data(), image.data.size());  // x86-64: little-endian
  return image;
}

sensor_msgs::CameraInfo cameraInfoMessage(const sim::SensorCapture& capture,
                                          const sim::SensorConfig& sensor) {
  return cameraInfo(header(capture.stamp, sensor.opticalFrame()), sensor.intrinsics);
}

sensor_msgs::CameraInfo depthCameraInfoMessage(const sim::SensorCapture& capture,
                                               const sim::SensorConfig& sensor) {
  return cameraInfo(header(capture.stamp, sensor.opticalFrame()),
                    sensor.intrinsics.scaledTo(capture.depth.width, capture.depth.height));
}

std::vector<geometry_msgs::TransformStamped> sensorTransforms(const sim::RigConfig& rig,
                                                              const ros::Time& stamp) {
  std::vector<geometry_msgs::TransformStamped> transforms;
  for (const sim::SensorConfig& sensor : rig.sensors) {
    geometry_msgs::TransformStamped transform;
    transform.header.stamp = stamp;
    transform.header.frame_id = rig.world_frame;
    transform.child_frame_id = sensor.opticalFrame();
    transform.transform = toMsg(sensor.camera().worldToCamera().inverse());
    transforms.push_back(transform);
  }
  return transforms;
}

SkeletonArray mocapMessage(const std::vector<sim::PersonTruth>& people, double t,
                           const std::string& world_frame) {
  SkeletonArray message;
  message.header = header(t, world_frame);
  for (const sim::PersonTruth& person : people) {
    message.skeletons.push_back(toMsg(person.skeleton, mocapUserId(person.person)));
  }
  return message;
}

}  // namespace skeleton_fusion
