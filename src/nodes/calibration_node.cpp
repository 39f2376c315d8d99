// calibration_node: the rig calibration live (ros/calibration_ros.h; calibrate.launch).
#include <ros/ros.h>

#include "skeleton_fusion/ros/calibration_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "calibration");
  try {
    skeleton_fusion::CalibrationRos calibration(ros::NodeHandle(), ros::NodeHandle("~"), ros::this_node::getName());
    ros::AsyncSpinner spinner(2);
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& error) {
    ROS_FATAL("%s: %s; exiting", ros::this_node::getName().c_str(), error.what());
    return 1;
  }
  return 0;
}
