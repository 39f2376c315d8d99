#include "skeleton_fusion/ros/xtion_driver_ros.h"

#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2/exceptions.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/driver/external_skeleton_labels.h"
#include "skeleton_fusion/driver/nite2_library.h"
#include "skeleton_fusion/driver/nite2_user_tracker.h"
#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/param_reading.h"
#include "skeleton_fusion/ros/topic_names.h"

namespace skeleton_fusion {

namespace {

constexpr int kReadTimeoutMs = 200;  // the thread checks for a stop at least this often
constexpr double kRetryPeriod = 1.0;  // s between attempts to open the device

std::string lastNamespacePart(const std::string& ns) {
  const size_t slash = ns.find_last_of('/');
  return slash == std::string::npos ? ns : ns.substr(slash + 1);
}

// Intrinsics at one resolution, as a CameraInfo of `header`.
sensor_msgs::CameraInfo cameraInfoMessage(const std_msgs::Header& header,
                                          const core::CameraIntrinsics& k) {
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = k.width;
  info.height = k.height;
  info.K = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
  info.distortion_model = "plumb_bob";
  info.D = {0, 0, 0, 0, 0};
  return info;
}

}  // namespace

XtionDriverRos::XtionDriverRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name)
    : nh_(nh), pnh_(pnh), name_(name), diagnostics_(nh, pnh, name) {
  pnh_.param<std::string>("device_id", device_id_, "#1");
  pnh_.param<std::string>("sensor_name", sensor_name_, lastNamespacePart(nh_.getNamespace()));
  pnh_.param("publish_depth", publish_depth_, false);
  pnh_.param<std::string>("nite2_path", nite2_path_, "");
  pnh_.param("use_nite", use_nite_, true);
  pnh_.param<std::string>("external_skeletons", external_topic_, "");
  // A refused parameter throws, before anything starts.
  if (sensor_name_.empty()) {
    throw std::invalid_argument("~sensor_name is empty and the namespace gives none");
  }
  mode_.width = static_cast<int>(numberParam(pnh_, "width", mode_.width));
  mode_.height = static_cast<int>(numberParam(pnh_, "height", mode_.height));
  mode_.fps = static_cast<int>(numberParam(pnh_, "fps", mode_.fps));
  external_max_age_ = numberParam(pnh_, "external_max_age", external_max_age_);
  driver::DepthUserSegmenterParams background;
  background.learning_frames =
      static_cast<int>(numberParam(pnh_, "background/learning_frames", background.learning_frames));
  background.foreground_threshold_mm =
      numberParam(pnh_, "background/foreground_threshold_mm", background.foreground_threshold_mm);
  background.min_user_pixels =
      static_cast<int>(numberParam(pnh_, "background/min_user_pixels", background.min_user_pixels));
  background.max_depth_mm =
      static_cast<int>(numberParam(pnh_, "background/max_depth_mm", background.max_depth_mm));
  background.max_users = static_cast<int>(numberParam(pnh_, "background/max_users", background.max_users));
  background.max_depth_step_mm =
      static_cast<int>(numberParam(pnh_, "background/max_depth_step_mm", background.max_depth_step_mm));
  segmenter_ = std::make_unique<driver::DepthUserSegmenter>(background);  // validates
  optical_frame_ = withoutLeadingSlash(stringParam(pnh_, "frame_prefix", "")) + sensor_name_ +
                   "_depth_optical_frame";

  skeletons_publisher_ = nh_.advertise<SkeletonArray>("skeletons", 5);
  mask_publisher_ = nh_.advertise<sensor_msgs::Image>("user_mask", 5);
  info_publisher_ = nh_.advertise<sensor_msgs::CameraInfo>("camera_info", 5);
  if (publish_depth_) {
    depth_publisher_ = nh_.advertise<sensor_msgs::Image>("depth/image_raw", 5);
    depth_info_publisher_ = nh_.advertise<sensor_msgs::CameraInfo>("depth/camera_info", 5);
  }
  relearn_service_ = pnh_.advertiseService("relearn_background", &XtionDriverRos::onRelearn, this);
  if (!external_topic_.empty()) {
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
    external_subscriber_ =
        nh_.subscribe(external_topic_, 5, &XtionDriverRos::onExternalSkeletons, this);
  }
  diagnostics_.setHardwareID(device_id_);
  diagnostics_.add("device", this, &XtionDriverRos::diagnose);
  reported_at_ = ros::WallTime::now();
  // The updater publishes once per ~diagnostic_period (1 s); the timer only asks often enough.
  diagnostics_timer_ = nh_.createTimer(ros::Duration(0.5), [this](const ros::TimerEvent&) {
    diagnostics_.update();
  });
  thread_ = std::thread(&XtionDriverRos::run, this);
  ROS_INFO_NAMED(name_, "xtion driver %s: device %s, depth %dx%d at %d Hz, frame %s",
                 sensor_name_.c_str(), device_id_.c_str(), mode_.width, mode_.height, mode_.fps,
                 optical_frame_.c_str());
}

