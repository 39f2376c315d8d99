#include "skeleton_fusion/core/labelling_cues.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace skeleton_fusion::core {

LabellingCues::LabellingCues(const LabellingCueParams& params) : params_(params) {}

void LabellingCues::judgePosture(const Skeleton& skeleton) {
  // +1: labelled as it is, -1: mirrored, 0: no say.
  const auto verdict = [](double value, double bound) {
    return bound <= 0.0 || std::abs(value) <= bound ? 0 : value > 0.0 ? 1 : -1;
  };
  const int knees = verdict(kneeFlexion(skeleton), params_.knee_flexion);
  const int trunk = verdict(trunkLean(skeleton), params_.trunk_lean);
  if (knees * trunk < 0 || knees + trunk == 0) return;
  references_.push_back(knees + trunk > 0 ? skeleton : mirrored(skeleton));
  if (knees != 0) ++counts_.bent_knee_views;
  if (trunk != 0) ++counts_.bent_trunk_views;
}

void LabellingCues::findReferences(const std::vector<const Skeleton*>& skeletons,
                                   const std::vector<Eigen::Vector3d>& sensor_positions,
                                   const Skeleton* labelling) {
  references_.clear();
  const bool of_consensus = params_.knees_of_consensus > 0.5 && labelling != nullptr &&
                            labelling->validJointCount() > 0;
  Skeleton consensus;
  std::array<int, kJointCount> counts{};
  const double back_view_cosine = std::cos(params_.back_view_angle * M_PI / 180.0);
  const double side_on_cosine = std::cos(params_.side_on_angle * M_PI / 180.0);
  for (size_t k = 0; k < skeletons.size(); ++k) {
    const Skeleton* skeleton = skeletons[k];
    if (skeleton == nullptr || !skeleton->isValid(kTorso)) continue;
    Eigen::Vector3d to_sensor = sensor_positions[k] - skeleton->positions[kTorso];
    to_sensor.z() = 0.0;
    const Eigen::Vector3d facing = facingDirection(*skeleton);
    if (to_sensor.norm() <= 1e-6 || facing.norm() <= 0.5) continue;
    const double facing_cosine = facing.dot(to_sensor.normalized());
    if (params_.back_view_angle < 180.0 && facing_cosine < back_view_cosine) {
      references_.push_back(*skeleton);
      ++counts_.back_views;
      continue;
    }
    const bool side_on = std::abs(facing_cosine) < side_on_cosine;
    if ((params_.knee_flexion <= 0.0 && params_.trunk_lean <= 0.0) || side_on) continue;
    if (!of_consensus) {
      judgePosture(*skeleton);
      continue;
    }
    const Skeleton oriented = orientedLike(*skeleton, *labelling);
    for (int joint = 0; joint < kJointCount; ++joint) {
      if (!oriented.isValid(joint)) continue;
      consensus.positions[joint] += oriented.positions[joint];
      consensus.confidences[joint] += oriented.confidences[joint];
      ++counts[joint];
    }
  }
  if (!of_consensus) return;
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (counts[joint] == 0) continue;
    consensus.positions[joint] /= counts[joint];
    consensus.confidences[joint] /= counts[joint];
  }
  if (consensus.validJointCount() > 0) judgePosture(consensus);
}

bool LabellingCues::contradicts(const Skeleton& labelling) {
  double vote = 0.0;
  for (const Skeleton& reference : references_) {
    vote += labelledLike(reference, labelling) ? -1.0 : 1.0;
  }
  votes_ = std::max(0.0, params_.relabel_decay * votes_ + vote);
  if (votes_ <= params_.relabel_votes) return false;
  votes_ = 0.0;
  ++counts_.relabellings;
  return true;
}

double LabellingCues::cost(const Skeleton& hypothesis) const {
  double total = 0.0;
  for (const Skeleton& reference : references_) {
    if (!labelledLike(hypothesis, reference)) total += params_.labelling_cost;
  }
  return total;
}

}  // namespace skeleton_fusion::core
