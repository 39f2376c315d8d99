#include "skeleton_fusion/ros/calibration_ros.h"

#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "skeleton_fusion/calib/calibrated_rig.h"
#include "skeleton_fusion/calib/calibration_progress.h"
#include "skeleton_fusion/ros/calibration_bag.h"
#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/param_reading.h"
#include "skeleton_fusion/ros/skeleton_markers.h"

namespace skeleton_fusion {

namespace {

// m: how far a frustum is drawn from its sensor.
constexpr double kFrustumDepth = 1.5;

// A sensor's field of view as lines from its centre to the corners of its image at
// kFrustumDepth, and the rectangle joining them.
visualization_msgs::Marker frustumMarker(const sim::SensorConfig& sensor, const std::string& frame, int id,
                                         const std::string& ns, const std_msgs::ColorRGBA& colour) {
  visualization_msgs::Marker marker;
  marker.header.frame_id = frame;
  marker.header.stamp = ros::Time(0);
  marker.ns = ns;
  marker.id = id;
  marker.type = visualization_msgs::Marker::LINE_LIST;
  marker.action = visualization_msgs::Marker::ADD;
  marker.pose.orientation.w = 1.0;
  marker.scale.x = 0.01;
  marker.color = colour;
  const core::PinholeCamera camera = sensor.camera();
  const core::CameraIntrinsics& k = sensor.intrinsics;
  const Eigen::Isometry3d to_world = camera.worldToCamera().inverse();
  std::vector<Eigen::Vector3d> corners;
  for (const auto& [u, v] : {std::pair<double, double>{0.0, 0.0}, {double(k.width), 0.0},
                             {double(k.width), double(k.height)}, {0.0, double(k.height)}}) {
    const Eigen::Vector3d ray((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
    corners.push_back(to_world * (kFrustumDepth * ray));
  }
  for (size_t c = 0; c < corners.size(); ++c) {
    marker.points.push_back(pointMsg(to_world.translation()));
    marker.points.push_back(pointMsg(corners[c]));
    marker.points.push_back(pointMsg(corners[c]));
    marker.points.push_back(pointMsg(corners[(c + 1) % corners.size()]));
  }
  return marker;
}

}  // namespace

CalibrationRos::CalibrationRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name)
    : nh_(nh), pnh_(pnh), name_(name) {
  const std::vector<std::string> sensors = stringListParam(pnh_, "sensors", {"xtion1", "xtion2", "xtion3"});
  if (sensors.size() < 2 || sensors.size() > 16) {
    throw std::invalid_argument("~sensors lists " + std::to_string(sensors.size()) +
                                " sensors; a calibration needs 2 to 16");
  }
  for (size_t k = 0; k < sensors.size(); ++k) {
    for (size_t j = 0; j < k; ++j) {
      if (sensors[j] == sensors[k]) throw std::invalid_argument("~sensors names " + sensors[k] + " twice");
    }
  }
  output_ = stringParam(pnh_, "output", "");
  if (output_.empty()) throw std::invalid_argument("~output is not set: it names the rig file to write");
  initial_rig_path_ = stringParam(pnh_, "rig", "");
  if (!initial_rig_path_.empty()) initial_rig_ = sim::loadRigConfig(initial_rig_path_);
  params_.reference = stringParam(pnh_, "reference", "");
  if (!params_.reference.empty() && std::find(sensors.begin(), sensors.end(), params_.reference) == sensors.end()) {
    throw std::invalid_argument("~reference " + params_.reference + " is not one of ~sensors");
  }
  world_frame_ = frameParam(pnh_, "world_frame", "world");
  duration_ = numberParam(pnh_, "duration", 60.0);
  if (!(duration_ >= 5.0 && duration_ <= 3600.0)) {
    throw std::invalid_argument("~duration " + std::to_string(duration_) + " s must be within 5..3600");
  }
  estimate_every_ = numberParam(pnh_, "estimate_every", 10.0);
  if (!(estimate_every_ == 0.0 || (estimate_every_ >= 2.0 && estimate_every_ <= 600.0))) {
    throw std::invalid_argument("~estimate_every " + std::to_string(estimate_every_) +
                                " s must be 0 (no estimates) or within 2..600");
  }
  for (const std::string& sensor : sensors) recordings_.push_back({sensor, {}});
  frustums_ = pnh_.advertise<visualization_msgs::MarkerArray>("frustums", 1, true);
  for (size_t k = 0; k < sensors.size(); ++k) {
    subscribers_.push_back(nh_.subscribe<SkeletonArray>(
        sensors[k] + "/skeletons", 100, [this, k](const SkeletonArray::ConstPtr& m) { onSkeletons(k, m); }));
    subscribers_.push_back(nh_.subscribe<sensor_msgs::CameraInfo>(
        sensors[k] + "/camera_info", 1, [this, k](const sensor_msgs::CameraInfo::ConstPtr& m) { onCameraInfo(k, m); }));
  }
  timer_ = nh_.createWallTimer(ros::WallDuration(2.0), [this](const ros::WallTimerEvent&) { onTimer(); });
  ROS_INFO_NAMED(name_, "%s: calibrating %zu sensors from %.0f s of skeletons: walk around the rig, "
                 "upright, through the whole area; the rig file goes to %s", name_.c_str(),
                 sensors.size(), duration_, output_.c_str());
}

CalibrationRos::~CalibrationRos() {
  timer_.stop();
  subscribers_.clear();
  if (worker_.joinable()) worker_.join();
}

void CalibrationRos::onSkeletons(size_t sensor, const SkeletonArray::ConstPtr& skeletons) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (done_ || finalising_) return;
  calib::Capture capture = calibrationCapture(*skeletons);
  if (first_stamp_ == 0.0 && !capture.users.empty()) {
    first_stamp_ = capture.stamp;
    collect_until_ = first_stamp_ + duration_;
    next_estimate_ = first_stamp_ + estimate_every_;
  }
  auto& captures = recordings_[sensor].captures;
  if (!captures.empty() && capture.stamp <= captures.back().stamp) return;  // a repeat or a step back
  captures.push_back(std::move(capture));
}

void CalibrationRos::onCameraInfo(size_t sensor, const sensor_msgs::CameraInfo::ConstPtr& info) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string& name = recordings_[sensor].name;
  if (intrinsics_.count(name)) return;
  try {
    intrinsics_[name] = intrinsicsFromCameraInfo(*info);
  } catch (const std::invalid_argument&) {
  }
}

