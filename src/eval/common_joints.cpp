#include "skeleton_fusion/eval/common_joints.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace skeleton_fusion::eval {

namespace {
void sortByStamp(std::vector<ScoredFrame>* frames) {
  std::stable_sort(frames->begin(), frames->end(),
                   [](const ScoredFrame& a, const ScoredFrame& b) { return a.stamp < b.stamp; });
}
}  // namespace

CommonJointsFigures commonJoints(std::vector<ScoredFrame> row, std::vector<ScoredFrame> reference,
                                 const std::string& reference_name, double max_gap) {
  return commonJoints({{std::move(row), std::move(reference)}}, reference_name, max_gap);
}

CommonJointsFigures commonJoints(
    const std::vector<std::pair<std::vector<ScoredFrame>, std::vector<ScoredFrame>>>& people,
    const std::string& reference_name, double max_gap) {
  if (!(max_gap >= 0.0) || !std::isfinite(max_gap)) {
    throw std::invalid_argument("commonJoints: max_gap " + std::to_string(max_gap) +
                                " s must be finite and not negative");
  }
  CommonJointsFigures figures;
  figures.reference = reference_name;
  double sum = 0.0, reference_sum = 0.0;
  for (const auto& person : people) {
    std::vector<ScoredFrame> row = person.first, reference = person.second;
    sortByStamp(&row);
    sortByStamp(&reference);
    size_t next = 0;  // the first reference frame not taken
    for (const ScoredFrame& frame : row) {
      while (next < reference.size() && reference[next].stamp < frame.stamp - max_gap) ++next;
      size_t best = reference.size();
      for (size_t candidate = next; candidate < std::min(next + 2, reference.size()); ++candidate) {
        const double gap = std::abs(reference[candidate].stamp - frame.stamp);
        if (gap <= max_gap &&
            (best == reference.size() || gap < std::abs(reference[best].stamp - frame.stamp))) {
          best = candidate;
        }
      }
      if (best == reference.size()) continue;
      ++figures.frames;
      for (int joint = 0; joint < core::kJointCount; ++joint) {
        const double error = frame.error[joint], reference_error = reference[best].error[joint];
        if (!std::isfinite(error) || !std::isfinite(reference_error)) continue;
        sum += error;
        reference_sum += reference_error;
        ++figures.count;
      }
      next = best + 1;
    }
  }
  if (figures.count > 0) {
    figures.mpjpe = sum / static_cast<double>(figures.count);
    figures.reference_mpjpe = reference_sum / static_cast<double>(figures.count);
  }
  return figures;
}

}  // namespace skeleton_fusion::eval
