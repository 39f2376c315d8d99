#include "skeleton_fusion/ros/bag_fusion.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/core/person_fusion.h"
#include "skeleton_fusion/ros/conversions.h"

namespace skeleton_fusion {

namespace {

const std::string kSkeletonsSuffix = "/skeletons";

// The three messages of one capture, as they arrive.
struct PendingCapture {
  SkeletonArray::ConstPtr skeletons;
  sensor_msgs::Image::ConstPtr mask;
  sensor_msgs::CameraInfo::ConstPtr info;
  bool complete() const { return skeletons && mask && info; }
  int parts() const { return (skeletons ? 1 : 0) + (mask ? 1 : 0) + (info ? 1 : 0); }
};

std::string withoutLeadingSlash(std::string topic) {
  if (!topic.empty() && topic.front() == '/') topic.erase(0, 1);
  return topic;
}

std::vector<std::string> sensorsOfBag(rosbag::View& view) {
  std::vector<std::string> sensors;
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    const std::string topic = withoutLeadingSlash(connection->topic);
    if (connection->datatype != "skeleton_fusion/SkeletonArray") continue;
    if (topic.size() <= kSkeletonsSuffix.size() ||
        topic.compare(topic.size() - kSkeletonsSuffix.size(), kSkeletonsSuffix.size(), kSkeletonsSuffix) != 0) {
      continue;
    }
    const std::string name = topic.substr(0, topic.size() - kSkeletonsSuffix.size());
    if (name == "mocap" || name.rfind("fusion", 0) == 0) continue;
    if (std::find(sensors.begin(), sensors.end(), name) == sensors.end()) sensors.push_back(name);
  }
  std::sort(sensors.begin(), sensors.end());
  return sensors;
}

}  // namespace