void CalibrationRos::onTimer() {
  if (done_ || finalising_) return;
  std::vector<calib::SensorRecording> recordings;
  std::map<std::string, core::CameraIntrinsics> intrinsics;
  bool final = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::ostringstream progress;
    for (const calib::SensorProgress& sensor : calib::calibrationProgress(recordings_)) {
      progress << "\n  " << sensor.text();
    }
    const double newest = ros::Time::now().toSec();
    if (first_stamp_ == 0.0) {
      ROS_INFO_THROTTLE_NAMED(10.0, name_, "%s: waiting for a person (captures with someone / all):%s",
                              name_.c_str(), progress.str().c_str());
      return;
    }
    ROS_INFO_NAMED(name_, "%s: %.0f of %.0f s (views shared with another sensor are what the calibration "
                   "fits; walk where a sensor has few, or a narrow area):%s", name_.c_str(),
                   std::min(newest, collect_until_) - first_stamp_, collect_until_ - first_stamp_,
                   progress.str().c_str());
    if (busy_) return;  // an estimate is still running: the next tick
    final = newest >= collect_until_;
    if (!final && (estimate_every_ == 0.0 || newest < next_estimate_)) return;
    if (!final) next_estimate_ = newest + estimate_every_;
    recordings = recordings_;
    intrinsics = intrinsics_;
    busy_ = true;
    finalising_ = final;
  }
  if (worker_.joinable()) worker_.join();
  // Off the callback queue: a minute of three sensors takes seconds to calibrate.
  worker_ = std::thread(&CalibrationRos::calibrate, this, std::move(recordings), std::move(intrinsics), final);
}

void CalibrationRos::calibrate(std::vector<calib::SensorRecording> recordings,
                               std::map<std::string, core::CameraIntrinsics> intrinsics, bool final) {
  try {
    const calib::CalibrationResult result = calib::calibrateRig(recordings, params_);
    std::string kept_from;
    const sim::RigConfig rig = calib::calibratedRig(result, initial_rig_, initial_rig_path_, intrinsics,
                                                    world_frame_, &kept_from);
    visualization_msgs::MarkerArray markers;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    markers.markers.push_back(clear);
    for (size_t k = 0; k < rig.sensors.size(); ++k) {
      markers.markers.push_back(frustumMarker(rig.sensors[k], world_frame_, static_cast<int>(k),
                                              final ? "frustums" : "frustum_estimates",
                                              final ? colour(0.2f, 0.8f, 1.0f) : colour(1.0f, 0.6f, 0.1f)));
    }
    if (!final) {
      std::ostringstream sensors;
      for (const calib::SensorCalibration& sensor : result.sensors) {
        sensors << " " << sensor.name << " " << std::lround(1e3 * sensor.residual_median) << " mm";
      }
      ROS_INFO_NAMED(name_, "%s: estimate shown on %s (orange); residual medians:%s", name_.c_str(),
                     frustums_.getTopic().c_str(), sensors.str().c_str());
      frustums_.publish(markers);
      busy_ = false;
      return;
    }
    const std::string source = std::to_string(std::lround(duration_)) + " s of live skeletons";
    std::ofstream file(output_);
    file << sim::rigConfigText(rig, calib::calibrationComment("calibration_node", source, result, kept_from));
    file.close();
    if (!file) throw std::runtime_error(output_ + ": cannot be written");
    for (const calib::SensorCalibration& sensor : result.sensors) {
      const Eigen::Vector3d t = sensor.optical_to_world.translation();
      ROS_INFO_NAMED(name_, "%s: %s at (%.3f, %.3f, %.3f) m, residual median %.0f mm, p95 %.0f mm, %ld "
                     "views shared, clock %+.1f ms", name_.c_str(), sensor.name.c_str(), t.x(), t.y(),
                     t.z(), 1e3 * sensor.residual_median, 1e3 * sensor.residual_p95, sensor.pairs,
                     1e3 * sensor.clock_offset);
    }
    for (const std::string& warning : result.warnings) {
      ROS_WARN_NAMED(name_, "%s: %s", name_.c_str(), warning.c_str());
    }
    frustums_.publish(markers);
    ROS_INFO_NAMED(name_, "%s: rig file written: %s (world axes: %s)", name_.c_str(), output_.c_str(),
                   result.axes.c_str());
    done_ = true;
  } catch (const std::exception& error) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (final) {
      collect_until_ += duration_;
      finalising_ = false;
      ROS_ERROR_NAMED(name_, "%s: no calibration yet: %s; collecting for another %.0f s", name_.c_str(),
                      error.what(), duration_);
    } else {
      ROS_INFO_NAMED(name_, "%s: no estimate yet: %s", name_.c_str(), error.what());
    }
  }
  busy_ = false;
}

}  // namespace skeleton_fusion
