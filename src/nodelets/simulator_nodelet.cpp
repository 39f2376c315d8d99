// skeleton_fusion/SimulatorNodelet: the simulated rig, live (see simulator_ros.h).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "skeleton_fusion/ros/simulator_ros.h"

namespace skeleton_fusion {

class SimulatorNodelet : public nodelet::Nodelet {
  void onInit() override {
    simulator_ = std::make_unique<SimulatorRos>(getNodeHandle(), getPrivateNodeHandle());
  }
  std::unique_ptr<SimulatorRos> simulator_;
};

}  // namespace skeleton_fusion

PLUGINLIB_EXPORT_CLASS(skeleton_fusion::SimulatorNodelet, nodelet::Nodelet)
