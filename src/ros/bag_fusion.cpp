#include "skeleton_fusion/ros/bag_fusion.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/core/person_fusion.h"
#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/simulation_bag.h"
#include "skeleton_fusion/ros/simulation_messages.h"
#include "skeleton_fusion/ros/topic_names.h"
#include "skeleton_fusion/ros/bag_file.h"

namespace skeleton_fusion {

namespace {

// The three messages of one capture (or the skeletons alone, of a sensor without masks), as
// they arrive.
struct PendingCapture {
  SkeletonArray::ConstPtr skeletons;
  sensor_msgs::Image::ConstPtr mask;
  sensor_msgs::CameraInfo::ConstPtr info;
  bool complete(bool with_mask) const { return skeletons && (!with_mask || (mask && info)); }
  int parts() const { return (skeletons ? 1 : 0) + (mask ? 1 : 0) + (info ? 1 : 0); }
};

// What the reading thread hands to the fusing one: a message to copy, or a group to fuse.
struct WorkItem {
  enum Kind { kTf, kSkeletons, kGroup, kEnd } kind = kEnd;
  std::string topic;
  ros::Time time;
  tf2_msgs::TFMessage::ConstPtr tf;
  SkeletonArray::ConstPtr skeletons;
  core::FrameGrouper<core::SensorFrame>::Group group;

  static WorkItem ofTf(const std::string& topic, const ros::Time& time, tf2_msgs::TFMessage::ConstPtr tf) {
    WorkItem item;
    item.kind = kTf;
    item.topic = topic;
    item.time = time;
    item.tf = std::move(tf);
    return item;
  }
  static WorkItem ofSkeletons(const std::string& topic, const ros::Time& time, SkeletonArray::ConstPtr skeletons) {
    WorkItem item;
    item.kind = kSkeletons;
    item.topic = topic;
    item.time = time;
    item.skeletons = std::move(skeletons);
    return item;
  }
  static WorkItem ofGroup(core::FrameGrouper<core::SensorFrame>::Group group) {
    WorkItem item;
    item.kind = kGroup;
    item.group = std::move(group);
    return item;
  }
  static WorkItem end() { return WorkItem(); }
};

// A bounded first-in first-out queue between the two threads (bounded: the reader may not
// run far ahead and fill the memory with masks).
class WorkQueue {
 public:
  void push(WorkItem item) {
    std::unique_lock<std::mutex> lock(mutex_);
    not_full_.wait(lock, [this] { return items_.size() < kCapacity; });
    items_.push_back(std::move(item));
    not_empty_.notify_one();
  }
  WorkItem pop() {
    std::unique_lock<std::mutex> lock(mutex_);
    not_empty_.wait(lock, [this] { return !items_.empty(); });
    WorkItem item = std::move(items_.front());
    items_.pop_front();
    not_full_.notify_one();
    return item;
  }

 private:
  static constexpr size_t kCapacity = 256;
  std::mutex mutex_;
  std::condition_variable not_empty_, not_full_;
  std::deque<WorkItem> items_;
};

// Whether the bag has a user_mask topic for the sensor: if not, it is fused from its skeletons
// alone, as the nodelet does with a sensor that never sent a mask.
bool bagHasMasks(rosbag::View& view, const std::string& sensor) {
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    if (connection->topic == sensor + "/user_mask" || connection->topic == "/" + sensor + "/user_mask") {
      return true;
    }
  }
  return false;
}

}  // namespace

std::vector<std::string> bagSensors(rosbag::View& view) {
  std::vector<std::string> sensors;
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    if (connection->datatype != "skeleton_fusion/SkeletonArray") continue;
    const std::string name = skeletonsTopicStem(connection->topic);
    if (name.empty() || name == "mocap" || name.rfind("fusion", 0) == 0) continue;
    if (std::find(sensors.begin(), sensors.end(), name) == sensors.end()) sensors.push_back(name);
  }
  std::sort(sensors.begin(), sensors.end());
  return sensors;
}

