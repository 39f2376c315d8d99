#include "skeleton_fusion/core/viterbi_smoother.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace skeleton_fusion::core {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

ViterbiSmoother::ViterbiSmoother(int window) : window_(window), back_pointers_(window) {
  if (window < 1) {
    throw std::invalid_argument("ViterbiSmoother: window " + std::to_string(window) +
                                " must be at least 1 frame");
  }
}

void ViterbiSmoother::reset() {
  stored_ = 0;
  newest_ = -1;
  cumulative_.clear();
}

void ViterbiSmoother::addFrame(const std::vector<double>& observation_costs,
                               const TransitionCost& transition) {
  const int count = static_cast<int>(observation_costs.size());
  if (count == 0) {
    throw std::invalid_argument("ViterbiSmoother::addFrame: a frame needs at least one hypothesis");
  }
  const int slot = (newest_ + 1) % window_;
  std::vector<int>& pointers = back_pointers_[slot];
  pointers.assign(count, -1);
  next_cumulative_.assign(count, kInfinity);

  const int previous_count = static_cast<int>(cumulative_.size());
  for (int next = 0; next < count; ++next) {
    if (previous_count == 0) {
      next_cumulative_[next] = observation_costs[next];
      continue;
    }
    double best = kInfinity;
    int best_previous = -1;
    for (int previous = 0; previous < previous_count; ++previous) {
      if (cumulative_[previous] == kInfinity) continue;
      const double candidate = cumulative_[previous] + transition(previous, next);
      if (candidate < best) {
        best = candidate;
        best_previous = previous;
      }
    }
    next_cumulative_[next] = best + observation_costs[next];
    pointers[next] = best_previous;
  }

  double minimum = *std::min_element(next_cumulative_.begin(), next_cumulative_.end());
  if (minimum == kInfinity && previous_count > 0) {
    // No finite path reaches this frame: restart from its own observations.
    std::fill(pointers.begin(), pointers.end(), -1);
    next_cumulative_ = observation_costs;
    minimum = *std::min_element(next_cumulative_.begin(), next_cumulative_.end());
  }
  if (minimum == kInfinity) {
    std::fill(next_cumulative_.begin(), next_cumulative_.end(), 0.0);
    minimum = 0.0;
  }
  for (double& cost : next_cumulative_) cost -= minimum;
  cumulative_.swap(next_cumulative_);
  newest_ = slot;
  stored_ = std::min(stored_ + 1, window_);
}

int ViterbiSmoother::bestCurrent() const {
  if (cumulative_.empty()) return -1;
  return static_cast<int>(std::min_element(cumulative_.begin(), cumulative_.end()) -
                          cumulative_.begin());
}

double ViterbiSmoother::bestCost() const {
  const int best = bestCurrent();
  return best < 0 ? kInfinity : cumulative_[best];
}

int ViterbiSmoother::bestAtLag(int lag) const {
  if (lag < 0 || lag >= stored_) return -1;
  int index = bestCurrent();
  int slot = newest_;
  for (int step = 0; step < lag && index >= 0; ++step) {
    index = back_pointers_[slot][index];
    slot = (slot + window_ - 1) % window_;
  }
  return index;
}

std::vector<int> ViterbiSmoother::bestPath() const {
  std::vector<int> path(stored_, -1);
  int index = bestCurrent();
  int slot = newest_;
  for (int position = stored_ - 1; position >= 0 && index >= 0; --position) {
    path[position] = index;
    index = back_pointers_[slot][index];
    slot = (slot + window_ - 1) % window_;
  }
  return path;
}

}  // namespace skeleton_fusion::core
