#include "skeleton_fusion/core/joint_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace skeleton_fusion::core {

std::string jointConfidenceRuleName(JointConfidenceRule rule) {
  return rule == JointConfidenceRule::kMin ? "min" : "mean";
}

int JointMap::sourceIndex(const std::string& name) const {
  const auto found = std::find(source_joints.begin(), source_joints.end(), name);
  return found == source_joints.end() ? -1 : static_cast<int>(found - source_joints.begin());
}

Skeleton applyJointMap(const JointMap& map, const std::vector<Eigen::Vector3d>& positions,
                       const std::vector<double>& confidences) {
  const size_t count = map.source_joints.size();
  if (positions.size() != count || confidences.size() != count) {
    throw std::invalid_argument("applyJointMap: " + std::to_string(positions.size()) +
                                " positions and " + std::to_string(confidences.size()) +
                                " confidences for a joint map of " + std::to_string(count) +
                                " source joints");
  }
  const auto valid = [&](int source) {
    return confidences[source] > 0.0 && positions[source].allFinite();
  };
  Skeleton skeleton;
  for (int joint = 0; joint < kJointCount; ++joint) {
    const std::vector<int>& sources = map.sources[joint];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int valid_count = 0;
    double confidence_sum = 0.0;
    double confidence_min = sources.empty() ? 0.0 : 1.0;
    for (const int source : sources) {
      const double confidence = valid(source) ? std::min(confidences[source], 1.0) : 0.0;
      if (confidence > 0.0) {
        sum += positions[source];
        ++valid_count;
      }
      confidence_sum += confidence;
      confidence_min = std::min(confidence_min, confidence);
    }
    const double confidence = map.confidence == JointConfidenceRule::kMin
                                  ? confidence_min
                                  : confidence_sum / double(std::max<size_t>(sources.size(), 1));
    if (valid_count == 0 || !(confidence > 0.0)) continue;  // as Skeleton(): zero, confidence 0
    skeleton.positions[joint] = sum / double(valid_count);
    skeleton.confidences[joint] = confidence;
  }
  return skeleton;
}

Skeleton applyJointMap(const JointMap& map, const std::vector<Eigen::Vector3d>& positions) {
  return applyJointMap(map, positions, std::vector<double>(positions.size(), 1.0));
}

}  // namespace skeleton_fusion::core