XtionDriverRos::~XtionDriverRos() {
  diagnostics_timer_.stop();
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
}

void XtionDriverRos::noteError(const std::string& error) {
  std::lock_guard<std::mutex> lock(status_mutex_);
  status_.last_error = error;
}

void XtionDriverRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  Status now;
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    now = status_;
  }
  const ros::WallTime time = ros::WallTime::now();
  const double elapsed = (time - reported_at_).toSec();
  const double fps = elapsed > 0.0 ? (now.frames - frames_reported_) / elapsed : 0.0;
  frames_reported_ = now.frames;
  reported_at_ = time;

  status.hardware_id = now.open && !now.serial.empty() ? now.serial : device_id_;
  if (!now.open) {
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR,
                   "device " + device_id_ + " not open" +
                       (now.last_error.empty() ? "" : ": " + now.last_error));
  } else if (fps <= 0.0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no frames from " + now.uri);
  } else {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%.1f frames per second, %s", fps,
                    now.mode.c_str());
  }
  status.add("sensor", sensor_name_);
  status.add("device_id", device_id_);
  status.add("device open", now.open);
  status.add("uri", now.uri);
  status.add("serial", now.serial);
  status.addf("frames per second", "%.1f", fps);
  status.add("frames published", now.frames);
  status.add("mode", now.mode);
  status.add("last error", now.last_error);
}

