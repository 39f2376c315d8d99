// The Viterbi search of the paper (eq. 2 to 4) in cost form (negative log-likelihoods, so that
// nothing underflows), over frames of hypotheses that the smoother keeps itself (the last
// `window` of them, with their stamps):
//   J_t(l) = obs_t(l) + min_{l'} [ trans(l' -> l) + J_{t-1}(l') ]
// Two ways to run it:
//  * kIncremental: each new frame costs O(L_{t-1} * L_t) transition evaluations and the path
//    memory is unbounded (J carries everything since the last restart); the window M only
//    bounds how far back the best path can be traced.
//  * kSlidingWindow (the paper): the best path over exactly the last M frames, starting from
//    the oldest frame's observation costs alone; each frame's transitions are evaluated once,
//    when it arrives, and the search over the window is redone from them (O(M * L^2) additions).
// The zero-lag estimate is the end of the best path, the smoothed estimate at t - lag
// (lag < M) its back-traced point. The number of hypotheses may change from frame to frame.
// Costs may be +infinity (an impossible hypothesis or transition). A frame that no finite
// path reaches starts the trellis afresh from its own observation costs.
#pragma once

#include <algorithm>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace skeleton_fusion::core {

enum class ViterbiMode { kIncremental, kSlidingWindow };

template <typename State>
class ViterbiSmoother {
 public:
  // transition(previous_state, next_state, dt) -> cost.
  using TransitionCost = std::function<double(const State&, const State&, double)>;

  explicit ViterbiSmoother(int window = 10, ViterbiMode mode = ViterbiMode::kIncremental)
      : window_(window), mode_(mode), frames_(window > 0 ? window + 1 : 1) {
    if (window < 1) {
      throw std::invalid_argument("ViterbiSmoother: window " + std::to_string(window) +
                                  " must be at least 1 frame");
    }
  }

  // Adds a frame of states (at least one) with one observation cost each, taken at `stamp`.
  // `states` is swapped with the storage of the frame this one replaces (no allocation once
  // warm); the caller gets that old frame's states back to reuse.
  void addFrame(double stamp, std::vector<State>* states,
                const std::vector<double>& observation_costs, const TransitionCost& transition) {
    const int count = static_cast<int>(states->size());
    if (count == 0 || observation_costs.size() != states->size()) {
      throw std::invalid_argument("ViterbiSmoother::addFrame: " + std::to_string(count) +
                                  " states and " + std::to_string(observation_costs.size()) +
                                  " observation costs (at least one each, as many)");
    }
    const Frame* previous = stored_ > 0 ? &frames_[newest_] : nullptr;
    const int slot = (newest_ + 1) % ringSize();
    Frame& frame = frames_[slot];
    frame.states.swap(*states);
    frame.stamp = stamp;
    frame.observation = observation_costs;
    frame.transition.clear();
    if (previous != nullptr) {
      const int previous_count = static_cast<int>(previous->states.size());
      const double dt = stamp - previous->stamp;
      frame.transition.resize(static_cast<size_t>(previous_count) * count);
      for (int from = 0; from < previous_count; ++from) {
        for (int to = 0; to < count; ++to) {
          frame.transition[from * count + to] =
              transition(previous->states[from], frame.states[to], dt);
        }
      }
    }
    newest_ = slot;
    stored_ = std::min(stored_ + 1, window_);
    if (mode_ == ViterbiMode::kIncremental) {
      advance(&frame, previous != nullptr ? &cumulative_ : nullptr);
    } else {
      searchWindow();
    }
  }

  void reset() {
    stored_ = 0;
    newest_ = -1;
    cumulative_.clear();
  }

