#include "skeleton_fusion/driver/external_skeleton_labels.h"

#include <cmath>
#include <map>

namespace skeleton_fusion::driver {

std::vector<uint16_t> maskLabelsOfSkeletons(const std::vector<core::Skeleton>& skeletons,
                                            const std::vector<uint16_t>& labels,
                                            const core::CameraIntrinsics& intrinsics,
                                            int min_votes) {
  const core::PinholeCamera camera(intrinsics, Eigen::Isometry3d::Identity());
  // Each skeleton's best label and its votes.
  std::vector<uint16_t> best(skeletons.size(), 0);
  std::vector<int> best_votes(skeletons.size(), 0);
  for (size_t s = 0; s < skeletons.size(); ++s) {
    std::map<uint16_t, int> votes;
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      if (!skeletons[s].isValid(joint)) continue;
      Eigen::Vector2d pixel;
      if (!camera.project(skeletons[s].positions[joint], &pixel)) continue;
      const long column = std::lround(pixel.x()), row = std::lround(pixel.y());
      if (column < 0 || row < 0 || column >= intrinsics.width || row >= intrinsics.height) continue;
      const size_t at = static_cast<size_t>(row) * intrinsics.width + column;
      if (at < labels.size() && labels[at] != 0) ++votes[labels[at]];
    }
    for (const auto& [label, count] : votes) {
      if (count >= min_votes && count > best_votes[s]) {
        best[s] = label;
        best_votes[s] = count;
      }
    }
  }
  // A label claimed twice goes to the skeleton with more votes (the first on a tie).
  for (size_t s = 0; s < skeletons.size(); ++s) {
    for (size_t other = 0; other < skeletons.size(); ++other) {
      if (other == s || best[s] == 0 || best[other] != best[s]) continue;
      if (best_votes[other] > best_votes[s] || (best_votes[other] == best_votes[s] && other < s)) {
        best[s] = 0;
      }
    }
  }
  return best;
}

}  // namespace skeleton_fusion::driver
