// skeleton_fusion/OpenniTrackerAdapterNodelet: openni_tracker's TF frames as a sensor's skeletons
// (see openni_tracker_adapter_ros.h). A refused parameter leaves the nodelet inert with an ERROR
// diagnostic (configuration_refusal.h).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "skeleton_fusion/ros/configuration_refusal.h"
#include "skeleton_fusion/ros/openni_tracker_adapter_ros.h"

namespace skeleton_fusion {

class OpenniTrackerAdapterNodelet : public nodelet::Nodelet {
  void onInit() override {
    try {
      adapter_ = std::make_unique<OpenniTrackerAdapterRos>(getNodeHandle(), getPrivateNodeHandle(), getName());
    } catch (const std::exception& error) {
      refusal_ = std::make_unique<ConfigurationRefusal>(getNodeHandle(), getPrivateNodeHandle(),
                                                        getName(), error.what());
    }
  }
  std::unique_ptr<OpenniTrackerAdapterRos> adapter_;
  std::unique_ptr<ConfigurationRefusal> refusal_;
};

}  // namespace skeleton_fusion

PLUGINLIB_EXPORT_CLASS(skeleton_fusion::OpenniTrackerAdapterNodelet, nodelet::Nodelet)
