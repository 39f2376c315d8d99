// rig_tf_node: the sensors' poses of a rig file (config/rig_*.yaml) as static TF,
// world -> <sensor>_depth_optical_frame, for a live rig whose extrinsics were measured.
//   ~rig (path of the rig file)
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include "skeleton_fusion/ros/simulation_messages.h"
#include "skeleton_fusion/sim/rig_config.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "rig_tf");
  ros::NodeHandle pnh("~");
  std::string path;
  pnh.param<std::string>("rig", path, "");
  skeleton_fusion::sim::RigConfig rig;
  try {
    rig = skeleton_fusion::sim::loadRigConfig(path);
  } catch (const std::exception& error) {
    ROS_FATAL("rig_tf: %s", error.what());
    return 1;
  }
  tf2_ros::StaticTransformBroadcaster broadcaster;
  broadcaster.sendTransform(skeleton_fusion::sensorTransforms(rig, ros::Time::now()));
  ROS_INFO("rig_tf: %zu sensor poses from %s", rig.sensors.size(), path.c_str());
  ros::spin();
  return 0;
}
