// fusion_node: the fusion of N sensors as a stand-alone node (see fusion_ros.h).
#include <ros/ros.h>

#include "skeleton_fusion/ros/fusion_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "fusion");
  skeleton_fusion::FusionRos fusion(ros::NodeHandle(), ros::NodeHandle("~"));
  ros::spin();
  return 0;
}
