// simulator_node: the simulated rig as a stand-alone node (see simulator_ros.h).
#include <ros/ros.h>

#include "skeleton_fusion/ros/simulator_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "simulator");
  skeleton_fusion::SimulatorRos simulator(ros::NodeHandle(), ros::NodeHandle("~"));
  ros::spin();
  return 0;
}
