#include "skeleton_fusion/ros/calibration_bag.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <stdexcept>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/ros/bag_fusion.h"
#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/topic_names.h"
#include "skeleton_fusion/ros/bag_file.h"

namespace skeleton_fusion {

calib::Capture calibrationCapture(const SkeletonArray& skeletons) {
  calib::Capture capture;
  capture.stamp = skeletons.header.stamp.toSec();
  for (const Skeleton& skeleton : skeletons.skeletons) {
    capture.users.push_back({static_cast<int>(skeleton.user_id), fromMsg(skeleton)});
  }
  return capture;
}

CalibrationBag readCalibrationBag(const std::string& path, const std::vector<std::string>& sensors,
                                  const std::string& world_frame) {
  rosbag::Bag bag;
  openBagForReading(path, &bag);
  rosbag::View all(bag);
  const std::vector<std::string> names = chosenBagSensors(path, bagSensors(all), sensors);
  CalibrationBag result;
  std::map<std::string, size_t> index;
  for (const std::string& name : names) {
    index[name] = result.recordings.size();
    result.recordings.push_back({name, {}});
  }
  result.seconds = (all.getEndTime() - all.getBeginTime()).toSec();
  tf2::BufferCore transforms(ros::Duration(24 * 3600.0));
  for (const rosbag::MessageInstance& message : all) {
    const std::string& topic = message.getTopic();
    if (topic == "/tf_static") {
      if (auto tf = message.instantiate<tf2_msgs::TFMessage>()) {
        for (const auto& transform : tf->transforms) transforms.setTransform(transform, "bag", true);
      }
      continue;
    }
    const std::string stem = skeletonsTopicStem(topic);
    if (!stem.empty()) {
      const auto found = index.find(stem);
      if (found == index.end()) continue;
      auto skeletons = message.instantiate<SkeletonArray>();
      if (!skeletons) continue;
      calib::Capture capture = calibrationCapture(*skeletons);
      result.frames[stem] = skeletons->header.frame_id;
      result.recordings[found->second].captures.push_back(std::move(capture));
      continue;
    }
    // <sensor>/camera_info: the intrinsics, once.
    const std::string suffix = "/camera_info";
    if (topic.size() <= suffix.size() || topic.compare(topic.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    std::string sensor = topic.substr(0, topic.size() - suffix.size());
    if (!sensor.empty() && sensor.front() == '/') sensor.erase(0, 1);
    if (!index.count(sensor) || result.intrinsics.count(sensor)) continue;
    if (auto info = message.instantiate<sensor_msgs::CameraInfo>()) {
      try {
        result.intrinsics[sensor] = intrinsicsFromCameraInfo(*info);
      } catch (const std::invalid_argument&) {
      }
    }
  }
  for (calib::SensorRecording& recording : result.recordings) {
    std::stable_sort(recording.captures.begin(), recording.captures.end(),
                     [](const calib::Capture& a, const calib::Capture& b) { return a.stamp < b.stamp; });
    const auto frame = result.frames.find(recording.name);
    if (frame == result.frames.end()) continue;
    try {
      result.tf_poses[recording.name] =
          fromMsg(transforms.lookupTransform(world_frame, frame->second, ros::Time(0)).transform);
    } catch (const tf2::TransformException&) {
    }
  }
  return result;
}

}  // namespace skeleton_fusion
