// The fusion's parameters (core::FusionParams) by their keys in config/fusion.yaml: one table
// that the parameter-server loader (ros/fusion_params_ros.h) and the YAML file loader
// (config/fusion_params_file.h) both read, so that they can never disagree, and that the tests
// check against the documented file.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "skeleton_fusion/core/fusion_engine.h"

namespace skeleton_fusion::core {

struct FusionNumberKey {
  const char* key;  // "kalman/gate" for a nested key
  bool integer;
  // The physical range a value must lie in (README's parameter table states it), whatever
  // validationError() says of the whole (lag below window).
  double min, max;
  std::function<void(FusionParams*, double)> set;
  bool above_min = false;  // the value must be above min, not equal to it
};

const std::vector<FusionNumberKey>& fusionNumberKeys();
// The key of that name; throws std::invalid_argument for a name not in the table.
const FusionNumberKey& fusionNumberKey(const std::string& name);
// "0 < value <= 10", "1..1000 (an integer)": the range as the messages and the README give it.
std::string rangeText(const FusionNumberKey& key);

// The string and list keys: method, kalman_hypothesis, joint_speed_sigmas.
const std::vector<std::string>& fusionOtherKeys();

// Throws std::invalid_argument naming the key, the value and what was expected.
void setFusionNumber(const FusionNumberKey& key, double value, FusionParams* params);
void setFusionMethod(const std::string& method, FusionParams* params);
void setKalmanHypothesis(const std::string& source, FusionParams* params);
void setJointSpeedSigmas(const std::vector<double>& sigmas, FusionParams* params);
// Throws std::invalid_argument with params.validationError() when it is not empty.
void validateFusionParams(const FusionParams& params);

}  // namespace skeleton_fusion::core
