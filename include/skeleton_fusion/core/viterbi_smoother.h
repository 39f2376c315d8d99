// The Viterbi search of the paper (eq. 2 to 4) in cost form (negative log-likelihoods, so that
// nothing underflows), run incrementally: each new frame costs O(L_{t-1} * L_t) transition
// evaluations, whatever the window. The window M only bounds how far back the best path can be
// traced: the zero-lag estimate is the end of the best path, the smoothed estimate at t - lag
// (lag < M) its back-traced point.
//   J_t(l) = obs_t(l) + min_{l'} [ trans(l' -> l) + J_{t-1}(l') ]
// The number of hypotheses may change from frame to frame. Costs may be +infinity (an
// impossible hypothesis or transition). A frame in which every cumulative cost is infinite
// starts the trellis afresh from its own observation costs.
#pragma once

#include <functional>
#include <vector>

namespace skeleton_fusion::core {

class ViterbiSmoother {
 public:
  // transition(previous_index, next_index) -> cost.
  using TransitionCost = std::function<double(int, int)>;

  explicit ViterbiSmoother(int window = 10);

  // Adds a frame with one observation cost per hypothesis (at least one hypothesis).
  void addFrame(const std::vector<double>& observation_costs, const TransitionCost& transition);
  void reset();

  int window() const { return window_; }
  // Frames held for back-tracking (at most the window).
  int storedFrames() const { return stored_; }
  // Index of the hypothesis ending the best path in the newest frame (-1 before any frame).
  int bestCurrent() const;
  // Cumulative cost of that path, relative to the costs removed when normalising.
  double bestCost() const;
  // Hypothesis index `lag` frames before the newest on the best path ending now; -1 when lag is
  // not below storedFrames() or the path starts later (trellis restarted).
  int bestAtLag(int lag) const;
  // The best path over the stored frames, oldest first (-1 before a restart).
  std::vector<int> bestPath() const;
  // Cumulative costs of the newest frame, minus their minimum.
  const std::vector<double>& cumulativeCosts() const { return cumulative_; }

 private:
  int window_;
  int stored_ = 0;
  int newest_ = -1;                            // ring index of the newest frame
  std::vector<std::vector<int>> back_pointers_;  // ring of `window` frames
  std::vector<double> cumulative_;
  std::vector<double> next_cumulative_;
};

}  // namespace skeleton_fusion::core
