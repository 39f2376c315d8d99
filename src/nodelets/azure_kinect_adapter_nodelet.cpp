// skeleton_fusion/AzureKinectAdapterNodelet: the Azure Kinect driver's body tracking as a sensor
// (see azure_kinect_adapter_ros.h). A refused parameter leaves the nodelet inert with an ERROR
// diagnostic (configuration_refusal.h).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "skeleton_fusion/ros/configuration_refusal.h"
#include "skeleton_fusion/ros/azure_kinect_adapter_ros.h"

namespace skeleton_fusion {

class AzureKinectAdapterNodelet : public nodelet::Nodelet {
  void onInit() override {
    try {
      adapter_ = std::make_unique<AzureKinectAdapterRos>(getNodeHandle(), getPrivateNodeHandle(), getName());
    } catch (const std::exception& error) {
      refusal_ = std::make_unique<ConfigurationRefusal>(getNodeHandle(), getPrivateNodeHandle(),
                                                        getName(), error.what());
    }
  }
  std::unique_ptr<AzureKinectAdapterRos> adapter_;
  std::unique_ptr<ConfigurationRefusal> refusal_;
};

}  // namespace skeleton_fusion

PLUGINLIB_EXPORT_CLASS(skeleton_fusion::AzureKinectAdapterNodelet, nodelet::Nodelet)
