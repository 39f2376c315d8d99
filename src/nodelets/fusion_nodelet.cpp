// skeleton_fusion/FusionNodelet: the fusion of N sensors (see fusion_ros.h).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "skeleton_fusion/ros/fusion_ros.h"

namespace skeleton_fusion {

class FusionNodelet : public nodelet::Nodelet {
  void onInit() override {
    fusion_ = std::make_unique<FusionRos>(getNodeHandle(), getPrivateNodeHandle());
  }
  std::unique_ptr<FusionRos> fusion_;
};

}  // namespace skeleton_fusion

PLUGINLIB_EXPORT_CLASS(skeleton_fusion::FusionNodelet, nodelet::Nodelet)
