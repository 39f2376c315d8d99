#include "skeleton_fusion/core/person_association.h"

#include <limits>

#include "skeleton_fusion/core/assignment.h"

namespace skeleton_fusion::core {

bool BodyAnchors::any() const {
  for (bool v : valid)
    if (v) return true;
  return false;
}

Eigen::Vector3d BodyAnchors::centre() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (int i = 0; i < kCount; ++i) {
    if (!valid[i]) continue;
    sum += points[i];
    ++count;
  }
  return count > 0 ? Eigen::Vector3d(sum / count) : sum;
}

BodyAnchors bodyAnchors(const Skeleton& skeleton) {
  BodyAnchors anchors;
  const int singles[] = {kHead, kNeck, kTorso};
  for (int i = 0; i < 3; ++i) {
    anchors.valid[i] = skeleton.isValid(singles[i]);
    anchors.points[i] = skeleton.positions[singles[i]];
  }
  // The centre of a pair is the same point whichever side NiTE calls left.
  const int pairs[2][2] = {{kLeftShoulder, kRightShoulder}, {kLeftHip, kRightHip}};
  for (int i = 0; i < 2; ++i) {
    const int a = pairs[i][0], b = pairs[i][1];
    anchors.valid[3 + i] = skeleton.isValid(a) && skeleton.isValid(b);
    anchors.points[3 + i] = 0.5 * (skeleton.positions[a] + skeleton.positions[b]);
  }
  return anchors;
}

double anchorDistance(const BodyAnchors& a, const BodyAnchors& b) {
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < BodyAnchors::kCount; ++i) {
    if (!a.valid[i] || !b.valid[i]) continue;
    sum += (a.points[i] - b.points[i]).norm();
    ++count;
  }
  return count > 0 ? sum / count : std::numeric_limits<double>::infinity();
}

std::vector<int> associateSkeletons(const std::vector<BodyAnchors>& tracks,
                                    const std::vector<BodyAnchors>& skeletons, double gate) {
  Eigen::MatrixXd cost(skeletons.size(), tracks.size());
  for (size_t s = 0; s < skeletons.size(); ++s)
    for (size_t t = 0; t < tracks.size(); ++t) cost(s, t) = anchorDistance(skeletons[s], tracks[t]);
  return solveAssignment(cost, gate).column_of_row;
}

}  // namespace skeleton_fusion::core