BagFusionSummary fuseBag(const BagFusionOptions& options,
                         const std::function<void(long, long)>& progress) {
  rosbag::Bag input(options.input, rosbag::bagmode::Read);
  rosbag::View all(input);
  BagFusionSummary summary;
  summary.sensors = options.sensors.empty() ? sensorsOfBag(all) : options.sensors;
  if (summary.sensors.empty()) {
    throw std::invalid_argument(options.input + ": no <sensor>/skeletons topic");
  }
  summary.bag_seconds = (all.getEndTime() - all.getBeginTime()).toSec();
  const int sensor_count = static_cast<int>(summary.sensors.size());

  // Which sensor and which of its three messages each topic carries.
  std::map<std::string, std::pair<int, int>> sensor_topics;  // topic -> (sensor, part 0..2)
  for (int k = 0; k < sensor_count; ++k) {
    const std::string& name = summary.sensors[k];
    for (const std::string prefix : {"", "/"}) {
      sensor_topics[prefix + name + "/skeletons"] = {k, 0};
      sensor_topics[prefix + name + "/user_mask"] = {k, 1};
      sensor_topics[prefix + name + "/camera_info"] = {k, 2};
    }
  }

  // Static transforms hold at any time: take them all first.
  tf2::BufferCore transforms(ros::Duration(24 * 3600.0));
  for (const rosbag::MessageInstance& message : rosbag::View(input, rosbag::TopicQuery("/tf_static"))) {
    if (auto tf = message.instantiate<tf2_msgs::TFMessage>()) {
      for (const auto& transform : tf->transforms) transforms.setTransform(transform, "bag", true);
    }
  }

  core::FrameGrouper<core::SensorInput> grouper(sensor_count, options.grouping);
  struct Method {
    std::string topic;
    std::unique_ptr<core::PersonFusion> fusion;
  };
  std::vector<Method> methods;
  methods.push_back({"/fusion/skeletons", std::make_unique<core::PersonFusion>(options.params)});
  for (const std::string& name : options.extra_methods) {
    core::FusionParams params = options.params;
    params.method = core::parseFusionMethod(name);
    methods.push_back({"/fusion/" + name + "/skeletons", std::make_unique<core::PersonFusion>(params)});
  }

  rosbag::Bag output(options.output, rosbag::bagmode::Write);
  output.setCompression(rosbag::compression::LZ4);
  auto fuse = [&](const core::FrameGrouper<core::SensorInput>::Group& group) {
    ++summary.groups;
    const std::vector<core::SensorInput> inputs = core::sensorInputsOf(group, sensor_count);
    for (size_t m = 0; m < methods.size(); ++m) {
      SkeletonArray fused;
      fused.header.stamp = ros::Time(group.stamp);
      fused.header.frame_id = options.world_frame;
      for (const core::PersonEstimate& estimate : methods[m].fusion->process(group.stamp, inputs)) {
        if (estimate.output.valid) fused.skeletons.push_back(toMsg(estimate.output.skeleton, estimate.track_id));
      }
      // An empty array says "nobody fused at this instant": the evaluation counts it a miss.
      output.write(methods[m].topic, fused.header.stamp, fused);
      if (m == 0 && !fused.skeletons.empty()) ++summary.fused;
    }
  };

  std::vector<std::map<ros::Time, PendingCapture>> pending(sensor_count);
  std::vector<uint16_t> user_ids(sensor_count, 0);
  const long total = static_cast<long>(all.size());
  long done = 0;
  for (const rosbag::MessageInstance& message : all) {
    if (progress && ++done % 500 == 0) progress(done, total);
    const std::string& topic = message.getTopic();
    if (topic == "/tf_static" || topic == "/mocap/skeletons") {
      output.write(topic, message.getTime(), message);
      continue;
    }
    if (topic == "/tf") {
      if (auto tf = message.instantiate<tf2_msgs::TFMessage>()) {
        for (const auto& transform : tf->transforms) transforms.setTransform(transform, "bag", false);
      }
      output.write(topic, message.getTime(), message);
      continue;
    }
    const auto found = sensor_topics.find(topic);
    if (found == sensor_topics.end()) continue;
    const int sensor = found->second.first;
    ros::Time stamp;
    PendingCapture* capture = nullptr;
    if (found->second.second == 0) {
      auto skeletons = message.instantiate<SkeletonArray>();
      if (!skeletons) continue;
      output.write(topic, message.getTime(), message);
      stamp = skeletons->header.stamp;
      capture = &pending[sensor][stamp];
      capture->skeletons = skeletons;
    } else if (found->second.second == 1) {
      auto mask = message.instantiate<sensor_msgs::Image>();
      if (!mask) continue;
      stamp = mask->header.stamp;
      capture = &pending[sensor][stamp];
      capture->mask = mask;
    } else {
      auto info = message.instantiate<sensor_msgs::CameraInfo>();
      if (!info) continue;
      stamp = info->header.stamp;
      capture = &pending[sensor][stamp];
      capture->info = info;
    }
    if (capture->complete()) {
      ++summary.captures;
      try {
        const geometry_msgs::TransformStamped to_world = transforms.lookupTransform(
            options.world_frame, capture->skeletons->header.frame_id, stamp);
        core::SensorInput input =
            sensorInputFromMessages(*capture->skeletons, *capture->mask, *capture->info,
                                    fromMsg(to_world.transform), &user_ids[sensor]);
        grouper.add(sensor, stamp.toSec(), std::move(input), message.getTime().toSec());
      } catch (const tf2::TransformException&) {
        ++summary.no_transform;
      } catch (const std::invalid_argument&) {
        ++summary.bad_captures;
      }
      pending[sensor].erase(stamp);
    }
    // Partners that have not come within a second never will.
    auto& waiting = pending[sensor];
    while (!waiting.empty() && waiting.begin()->first + ros::Duration(1.0) < stamp) {
      summary.unpaired += waiting.begin()->second.parts();
      waiting.erase(waiting.begin());
    }
    for (const auto& group : grouper.poll(message.getTime().toSec())) fuse(group);
  }
  // Whatever is still open goes out as it is.
  for (const auto& group : grouper.poll(all.getEndTime().toSec() + 10.0)) fuse(group);
  for (const auto& waiting : pending) {
    for (const auto& entry : waiting) summary.unpaired += entry.second.parts();
  }
  if (progress) progress(total, total);
  output.close();
  return summary;
}

}  // namespace skeleton_fusion
