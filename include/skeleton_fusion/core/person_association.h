// The association of one sensor's skeletons with the tracks: which skeleton is which person.
// Compared on the joints whose label NiTE cannot swap (head, neck, torso, and the centres of
// the shoulders and of the hips), so that a left/right swap never breaks the association;
// solved as a gated assignment (assignment.h), so that two skeletons of one sensor never go to
// one track.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

// A skeleton's label-invariant points: head, neck, torso, shoulder centre, hip centre.
struct BodyAnchors {
  static constexpr int kCount = 5;
  std::array<Eigen::Vector3d, kCount> points;
  std::array<bool, kCount> valid{};
  bool any() const;
  // The mean of the valid points (the person's place); zero when none is valid.
  Eigen::Vector3d centre() const;
};

BodyAnchors bodyAnchors(const Skeleton& skeleton);

// Mean distance (m) over the points valid in both; +infinity when they share none.
double anchorDistance(const BodyAnchors& a, const BodyAnchors& b);

// One sensor's skeletons against the tracks: per skeleton, the index of its track, or -1 when
// no track is within `gate` (or a nearer skeleton took it).
std::vector<int> associateSkeletons(const std::vector<BodyAnchors>& tracks,
                                    const std::vector<BodyAnchors>& skeletons, double gate);

}  // namespace skeleton_fusion::core
