// The rig calibration live (calibrate.launch): collects every sensor's skeletons for
// ~duration seconds while a person walks around the rig, logging each sensor's progress every
// 2 s (captures with someone, views shared with another sensor, the area of its view covered)
// and showing an estimate of every sensor's frustum every ~estimate_every seconds, then
// calibrates (calib/rig_calibration.h, the same as calibrate_rig on a bag), writes the rig file
// and shows each sensor's estimated frustum in rviz. A calibration that cannot be made yet (a
// sensor that saw nobody, too few common views) is logged with the sensor and what to do, and
// the collection goes on for another ~duration.
//
// Parameters (private):
//   ~sensors     (string list) the sensors' namespaces, 2 to 16, each once    [xtion1, xtion2, xtion3]
//   ~output      (string) the rig file to write (required)
//   ~rig         (string) a rig file whose intrinsics, resolution, range, rate and masks are kept ("")
//   ~reference   (string) the sensor the world's x axis points at ("": the first)
//   ~world_frame (string) the rig file's world frame   world
//   ~duration    (double) s of collection, counted from the first skeleton, 5 to 3600   60
//   ~estimate_every (double) s between the estimates shown while collecting, 2 to 600; 0: none   10
// Subscribes <sensor>/skeletons (and <sensor>/camera_info for the intrinsics when there is no
// ~rig). Publishes ~frustums (MarkerArray, latched): each sensor's field of view, namespace
// "frustum_estimates" (orange) while collecting, "frustums" (cyan) once the rig file is written.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>

#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/calib/rig_calibration.h"
#include "skeleton_fusion/sim/rig_config.h"

namespace skeleton_fusion {

class CalibrationRos {
 public:
  // Throws std::invalid_argument naming the parameter when the configuration is refused.
  CalibrationRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name);
  ~CalibrationRos();
  bool done() const { return done_; }

 private:
  void onSkeletons(size_t sensor, const SkeletonArray::ConstPtr& skeletons);
  void onCameraInfo(size_t sensor, const sensor_msgs::CameraInfo::ConstPtr& info);
  void onTimer();
  // final: write the rig file (else an estimate, shown only); off the callback queue.
  void calibrate(std::vector<calib::SensorRecording> recordings,
                 std::map<std::string, core::CameraIntrinsics> intrinsics, bool final);

  ros::NodeHandle nh_, pnh_;
  std::string name_, output_, initial_rig_path_, world_frame_;
  sim::RigConfig initial_rig_;
  calib::CalibrationParams params_;
  double duration_ = 60.0;
  double estimate_every_ = 10.0;
  std::vector<ros::Subscriber> subscribers_;
  ros::Publisher frustums_;
  ros::WallTimer timer_;

  std::mutex mutex_;  // guards the recordings, the intrinsics and the start
  std::vector<calib::SensorRecording> recordings_;
  std::map<std::string, core::CameraIntrinsics> intrinsics_;
  double first_stamp_ = 0.0;  // ROS time of the first skeleton; 0 before any
  double collect_until_ = 0.0;
  double next_estimate_ = 0.0;  // ROS time of the next estimate shown
  std::thread worker_;
  // busy_: a calibration (estimate or final) is running; finalising_: the collection is over.
  std::atomic<bool> busy_{false}, finalising_{false}, done_{false};
};

}  // namespace skeleton_fusion
