#include "skeleton_fusion/ros/fusion_params_ros.h"

#include <stdexcept>
#include <vector>

#include "skeleton_fusion/core/fusion_param_keys.h"
#include "skeleton_fusion/ros/param_reading.h"

namespace skeleton_fusion {

core::FusionParams loadFusionParams(const ros::NodeHandle& pnh) {
  core::FusionParams params;
  for (const core::FusionNumberKey& key : core::fusionNumberKeys()) {
    if (!pnh.hasParam(key.key)) continue;
    const double value = numberParam(pnh, key.key, 0.0);  // names the parameter itself
    try {
      core::setFusionNumber(key, value, &params);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("parameter " + pnh.resolveName(key.key) + ": " + error.what());
    }
  }
  if (pnh.hasParam("method")) core::setFusionMethod(stringParam(pnh, "method", ""), &params);
  if (pnh.hasParam("kalman_hypothesis")) {
    core::setKalmanHypothesis(stringParam(pnh, "kalman_hypothesis", ""), &params);
  }
  if (pnh.hasParam("joint_speed_sigmas")) {
    std::vector<double> sigmas;
    if (!pnh.getParam("joint_speed_sigmas", sigmas)) {
      throw std::invalid_argument("parameter " + pnh.resolveName("joint_speed_sigmas") +
                                  " must be a list of 15 numbers (m/s)");
    }
    core::setJointSpeedSigmas(sigmas, &params);
  }
  core::validateFusionParams(params);
  return params;
}

}  // namespace skeleton_fusion
