// The fusion's parameters (core::FusionParams) by their keys in config/fusion.yaml, read from
// the parameter server (the nodelet) or from the YAML file itself (fuse_bag, no master). One
// table of keys serves both, so that they can never disagree.
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "skeleton_fusion/core/fusion_engine.h"

namespace skeleton_fusion {

// Keys absent keep their defaults. Throws std::invalid_argument naming the key for a wrong type
// or value (and the params' own validation).
core::FusionParams loadFusionParams(const ros::NodeHandle& pnh);

// A numeric parameter (int or double on the server), `fallback` when absent. Throws
// std::invalid_argument naming the key when it is not a number.
double numberParam(const ros::NodeHandle& pnh, const std::string& key, double fallback);
core::FusionParams loadFusionParamsFile(const std::string& path);

}  // namespace skeleton_fusion
