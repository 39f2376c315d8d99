#include "skeleton_fusion/core/track_starter.h"

#include "skeleton_fusion/core/assignment.h"

namespace skeleton_fusion::core {

BodyAnchors meanAnchors(const std::vector<UnclaimedSkeleton>& skeletons) {
  BodyAnchors mean;
  for (int i = 0; i < BodyAnchors::kCount; ++i) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (const UnclaimedSkeleton& skeleton : skeletons) {
      if (!skeleton.anchors.valid[i]) continue;
      sum += skeleton.anchors.points[i];
      ++count;
    }
    mean.valid[i] = count > 0;
    mean.points[i] = count > 0 ? Eigen::Vector3d(sum / count) : sum;
  }
  return mean;
}

std::vector<std::vector<UnclaimedSkeleton>> TrackStarter::update(
    const std::vector<UnclaimedSkeleton>& unclaimed,
    const std::function<int(const Eigen::Vector3d&)>& sensors_required) {
  // This frame's groups: each skeleton joins the nearest group within the gate that has none
  // of its sensor yet, else opens one.
  std::vector<std::vector<UnclaimedSkeleton>> groups;
  std::vector<BodyAnchors> group_anchors;
  for (const UnclaimedSkeleton& skeleton : unclaimed) {
    int best = -1;
    double best_distance = params_.association_gate;
    for (size_t g = 0; g < groups.size(); ++g) {
      bool has_sensor = false;
      for (const UnclaimedSkeleton& member : groups[g]) has_sensor |= member.sensor == skeleton.sensor;
      const double distance = anchorDistance(group_anchors[g], skeleton.anchors);
      if (!has_sensor && distance <= best_distance) {
        best = static_cast<int>(g);
        best_distance = distance;
      }
    }
    if (best < 0) {
      groups.push_back({skeleton});
      group_anchors.push_back(skeleton.anchors);
    } else {
      groups[best].push_back(skeleton);
      group_anchors[best] = meanAnchors(groups[best]);
    }
  }

  // The groups continue last frame's candidates where they match.
  Eigen::MatrixXd cost(groups.size(), candidates_.size());
  for (size_t g = 0; g < groups.size(); ++g)
    for (size_t c = 0; c < candidates_.size(); ++c)
      cost(g, c) = anchorDistance(group_anchors[g], candidates_[c].anchors);
  const std::vector<int> candidate_of_group =
      solveAssignment(cost, params_.association_gate).column_of_row;

  std::vector<Candidate> next;
  std::vector<std::vector<UnclaimedSkeleton>> started;
  for (size_t g = 0; g < groups.size(); ++g) {
    const int required = sensors_required(group_anchors[g].centre());
    if (static_cast<int>(groups[g].size()) < required) continue;  // not enough sensors agree
    const int previous = candidate_of_group[g];
    Candidate candidate{group_anchors[g], previous >= 0 ? candidates_[previous].frames + 1 : 1};
    if (candidate.frames >= params_.start_frames) {
      started.push_back(groups[g]);
    } else {
      next.push_back(candidate);
    }
  }
  candidates_ = std::move(next);
  return started;
}

}  // namespace skeleton_fusion::core
