#include "skeleton_fusion/eval/labelling_recovery.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace skeleton_fusion::eval {

double LabellingRecovery::median() const {
  if (durations.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> sorted = durations;
  std::sort(sorted.begin(), sorted.end());
  const size_t middle = sorted.size() / 2;
  return sorted.size() % 2 == 1 ? sorted[middle] : 0.5 * (sorted[middle - 1] + sorted[middle]);
}

double LabellingRecovery::max() const {
  if (durations.empty()) return std::numeric_limits<double>::quiet_NaN();
  return *std::max_element(durations.begin(), durations.end());
}

LabellingRecovery labellingRecovery(std::vector<ScoredFrame> row,
                                    const std::vector<std::vector<ScoredFrame>>& sensors,
                                    double window) {
  if (!(window >= 0.0) || !std::isfinite(window)) {
    throw std::invalid_argument("labellingRecovery: window " + std::to_string(window) +
                                " s must be finite and not negative");
  }
  const auto by_stamp = [](const ScoredFrame& a, const ScoredFrame& b) { return a.stamp < b.stamp; };
  std::stable_sort(row.begin(), row.end(), by_stamp);
  // The stamps at which some sensor is correct, sorted.
  std::vector<double> correct;
  for (const std::vector<ScoredFrame>& sensor : sensors) {
    for (const ScoredFrame& frame : sensor) {
      if (frame.present && frame.labelling == Labelling::kCorrect) correct.push_back(frame.stamp);
    }
  }
  std::sort(correct.begin(), correct.end());
  const auto correct_seen = [&correct, window](double t) {
    const auto first = std::lower_bound(correct.begin(), correct.end(), t - window);
    return first != correct.end() && *first <= t + window;
  };

  LabellingRecovery recovery;
  bool open = false;
  double opened = 0.0;
  for (const ScoredFrame& frame : row) {
    if (!frame.present) continue;
    const bool swapped = frame.labelling == Labelling::kSwapped;
    if (swapped) {
      ++recovery.swapped_frames;
      const bool with_correct = correct_seen(frame.stamp);
      if (with_correct) ++recovery.swapped_with_correct_sensor;
      if (!open && with_correct) {
        open = true;
        opened = frame.stamp;
      }
    } else if (open) {
      recovery.durations.push_back(frame.stamp - opened);
      open = false;
    }
  }
  if (open) {
    recovery.durations.push_back(row.back().stamp - opened);
    ++recovery.unresolved;
  }
  return recovery;
}

LabellingRecovery pooledRecovery(const std::vector<LabellingRecovery>& people) {
  LabellingRecovery pooled;
  for (const LabellingRecovery& person : people) {
    pooled.swapped_frames += person.swapped_frames;
    pooled.swapped_with_correct_sensor += person.swapped_with_correct_sensor;
    pooled.unresolved += person.unresolved;
    pooled.durations.insert(pooled.durations.end(), person.durations.begin(),
                            person.durations.end());
  }
  return pooled;
}

}  // namespace skeleton_fusion::eval
