// evaluation_node: the fused output and the sensors' skeletons against MoCap (evaluation_ros.h).
#include <ros/ros.h>

#include "skeleton_fusion/ros/evaluation_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "evaluation");
  skeleton_fusion::EvaluationRos evaluation(ros::NodeHandle(), ros::NodeHandle("~"));
  ros::spin();
  return 0;
}
