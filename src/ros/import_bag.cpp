#include "skeleton_fusion/ros/import_bag.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include <filesystem>
#include <stdexcept>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/simulation_bag.h"

namespace skeleton_fusion {

namespace {

geometry_msgs::TransformStamped transformMessage(const Eigen::Isometry3d& child_to_parent,
                                                 const std::string& parent,
                                                 const std::string& child, const ros::Time& stamp) {
  geometry_msgs::TransformStamped transform;
  transform.header.stamp = stamp;
  transform.header.frame_id = parent;
  transform.child_frame_id = child;
  transform.transform = toMsg(child_to_parent);
  return transform;
}

}  // namespace

Eigen::Isometry3d defaultImportedSensorPose() {
  return core::PinholeCamera::lookingAt(core::CameraIntrinsics(), Eigen::Vector3d(0.0, 0.0, 1.0),
                                        Eigen::Vector3d(1.0, 0.0, 1.0))
      .worldToCamera()
      .inverse();
}

ImportBagSummary writeImportBag(const import::Recording& recording, import::OutputKind output,
                                const ImportBagOptions& options) {
  ImportBagSummary summary;
  const bool sensor = output == import::OutputKind::kSensor;
  summary.topic = sensor ? "/" + options.sensor + "/skeletons" : "/mocap/skeletons";
  summary.frame = sensor ? options.sensor + "_depth_optical_frame" : options.truth_frame;

  const bool append = options.append && std::filesystem::exists(options.output);
  rosbag::Bag bag;
  try {
    if (append) {
      {
        rosbag::Bag existing(options.output, rosbag::bagmode::Read);
        rosbag::View view(existing);
        for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
          if (connection->topic == summary.topic) {
            throw std::runtime_error(options.output + " already has " + summary.topic +
                                     ": import under another --sensor name, or into a new bag");
          }
        }
      }
      bag.open(options.output, rosbag::bagmode::Append);
    } else {
      bag.open(options.output, rosbag::bagmode::Write);
    }
  } catch (const rosbag::BagException& error) {
    throw std::runtime_error(options.output + ": cannot " + std::string(append ? "append to" : "write") +
                             " the bag: " + error.what());
  }
  bag.setCompression(rosbag::compression::LZ4);
  const ros::Time first = ros::Time(recording.frames.empty() ? 1.0 : recording.frames.front().stamp);
  if (sensor) {
    tf2_msgs::TFMessage tf_static;
    tf_static.transforms.push_back(
        transformMessage(options.sensor_to_world, options.world_frame, summary.frame, first));
    bag.write("/tf_static", first, tf_static, latchedTfStaticHeader());
    summary.tf_written = true;
  }
  for (const import::ImportedFrame& frame : recording.frames) {
    SkeletonArray message;
    message.header.stamp = ros::Time(frame.stamp);
    message.header.frame_id = summary.frame;
    if (frame.skeleton.validJointCount() > 0) {
      message.skeletons.push_back(toMsg(frame.skeleton, static_cast<uint16_t>(options.user_id)));
      ++summary.skeletons;
    }
    bag.write(summary.topic, message.header.stamp, message);
    ++summary.messages;
  }
  bag.close();
  return summary;
}

}  // namespace skeleton_fusion