  int window() const { return window_; }
  ViterbiMode mode() const { return mode_; }
  // Frames held for back-tracking (at most the window).
  int storedFrames() const { return stored_; }
  // Index of the state ending the best path in the newest frame (-1 before any frame).
  int bestCurrent() const {
    if (cumulative_.empty()) return -1;
    return static_cast<int>(std::min_element(cumulative_.begin(), cumulative_.end()) -
                            cumulative_.begin());
  }
  // Cumulative cost of that path, relative to the costs removed when normalising.
  double bestCost() const {
    const int best = bestCurrent();
    return best < 0 ? kInfinity : cumulative_[best];
  }
  // State index `lag` frames before the newest on the best path ending now; -1 when lag is
  // not below storedFrames() or the path starts later (trellis restarted).
  int bestAtLag(int lag) const {
    if (lag < 0 || lag >= stored_) return -1;
    int index = bestCurrent();
    int slot = newest_;
    for (int step = 0; step < lag && index >= 0; ++step) {
      index = frames_[slot].back_pointers[index];
      slot = (slot + ringSize() - 1) % ringSize();
    }
    return index;
  }
  // The best path over the stored frames, oldest first (-1 before a restart).
  std::vector<int> bestPath() const {
    std::vector<int> path(stored_, -1);
    int index = bestCurrent();
    int slot = newest_;
    for (int position = stored_ - 1; position >= 0 && index >= 0; --position) {
      path[position] = index;
      index = frames_[slot].back_pointers[index];
      slot = (slot + ringSize() - 1) % ringSize();
    }
    return path;
  }
  // Cumulative costs of the newest frame, minus their minimum.
  const std::vector<double>& cumulativeCosts() const { return cumulative_; }

  // The states and stamp of the frame `lag` frames before the newest (lag < storedFrames()).
  const std::vector<State>& statesAtLag(int lag) const { return frames_[slotAtLag(lag)].states; }
  double stampAtLag(int lag) const { return frames_[slotAtLag(lag)].stamp; }
  // The state on the best path `lag` frames back, null when there is none.
  const State* bestStateAtLag(int lag) const {
    const int index = bestAtLag(lag);
    return index < 0 ? nullptr : &statesAtLag(lag)[index];
  }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  struct Frame {
    double stamp = 0.0;
    std::vector<State> states;
    std::vector<double> observation;
    std::vector<double> transition;  // [from * count + to], from the previous frame's states
    std::vector<int> back_pointers;
  };

  // One frame more than the window: the previous frame stays whole while the next is built.
  int ringSize() const { return window_ + 1; }
  int slotAtLag(int lag) const {
    if (lag < 0 || lag >= stored_) {
      throw std::out_of_range("ViterbiSmoother: lag " + std::to_string(lag) + " with " +
                              std::to_string(stored_) + " frames stored");
    }
    return (newest_ - lag + ringSize()) % ringSize();
  }

  // One Viterbi step into `frame` from the cumulative costs of the frame before it (null: the
  // path starts here). Leaves the frame's cumulative costs in cumulative_.
  void advance(Frame* frame, const std::vector<double>* previous_cumulative) {
    const int count = static_cast<int>(frame->states.size());
    frame->back_pointers.assign(count, -1);
    next_cumulative_.assign(count, kInfinity);
    if (previous_cumulative == nullptr) {
      next_cumulative_ = frame->observation;
    } else {
      const int previous_count = static_cast<int>(previous_cumulative->size());
      for (int to = 0; to < count; ++to) {
        double best = kInfinity;
        int best_previous = -1;
        for (int from = 0; from < previous_count; ++from) {
          if ((*previous_cumulative)[from] == kInfinity) continue;
          const double candidate =
              (*previous_cumulative)[from] + frame->transition[from * count + to];
          if (candidate < best) {
            best = candidate;
            best_previous = from;
          }
        }
        next_cumulative_[to] = best + frame->observation[to];
        frame->back_pointers[to] = best_previous;
      }
    }
    double minimum = *std::min_element(next_cumulative_.begin(), next_cumulative_.end());
    if (minimum == kInfinity && previous_cumulative != nullptr) {
      // No finite path reaches this frame: restart from its own observations.
      std::fill(frame->back_pointers.begin(), frame->back_pointers.end(), -1);
      next_cumulative_ = frame->observation;
      minimum = *std::min_element(next_cumulative_.begin(), next_cumulative_.end());
    }
    if (minimum == kInfinity) {
      std::fill(next_cumulative_.begin(), next_cumulative_.end(), 0.0);
      minimum = 0.0;
    }
    for (double& cost : next_cumulative_) cost -= minimum;
    cumulative_.swap(next_cumulative_);
  }

  // The sliding window: the search redone over the stored frames, oldest first.
  void searchWindow() {
    for (int lag = stored_ - 1; lag >= 0; --lag) {
      advance(&frames_[slotAtLag(lag)], lag == stored_ - 1 ? nullptr : &cumulative_);
    }
  }

  int window_;
  ViterbiMode mode_;
  int stored_ = 0;
  int newest_ = -1;           // ring index of the newest frame
  std::vector<Frame> frames_;  // ring of window + 1 frames
  std::vector<double> cumulative_;
  std::vector<double> next_cumulative_;
};

}  // namespace skeleton_fusion::core