std::vector<std::string> chosenBagSensors(const std::string& path,
                                          const std::vector<std::string>& bag_sensors,
                                          const std::vector<std::string>& requested) {
  if (bag_sensors.empty()) throw std::invalid_argument(path + ": no <sensor>/skeletons topic");
  // A sensor that is not in the bag would give nothing, silently.
  for (size_t k = 0; k < requested.size(); ++k) {
    const std::string& name = requested[k];
    const auto earlier = requested.begin() + static_cast<long>(k);
    if (std::find(requested.begin(), earlier, name) != earlier) {
      throw std::invalid_argument("sensor " + name + " is named twice");
    }
    if (std::find(bag_sensors.begin(), bag_sensors.end(), name) == bag_sensors.end()) {
      std::string known;
      for (const std::string& sensor : bag_sensors) known += (known.empty() ? "" : ", ") + sensor;
      throw std::invalid_argument(path + " has no sensor " + name + " (no " + name +
                                  "/skeletons topic); its sensors: " + known);
    }
  }
  return requested.empty() ? bag_sensors : requested;
}

BagFusionSummary fuseBag(const BagFusionOptions& options,
                         const std::function<void(long, long)>& progress) {
  rosbag::Bag input;
  openBagForReading(options.input, &input);
  rosbag::View all(input);
  BagFusionSummary summary;
  summary.sensors = chosenBagSensors(options.input, bagSensors(all), options.sensors);
  summary.bag_seconds = (all.getEndTime() - all.getBeginTime()).toSec();
  const int sensor_count = static_cast<int>(summary.sensors.size());
  const std::vector<std::string>& masks_ignored = options.sensors_without_masks;
  for (const std::string& name : masks_ignored) {
    if (name != "all" && std::find(summary.sensors.begin(), summary.sensors.end(), name) == summary.sensors.end()) {
      throw std::invalid_argument("the masks of sensor " + name + " cannot be ignored: it is not fused (" +
                                  options.input + ")");
    }
  }
  std::vector<bool> with_mask(sensor_count);
  for (int k = 0; k < sensor_count; ++k) {
    const bool ignored = std::find(masks_ignored.begin(), masks_ignored.end(), "all") != masks_ignored.end() ||
                         std::find(masks_ignored.begin(), masks_ignored.end(), summary.sensors[k]) != masks_ignored.end();
    with_mask[k] = !ignored && bagHasMasks(all, summary.sensors[k]);
    if (!with_mask[k]) summary.sensors_without_masks.push_back(summary.sensors[k]);
  }

  // Which sensor and which of its three messages each topic carries.
  std::map<std::string, std::pair<int, int>> sensor_topics;  // topic -> (sensor, part 0..2)
  for (int k = 0; k < sensor_count; ++k) {
    const std::string& name = summary.sensors[k];
    for (const std::string prefix : {"", "/"}) {
      sensor_topics[prefix + name + "/skeletons"] = {k, 0};
      if (!with_mask[k]) continue;  // its camera_info, if any, is not used either
      sensor_topics[prefix + name + "/user_mask"] = {k, 1};
      sensor_topics[prefix + name + "/camera_info"] = {k, 2};
    }
  }

  // --rig: the sensors' poses from a rig file; the bag's transforms of those frames are dropped.
  tf2_msgs::TFMessage rig_tf;
  std::set<std::string> rig_frames;
  if (!options.rig_file.empty()) {
    const sim::RigConfig rig = sim::loadRigConfig(options.rig_file);
    if (rig.world_frame != options.world_frame) {
      throw std::invalid_argument(options.rig_file + ": its world frame " + rig.world_frame +
                                  " is not the fusion's, " + options.world_frame + " (--world-frame)");
    }
    for (const std::string& name : summary.sensors) {
      const bool there = std::any_of(rig.sensors.begin(), rig.sensors.end(),
                                     [&name](const sim::SensorConfig& sensor) { return sensor.name == name; });
      if (!there) throw std::invalid_argument(options.rig_file + " has no sensor " + name + " of " + options.input);
    }
    rig_tf.transforms = sensorTransforms(rig, all.getBeginTime());
    for (const auto& transform : rig_tf.transforms) rig_frames.insert(transform.child_frame_id);
  }
  // The bag's transforms but those the rig file replaces.
  const auto without_rig_frames = [&rig_frames](const tf2_msgs::TFMessage& tf) {
    tf2_msgs::TFMessage kept;
    for (const auto& transform : tf.transforms) {
      if (!rig_frames.count(transform.child_frame_id)) kept.transforms.push_back(transform);
    }
    return kept;
  };

  // Static transforms hold at any time: take them all first.
  tf2::BufferCore transforms(ros::Duration(24 * 3600.0));
  for (const rosbag::MessageInstance& message : rosbag::View(input, rosbag::TopicQuery("/tf_static"))) {
    if (auto tf = message.instantiate<tf2_msgs::TFMessage>()) {
      for (const auto& transform : without_rig_frames(*tf).transforms) transforms.setTransform(transform, "bag", true);
    }
  }
  for (const auto& transform : rig_tf.transforms) transforms.setTransform(transform, "rig", true);

  core::FrameGrouper<core::SensorFrame> grouper(sensor_count, options.grouping);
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

  // Two threads, so that reading the bag (LZ4, deserialising, pairing, grouping) and fusing
  // run at once: the reader hands groups and messages to copy, in bag order, to this thread,
  // which alone fuses and writes. The output is the same as with one thread.
  WorkQueue queue;
  const auto latched_header = latchedTfStaticHeader();
  std::string reader_error;
  std::thread reader([&]() {
    try {
      std::vector<std::map<ros::Time, PendingCapture>> pending(sensor_count);
      const long total = static_cast<long>(all.size());
      long done = 0;
      auto hand_over = [&](std::vector<core::FrameGrouper<core::SensorFrame>::Group> groups) {
        for (auto& group : groups) queue.push(WorkItem::ofGroup(std::move(group)));
      };
      for (const rosbag::MessageInstance& message : all) {
        if (progress && ++done % 500 == 0) progress(done, total);
        const std::string& topic = message.getTopic();
        if (topic == "/tf_static" || topic == "/tf") {
          if (auto tf = message.instantiate<tf2_msgs::TFMessage>()) {
            if (!rig_frames.empty()) tf = boost::make_shared<tf2_msgs::TFMessage>(without_rig_frames(*tf));
            if (topic == "/tf") {
              for (const auto& transform : tf->transforms) transforms.setTransform(transform, "bag", false);
            }
            if (!tf->transforms.empty()) queue.push(WorkItem::ofTf(topic, message.getTime(), tf));
          }
          continue;
        }
        if (topic == "/mocap/skeletons") {
          if (auto truth = message.instantiate<SkeletonArray>()) {
            queue.push(WorkItem::ofSkeletons(topic, message.getTime(), truth));
          }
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
          queue.push(WorkItem::ofSkeletons(topic, message.getTime(), skeletons));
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
        if (capture->complete(with_mask[sensor])) {
          ++summary.captures;
          try {
            const geometry_msgs::TransformStamped to_world = transforms.lookupTransform(
                options.world_frame, capture->skeletons->header.frame_id, stamp);
            CaptureProblems problems;
            core::SensorFrame input = sensorFrameFromMessages(
                *capture->skeletons, capture->mask.get(), capture->info.get(), fromMsg(to_world.transform),
                options.max_joint_distance, &problems);
            input.name = summary.sensors[sensor];
            const std::string where = input.name + " at " + std::to_string(stamp.toSec()) + " s: ";
            if (!problems.far_joints.empty()) {
              if (summary.far_joints == 0) {
                summary.first_far_joint = where + core::describeFarJoints(problems.far_joints, options.max_joint_distance);
              }
              summary.far_joints += static_cast<long>(problems.far_joints.size());
            }
            if (!problems.refused_mask.empty()) {
              if (summary.refused_masks == 0) summary.first_refused_mask = where + problems.refused_mask;
              ++summary.refused_masks;
            }
            if (!problems.unlabelled_users.empty()) {
              if (summary.unlabelled_users == 0) summary.first_unlabelled_user = where + describeUnlabelledUsers(problems);
              summary.unlabelled_users += static_cast<long>(problems.unlabelled_users.size());
            }
            if (!problems.users_without_pixels.empty()) {
              if (summary.users_without_pixels == 0) {
                summary.first_user_without_pixels = where + describeUsersWithoutPixels(problems);
              }
              summary.users_without_pixels += static_cast<long>(problems.users_without_pixels.size());
            }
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
        hand_over(grouper.poll(message.getTime().toSec()));
      }
      // Whatever is still open goes out as it is.
      hand_over(grouper.poll(all.getEndTime().toSec() + 10.0));
      for (const auto& waiting : pending) {
        for (const auto& entry : waiting) summary.unpaired += entry.second.parts();
      }
      if (progress) progress(total, total);
    } catch (const std::exception& error) {
      reader_error = error.what();
    }
    queue.push(WorkItem::end());
  });

  try {
    rosbag::Bag output(options.output, rosbag::bagmode::Write);
    output.setCompression(rosbag::compression::LZ4);
    if (!rig_tf.transforms.empty()) output.write("/tf_static", all.getBeginTime(), rig_tf, latched_header);
    for (WorkItem item = queue.pop(); item.kind != WorkItem::kEnd; item = queue.pop()) {
      if (item.kind == WorkItem::kTf) {
        // /tf_static latched (see latchedTfStaticHeader), so that the output plays alike.
        if (item.topic == "/tf_static") {
          output.write(item.topic, item.time, *item.tf, latched_header);
        } else {
          output.write(item.topic, item.time, *item.tf);
        }
        continue;
      }
      if (item.kind == WorkItem::kSkeletons) {
        output.write(item.topic, item.time, *item.skeletons);
        continue;
      }
      ++summary.groups;
      const double stamp = item.group.stamp;
      const std::vector<core::SensorFrame> inputs = core::sensorFramesOf(std::move(item.group), sensor_count);
      const std::vector<Eigen::Vector3d> positions = core::observingSensorPositions(inputs);
      for (size_t m = 0; m < methods.size(); ++m) {
        SkeletonArray fused;
        fused.header.stamp = ros::Time(stamp);
        fused.header.frame_id = options.world_frame;
        for (const core::PersonEstimate& estimate : methods[m].fusion->process(stamp, inputs)) {
          if (!estimate.output.valid) continue;
          core::Skeleton skeleton = estimate.output.skeleton;
          summary.withheld_joints += static_cast<long>(
              core::withholdImplausibleJoints(&skeleton, positions, options.max_joint_distance).size());
          if (skeleton.validJointCount() > 0) fused.skeletons.push_back(toMsg(skeleton, estimate.track_id));
        }
        // An empty array says "nobody fused at this instant": the evaluation counts it a miss.
        output.write(methods[m].topic, fused.header.stamp, fused);
        if (m == 0 && !fused.skeletons.empty()) ++summary.fused;
      }
    }
  } catch (...) {
    // Let the reader finish (it blocks on a full queue otherwise), then report.
    for (WorkItem item = queue.pop(); item.kind != WorkItem::kEnd; item = queue.pop()) {
    }
    reader.join();
    throw;
  }
  reader.join();
  if (!reader_error.empty()) throw std::runtime_error(options.input + ": " + reader_error);
  summary.tracking = methods.front().fusion->trackingStats();
  return summary;
}

}  // namespace skeleton_fusion
