// A joint map: how the 15 joints of core::Skeleton are made from the joints of another
// skeleton (any N joints: Kinect v2's 25, Azure Kinect's 32, a BVH hierarchy, MoCap markers).
// Each of the 15 joints is the average of one or more source joints. ROS-free and YAML-free:
// config/joint_map_file.h reads one from a file (config/joint_map_*.yaml).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

// How the confidence of a joint made of several source joints follows from theirs. The
// position is always the mean of its valid sources (confidence > 0 and a finite position).
enum class JointConfidenceRule {
  // The smallest confidence of all its sources: one missing source (confidence 0) leaves the
  // joint out. For joints between sources (a neck between two shoulder targets), where the
  // mean of the sources present would be biased.
  kMin,
  // The mean of its sources' confidences, a missing one counting 0: the joint is given while
  // any source is, less trusted the fewer there are. For redundant sources (several markers
  // around one joint).
  kMean,
};

// "min", "mean".
std::string jointConfidenceRuleName(JointConfidenceRule rule);

struct JointMap {
  std::vector<std::string> source_joints;  // the source skeleton's joint names, in its order
  // For each of the 15 joints, the indices into source_joints averaged; empty: the source
  // cannot give that joint, which then always has confidence 0.
  std::array<std::vector<int>, kJointCount> sources;
  JointConfidenceRule confidence = JointConfidenceRule::kMin;

  int sourceCount() const { return static_cast<int>(source_joints.size()); }
  // Index of a source joint's name, or -1.
  int sourceIndex(const std::string& name) const;
};

// The 15-joint skeleton from one frame of the source skeleton: `positions` and `confidences`
// in the source's order, one per source joint (a source joint is valid when its confidence is
// above 0 and its position finite; confidences above 1 count as 1). Joint j's position is the
// mean of its valid sources, its confidence by map.confidence; a joint of confidence 0 (no
// valid source, or kMin with one missing) is left as Skeleton() has it: zero, confidence 0. Throws std::invalid_argument when the vectors' sizes are not the map's source
// count (naming both).
Skeleton applyJointMap(const JointMap& map, const std::vector<Eigen::Vector3d>& positions,
                       const std::vector<double>& confidences);

// The same with every source joint of confidence 1 (e.g. a BVH clip's forward kinematics).
Skeleton applyJointMap(const JointMap& map, const std::vector<Eigen::Vector3d>& positions);

}  // namespace skeleton_fusion::core