void XtionDriverRos::sleepInterruptibly(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!stopping_ && ros::ok() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void XtionDriverRos::run() {
  while (!stopping_ && ros::ok()) {
    if (!device_.isOpen() && !openDevice()) {
      sleepInterruptibly(kRetryPeriod);
      continue;
    }
    capture();
  }
  closeDevice();
}

bool XtionDriverRos::openDevice() {
  std::string error;
  if (!device_.open(device_id_, mode_, &error)) {
    ROS_ERROR_THROTTLE_NAMED(10.0, name_, "xtion driver %s: %s; retrying every %.0f s",
                             sensor_name_.c_str(), error.c_str(), kRetryPeriod);
    noteError(error);
    return false;
  }
  for (const std::string& warning : device_.warnings()) {
    ROS_WARN_NAMED(name_, "xtion driver %s: %s", sensor_name_.c_str(), warning.c_str());
  }
  std::string nite_problem;
  if (use_nite_ && !nite_tried_) {
    nite_tried_ = true;  // said once, with every path tried
    const std::vector<std::string> candidates =
        driver::nite2CandidatePaths(nite2_path_, driver::Nite2Environment::fromProcess());
    std::string note;
    nite_ = driver::acquireNite2(candidates, &error, &note);  // OpenNI2 is initialised by now
    if (!nite_) {
      ROS_WARN_NAMED(name_, "xtion driver %s: NiTE2 not loaded, so no skeletons from it; user "
                     "masks come from the depth alone%s. Tried:\n%s", sensor_name_.c_str(),
                     external_topic_.empty() ? "" : " and skeletons from ~external_skeletons",
                     error.c_str());
      nite_problem = "NiTE2 not loaded";
    } else {
      ROS_INFO_NAMED(name_, "xtion driver %s: NiTE %s from %s (%d holders in this process)",
                     sensor_name_.c_str(), nite_->versionString().c_str(),
                     nite_->loadedPath().c_str(), driver::nite2Holders());
      if (!note.empty()) ROS_WARN_NAMED(name_, "xtion driver %s: %s", sensor_name_.c_str(), note.c_str());
    }
  }
  if (nite_) {
    tracker_ = std::make_unique<driver::Nite2UserTracker>(nite_);
    if (!tracker_->open(device_.nativeDevice(), &error)) {
      ROS_WARN_NAMED(name_, "xtion driver %s: NiTE2's user tracker did not start (%s); user masks "
                     "from the depth alone", sensor_name_.c_str(), error.c_str());
      noteError(error);
      tracker_.reset();
      nite_problem = "NiTE2's user tracker did not start";
    }
  }
  ROS_INFO_NAMED(name_, "xtion driver %s: opened %s (%s), %s", sensor_name_.c_str(),
                 device_.info().uri.c_str(), device_.info().name.c_str(),
                 tracker_ ? "skeletons from NiTE2" : "no NiTE2 tracker");
  std::lock_guard<std::mutex> lock(status_mutex_);
  status_.open = true;
  status_.uri = device_.info().uri;
  status_.serial = device_.serial();
  if (tracker_) {
    status_.mode = "NiTE2 " + nite_->versionString();
  } else {
    status_.mode = "depth only (" +
                   (use_nite_ ? (nite_problem.empty() ? std::string("NiTE2 not loaded") : nite_problem)
                              : std::string("~use_nite false")) +
                   ")";
  }
  return true;
}

void XtionDriverRos::closeDevice() {
  tracker_.reset();
  device_.close();
  std::lock_guard<std::mutex> lock(status_mutex_);
  status_.open = false;
}

void XtionDriverRos::capture() {
  std::string error;
  const driver::OpenNi2Device::ReadResult result = device_.readDepth(kReadTimeoutMs, &depth_, &error);
  if (result == driver::OpenNi2Device::ReadResult::kDisconnected) {
    ROS_WARN_NAMED(name_, "xtion driver %s: device lost (%s); reopening", sensor_name_.c_str(),
                   error.c_str());
    noteError(error);
    closeDevice();
    return;
  }
  if (result != driver::OpenNi2Device::ReadResult::kFrame) {
    if (!error.empty()) {
      ROS_WARN_THROTTLE_NAMED(10.0, name_, "xtion driver %s: %s", sensor_name_.c_str(), error.c_str());
      noteError(error);
    }
    return;
  }
  const double received = ros::Time::now().toSec();
  SkeletonArray skeletons;
  if (tracker_) {
    // Waits for NiTE at most kReadTimeoutMs too: a stop is seen within that.
    driver::TrackedUsersFrame users;
    if (tracker_->readFrame(kReadTimeoutMs, &users, &error) ==
        driver::Nite2UserTracker::ReadResult::kFrame) {
      const ros::Time stamp(clock_.toHost(users.timestamp_us, received));
      for (const driver::TrackedUser& user : users.users) {
        if (user.skeleton_tracked) skeletons.skeletons.push_back(toMsg(user.skeleton, user.user_id));
      }
      publish(stamp, users.user_map, users.width, users.height, std::move(skeletons), depth_);
      return;
    }
    ROS_WARN_THROTTLE_NAMED(10.0, name_, "xtion driver %s: NiTE2 frame not read (%s)",
                            sensor_name_.c_str(), error.c_str());
    noteError(error);
    return;
  }
  const ros::Time stamp(clock_.toHost(depth_.timestamp_us, received));
  std::vector<uint16_t> labels;
  {
    std::lock_guard<std::mutex> lock(segmenter_mutex_);
    labels = segmenter_->segment(depth_.depth_mm.data(), depth_.width, depth_.height);
  }
  {
    std::lock_guard<std::mutex> lock(external_mutex_);
    if (external_ && std::abs((external_->header.stamp - stamp).toSec()) <= external_max_age_) {
      skeletons.skeletons = external_->skeletons;
    }
  }
  if (!skeletons.skeletons.empty()) {
    // The detector's user ids are its own: each skeleton takes the label of the segmentation's
    // user under its joints (0, fused without a mask, when none).
    std::vector<core::Skeleton> in_optical;
    for (const Skeleton& skeleton : skeletons.skeletons) in_optical.push_back(fromMsg(skeleton));
    const std::vector<uint16_t> ids = driver::maskLabelsOfSkeletons(
        in_optical, labels,
        core::intrinsicsFromFieldOfView(device_.horizontalFieldOfView(),
                                        device_.verticalFieldOfView(), depth_.width, depth_.height));
    for (size_t s = 0; s < ids.size(); ++s) skeletons.skeletons[s].user_id = ids[s];
  }
  publish(stamp, labels, depth_.width, depth_.height, std::move(skeletons), depth_);
}

void XtionDriverRos::publish(const ros::Time& stamp, const std::vector<uint16_t>& labels,
                             int width, int height, SkeletonArray skeletons,
                             const driver::OpenNi2Device::DepthFrame& depth) {
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = optical_frame_;

  sensor_msgs::Image mask;
  mask.header = header;
  mask.width = width;
  mask.height = height;
  mask.encoding = "mono8";
  mask.step = width;
  mask.data.resize(labels.size());
  std::transform(labels.begin(), labels.end(), mask.data.begin(),
                 [](uint16_t label) { return static_cast<uint8_t>(std::min<uint16_t>(label, 255)); });

  // Intrinsics from the fields of view, at the mask's resolution (pixel centres at integers).
  const double horizontal_fov = device_.horizontalFieldOfView();
  const double vertical_fov = device_.verticalFieldOfView();
  const sensor_msgs::CameraInfo info = cameraInfoMessage(
      header, core::intrinsicsFromFieldOfView(horizontal_fov, vertical_fov, width, height));

  skeletons.header = header;
  skeletons_publisher_.publish(skeletons);
  mask_publisher_.publish(mask);
  info_publisher_.publish(info);
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    ++status_.frames;
  }
  if (publish_depth_ && (depth_publisher_.getNumSubscribers() > 0 ||
                         depth_info_publisher_.getNumSubscribers() > 0)) {
    // The depth and its own intrinsics, at its resolution (the mask's may differ: NiTE's).
    depth_info_publisher_.publish(cameraInfoMessage(
        header,
        core::intrinsicsFromFieldOfView(horizontal_fov, vertical_fov, depth.width, depth.height)));
    sensor_msgs::Image image;
    image.header = header;
    image.width = depth.width;
    image.height = depth.height;
    image.encoding = "16UC1";
    image.step = 2 * depth.width;
    image.data.resize(image.step * image.height);
    std::memcpy(image.data.data(), depth.depth_mm.data(), image.data.size());
    depth_publisher_.publish(image);
  }
}

