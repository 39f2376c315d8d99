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
core::FusionParams loadFusionParamsFile(const std::string& path);

}  // namespace skeleton_fusion
