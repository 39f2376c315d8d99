// The simulated rig, live: publishes what a rig of real driver nodelets would, at the sensors'
// rates, in ROS time. Parameters (private namespace), each with its default:
//   ~rig          (string) rig file                      config/rig_3_xtion.yaml
//   ~errors       (string) NiTE error model: a file, or a profile (default, literature,
//                          harsh: config/nite_error_model_NAME.yaml)   default
//   ~motion       (string) FILE.bvh or builtin:NAME      builtin:demo
//   ~scene        (string) several people instead: a scene file, or NAME for the package's
//                          config/scene_NAME.yaml (e.g. two_people_crossing)   ""
//   ~seed         (int)    random seed                   1
//   ~rate         (double) Hz of every sensor; 0 = the rig file's   0
//   ~phase_spread (double) s, 0..1: each sensor's capture phase is uniform in [0, this)
//                 (free-running sensors: a frame period, 1/30)   0.01
//   ~depth        (bool)   publish <sensor>/depth/image_raw (16UC1 mm) and depth/camera_info  false
//   ~sensors_without_masks (string list) sensors that publish skeletons only (no user_mask,
//                 no camera_info), as a Kinect under its own tracker; [all]: every one   []
//   ~mocap_rate   (double) Hz of /mocap/skeletons        120
//   ~loop         (bool)   start again when the motion (scene) ends  true
//   ~frame_prefix (string) prefix of every frame (world, sensors), e.g. rigA/   ""
//   ~bvh_map (string) YAML joint map of a BVH motion ("": the built-in CMU maps), ~bvh_scale
//   (double) m per BVH unit (0.056444, CMU's), ~bvh_positions (auto|absolute|relative: how
//   position channels combine with the OFFSETs; auto), ~bvh_skip_tpose (true), ~bvh_centre
//   (true: the motion's mean torso over the rig's centre)
// Publishes <sensor>/skeletons, <sensor>/user_mask, <sensor>/camera_info (and depth), the
// sensors' static TF, mocap/skeletons, and for rviz mocap/markers and ~sensor_markers (topics
// relative to the node's namespace). Nothing blocks the constructor: the rig and motion are
// loaded from a one-shot timer; a bad file is passed to the owner's `on_refused`.
#pragma once

#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "skeleton_fusion/sim/simulation_spec.h"

namespace skeleton_fusion {

class SimulatorRos {
 public:
  // `name` names the log lines (the nodelet's getName(), or the node's name). Throws
  // std::invalid_argument naming the parameter when one is refused. A rig or motion file that
  // cannot be loaded (found from a timer, after the constructor) is passed to `on_refused`.
  SimulatorRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name,
               std::function<void(const std::string&)> on_refused);

 private:
  struct SensorPublishers {
    ros::Publisher skeletons, user_mask, camera_info, depth, depth_info;
  };

  void start(const ros::SteadyTimerEvent&);
  void restart();
  void tick(const ros::SteadyTimerEvent&);

  ros::NodeHandle nh_, pnh_;
  std::string name_;
  std::function<void(const std::string&)> on_refused_;
  std::string frame_prefix_;
  sim::SimulationSpec spec_;
  int seed_ = 1;
  bool loop_ = true;
  double mocap_rate_ = 120.0;

  sim::RigConfig rig_;  // of the first lap: the publishers are made for its sensors
  std::unique_ptr<sim::RigSimulator> simulator_;
  std::vector<SensorPublishers> publishers_;
  ros::Publisher mocap_publisher_;
  ros::Publisher truth_markers_publisher_;   // /mocap/markers, while someone listens
  ros::Publisher sensor_markers_publisher_;  // ~sensor_markers, while someone listens
  tf2_ros::StaticTransformBroadcaster static_broadcaster_;
  ros::SteadyTimer start_timer_, tick_timer_;
  ros::Time origin_;            // ROS time of the motion's t = 0
  ros::WallTime wall_origin_;   // the same instant on the wall clock
  bool has_pending_ = false;
  sim::SensorCapture pending_;
  long mocap_index_ = 0;
  int laps_ = 0;
};

}  // namespace skeleton_fusion
