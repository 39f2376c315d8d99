#include "skeleton_fusion/ros/openni_tracker_adapter_ros.h"

#include <tf2/exceptions.h>

#include <stdexcept>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/config/joint_map_file.h"
#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/package_files.h"
#include "skeleton_fusion/ros/param_reading.h"
#include "skeleton_fusion/ros/topic_names.h"

namespace skeleton_fusion {

namespace {
}  // namespace

OpenniTrackerAdapterRos::OpenniTrackerAdapterRos(ros::NodeHandle nh, ros::NodeHandle pnh,
                                                 const std::string& name)
    : nh_(nh), pnh_(pnh), name_(name), collector_(0) {
  const std::string map_file =
      stringParam(pnh_, "joint_map", packageFile("config/joint_map_openni.yaml"));
  map_ = loadJointMap(map_file);
  collector_ = adapters::TrackerFrameCollector(map_.sourceCount());
  tf_prefix_ = withoutLeadingSlash(stringParam(pnh_, "tf_prefix", ""));
  parent_frame_ = withoutLeadingSlash(stringParam(pnh_, "parent_frame", "openni_depth_frame"));
  output_frame_ = withoutLeadingSlash(stringParam(pnh_, "output_frame", ""));
  const double rate = numberParam(pnh_, "rate", 30.0);
  if (!(rate > 0.0 && rate <= 120.0)) {
    throw std::invalid_argument("~rate " + std::to_string(rate) + " Hz is not in (0, 120]");
  }
  max_age_ = numberParam(pnh_, "max_age", max_age_);
  if (!(max_age_ > 0.0)) {
    throw std::invalid_argument("~max_age " + std::to_string(max_age_) + " s is not above 0");
  }
  pnh_.param("swap_left_right", swap_left_right_, false);

  const std::string sensor = stringParam(pnh_, "sensor_name", "xtion1");
  if (sensor.empty()) throw std::invalid_argument("~sensor_name is empty");

  // The output is named in the loader's namespace, whichever manager runs the nodelet.
  const std::string topic = nameInNamespaceOf(pnh_.getNamespace(), sensor + "/skeletons");
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
  skeletons_publisher_ = nh_.advertise<SkeletonArray>(topic, 5);
  tf_subscriber_ = nh_.subscribe("/tf", 100, &OpenniTrackerAdapterRos::onTf, this);
  timer_ = nh_.createTimer(ros::Duration(1.0 / rate), [this](const ros::TimerEvent&) { publish(); });
  ROS_INFO_NAMED(name_, "openni tracker adapter: frames %s<joint>_<user> under %s -> %s at %.1f Hz "
                 "(joint map %s)", tf_prefix_.c_str(),
                 parent_frame_.empty() ? "any parent" : parent_frame_.c_str(),
                 skeletons_publisher_.getTopic().c_str(), rate, map_file.c_str());
}

void OpenniTrackerAdapterRos::onTf(const tf2_msgs::TFMessage::ConstPtr& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const geometry_msgs::TransformStamped& transform : message->transforms) {
    const std::string parent = withoutLeadingSlash(transform.header.frame_id);
    if (!parent_frame_.empty() && parent != parent_frame_) continue;
    const auto name =
        adapters::parseTrackerFrame(transform.child_frame_id, tf_prefix_, map_.source_joints);
    if (!name) continue;
    if (seen_parent_.empty()) seen_parent_ = parent;
    if (parent != seen_parent_) {
      ROS_WARN_THROTTLE_NAMED(5.0, name_,
                              "openni tracker adapter: %s is a child of %s, the others of %s: "
                              "left out (set ~parent_frame)",
                              transform.child_frame_id.c_str(), parent.c_str(),
                              seen_parent_.c_str());
      continue;
    }
    const geometry_msgs::Vector3& t = transform.transform.translation;
    collector_.add(*name, Eigen::Vector3d(t.x, t.y, t.z), transform.header.stamp.toSec());
  }
}

void OpenniTrackerAdapterRos::publish() {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  const auto users = collector_.skeletons(map_, now.toSec(), max_age_);
  const std::string parent = !seen_parent_.empty() ? seen_parent_ : parent_frame_;
  const std::string output_frame = !output_frame_.empty() ? output_frame_ : parent;
  Eigen::Isometry3d to_output = Eigen::Isometry3d::Identity();
  if (!users.empty() && output_frame != parent) {
    try {
      to_output = fromMsg(tf_buffer_.lookupTransform(output_frame, parent, ros::Time(0)).transform);
    } catch (const tf2::TransformException& error) {
      ROS_WARN_THROTTLE_NAMED(5.0, name_,
                              "openni tracker adapter: skeletons not published: %s not moved to "
                              "%s (%s)", parent.c_str(), output_frame.c_str(), error.what());
      return;
    }
  }
  SkeletonArray skeletons;
  skeletons.header.frame_id = output_frame;
  skeletons.header.stamp = now;
  double newest = 0.0;
  for (const auto& user : users) {
    core::Skeleton skeleton = core::transformed(user.skeleton, to_output);
    if (swap_left_right_) skeleton = core::mirrored(skeleton);
    skeletons.skeletons.push_back(toMsg(skeleton, user.user_id));
    newest = std::max(newest, user.newest_stamp);
  }
  if (!users.empty()) {
    // No joint newer than the last capture: the same capture again, not published twice.
    if (newest <= last_stamp_) return;
    skeletons.header.stamp = ros::Time(newest);
    last_stamp_ = newest;
  }
  skeletons_publisher_.publish(skeletons);
}

}  // namespace skeleton_fusion