void XtionDriverRos::onExternalSkeletons(const SkeletonArray::ConstPtr& skeletons) {
  auto moved = boost::make_shared<SkeletonArray>();
  moved->header.stamp = skeletons->header.stamp;
  moved->header.frame_id = optical_frame_;
  try {
    const Eigen::Isometry3d to_optical = fromMsg(tf_buffer_.lookupTransform(
        optical_frame_, skeletons->header.frame_id, skeletons->header.stamp,
        ros::Duration(0.05)).transform);
    for (const Skeleton& skeleton : skeletons->skeletons) {
      moved->skeletons.push_back(
          toMsg(core::transformed(fromMsg(skeleton), to_optical), skeleton.user_id));
    }
  } catch (const tf2::TransformException& error) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_, "xtion driver %s: external skeletons in %s not moved to %s (%s)",
                            sensor_name_.c_str(), skeletons->header.frame_id.c_str(),
                            optical_frame_.c_str(), error.what());
    return;
  }
  std::lock_guard<std::mutex> lock(external_mutex_);
  external_ = moved;
}

bool XtionDriverRos::onRelearn(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(segmenter_mutex_);
  segmenter_->reset();
  ROS_INFO_NAMED(name_, "xtion driver %s: learning the background again", sensor_name_.c_str());
  return true;
}

}  // namespace skeleton_fusion
