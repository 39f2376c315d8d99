#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "skeleton_fusion/core/viterbi_smoother.h"

using skeleton_fusion::core::ViterbiMode;
using Smoother = skeleton_fusion::core::ViterbiSmoother<int>;

namespace {

// A random trellis: observation costs per frame and transition costs between frames.
struct Trellis {
  std::vector<std::vector<double>> observation;                // [t][l]
  std::vector<std::vector<std::vector<double>>> transition;  // [t][from][to], t >= 1
};

Trellis randomTrellis(std::mt19937* random, int frames, int max_states) {
  std::uniform_int_distribution<int> states(1, max_states);
  std::uniform_real_distribution<double> cost(0.0, 10.0);
  Trellis trellis;
  for (int t = 0; t < frames; ++t) {
    std::vector<double> obs(states(*random));
    for (double& c : obs) c = cost(*random);
    trellis.observation.push_back(obs);
    std::vector<std::vector<double>> trans;
    if (t > 0) {
      trans.assign(trellis.observation[t - 1].size(), std::vector<double>(obs.size()));
      for (auto& row : trans) {
        for (double& c : row) c = cost(*random);
      }
    }
    trellis.transition.push_back(trans);
  }
  return trellis;
}

double pathCost(const Trellis& trellis, const std::vector<int>& path) {
  double total = trellis.observation[0][path[0]];
  for (size_t t = 1; t < path.size(); ++t) {
    total += trellis.transition[t][path[t - 1]][path[t]] + trellis.observation[t][path[t]];
  }
  return total;
}

// Naive reference: full trellis over frames 0..last with every back pointer kept.
std::vector<int> naiveViterbi(const Trellis& trellis, int last) {
  std::vector<std::vector<double>> cost(last + 1);
  std::vector<std::vector<int>> back(last + 1);
  cost[0] = trellis.observation[0];
  back[0].assign(cost[0].size(), -1);
  for (int t = 1; t <= last; ++t) {
    const size_t n = trellis.observation[t].size();
    cost[t].assign(n, std::numeric_limits<double>::infinity());
    back[t].assign(n, -1);
    for (size_t to = 0; to < n; ++to) {
      for (size_t from = 0; from < cost[t - 1].size(); ++from) {
        const double c = cost[t - 1][from] + trellis.transition[t][from][to];
        if (c < cost[t][to]) {
          cost[t][to] = c;
          back[t][to] = static_cast<int>(from);
        }
      }
      cost[t][to] += trellis.observation[t][to];
    }
  }
  std::vector<int> path(last + 1);
  path[last] = static_cast<int>(std::min_element(cost[last].begin(), cost[last].end()) - cost[last].begin());
  for (int t = last; t > 0; --t) path[t - 1] = back[t][path[t]];
  return path;
}

// Every path over frames 0..last, the cheapest kept.
std::vector<int> bruteForce(const Trellis& trellis, int last) {
  std::vector<int> path(last + 1, 0), best;
  double best_cost = std::numeric_limits<double>::infinity();
  while (true) {
    const double c = pathCost(trellis, path);
    if (c < best_cost) {
      best_cost = c;
      best = path;
    }
    int t = last;
    while (t >= 0 && ++path[t] == static_cast<int>(trellis.observation[t].size())) path[t--] = 0;
    if (t < 0) break;
  }
  return best;
}

// States are their own indices; the stamp is the frame number.
void feed(Smoother* smoother, const Trellis& trellis, int t) {
  std::vector<int> states(trellis.observation[t].size());
  for (size_t l = 0; l < states.size(); ++l) states[l] = static_cast<int>(l);
  smoother->addFrame(t, &states, trellis.observation[t], [&](int from, int to, double dt) {
    EXPECT_DOUBLE_EQ(dt, 1.0);
    return trellis.transition[t][from][to];
  });
}

// The trellis of frames first..last alone (the sliding window's view of it).
Trellis window(const Trellis& trellis, int first, int last) {
  Trellis part;
  for (int t = first; t <= last; ++t) {
    part.observation.push_back(trellis.observation[t]);
    part.transition.push_back(t == first ? std::vector<std::vector<double>>() : trellis.transition[t]);
  }
  return part;
}

// Adds a frame of `costs.size()` states numbered from 0.
void addCosts(Smoother* smoother, double stamp, const std::vector<double>& costs,
              const Smoother::TransitionCost& transition) {
  std::vector<int> states(costs.size());
  for (size_t l = 0; l < states.size(); ++l) states[l] = static_cast<int>(l);
  smoother->addFrame(stamp, &states, costs, transition);
}

}  // namespace

TEST(ViterbiSmoother, NaiveReferenceEqualsBruteForce) {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 random(seed);
    const Trellis trellis = randomTrellis(&random, 6, 4);
    for (int last = 0; last < 6; ++last) {
      const std::vector<int> naive = naiveViterbi(trellis, last);
      const std::vector<int> brute = bruteForce(trellis, last);
      ASSERT_NEAR(pathCost(trellis, naive), pathCost(trellis, brute), 1e-9) << "seed " << seed;
      ASSERT_EQ(naive, brute) << "seed " << seed << " frames 0.." << last;
    }
  }
}

TEST(ViterbiSmoother, IncrementalSearchFollowsTheBestPathAtEveryLag) {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 random(seed);
    const int frames = 9;
    const Trellis trellis = randomTrellis(&random, frames, 4);
    for (int window : {1, 3, 10}) {
      Smoother smoother(window);
      for (int t = 0; t < frames; ++t) {
        feed(&smoother, trellis, t);
        const std::vector<int> best = bruteForce(trellis, t);
        ASSERT_EQ(smoother.storedFrames(), std::min(t + 1, window));
        ASSERT_EQ(smoother.bestCurrent(), best[t]) << "seed " << seed << " t " << t;
        for (int lag = 0; lag < smoother.storedFrames(); ++lag) {
          ASSERT_EQ(smoother.bestAtLag(lag), best[t - lag])
              << "seed " << seed << " window " << window << " t " << t << " lag " << lag;
        }
        EXPECT_EQ(smoother.bestAtLag(smoother.storedFrames()), -1);
        const std::vector<int> path = smoother.bestPath();
        ASSERT_EQ(path, std::vector<int>(best.end() - smoother.storedFrames(), best.end()));
      }
    }
  }
}

TEST(ViterbiSmoother, SlidingWindowFindsTheBestPathOverExactlyTheLastMFrames) {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 random(seed);
    const int frames = 9;
    const Trellis trellis = randomTrellis(&random, frames, 4);
    for (int window_frames : {1, 3, 5}) {
      Smoother smoother(window_frames, ViterbiMode::kSlidingWindow);
      for (int t = 0; t < frames; ++t) {
        feed(&smoother, trellis, t);
        const int first = std::max(0, t - window_frames + 1);
        const std::vector<int> best = bruteForce(window(trellis, first, t), t - first);
        ASSERT_EQ(smoother.bestPath(), best)
            << "seed " << seed << " window " << window_frames << " t " << t;
        for (int lag = 0; lag < smoother.storedFrames(); ++lag) {
          ASSERT_EQ(smoother.bestAtLag(lag), best[best.size() - 1 - lag]);
        }
      }
    }
  }
}

TEST(ViterbiSmoother, TheSlidingWindowForgetsWhatTheIncrementalSearchRemembers) {
  // Frame 0 strongly prefers state 0; staying costs nothing, switching 3. Incrementally the
  // path keeps state 0 however long; a 2-frame window sees only the later frames' slight
  // preference for state 1.
  const auto stay = [](int from, int to, double) { return from == to ? 0.0 : 3.0; };
  Smoother incremental(2, ViterbiMode::kIncremental);
  Smoother sliding(2, ViterbiMode::kSlidingWindow);
  for (Smoother* smoother : {&incremental, &sliding}) {
    addCosts(smoother, 0.0, {0.0, 5.0}, nullptr);
    for (int t = 1; t <= 3; ++t) addCosts(smoother, t, {0.4, 0.0}, stay);
  }
  EXPECT_EQ(incremental.bestCurrent(), 0);  // 1.2 against 3 or more
  EXPECT_EQ(sliding.bestCurrent(), 1);      // 0 against 0.8
}

TEST(ViterbiSmoother, KeepsEachFrameStatesAndStamp) {
  skeleton_fusion::core::ViterbiSmoother<std::string> smoother(3);
  const auto free = [](const std::string&, const std::string&, double) { return 0.0; };
  for (int t = 0; t < 5; ++t) {
    std::vector<std::string> states = {"a" + std::to_string(t), "b" + std::to_string(t)};
    smoother.addFrame(0.1 * t, &states, {1.0, 0.0}, free);
  }
  ASSERT_EQ(smoother.storedFrames(), 3);
  EXPECT_EQ(smoother.statesAtLag(0)[0], "a4");
  EXPECT_EQ(*smoother.bestStateAtLag(2), "b2");
  EXPECT_DOUBLE_EQ(smoother.stampAtLag(1), 0.3);
  EXPECT_EQ(smoother.bestStateAtLag(3), nullptr);
  EXPECT_THROW(smoother.statesAtLag(3), std::out_of_range);
}

TEST(ViterbiSmoother, InfiniteCostsAreAvoidedAndAllInfiniteRestarts) {
  const double inf = std::numeric_limits<double>::infinity();
  Smoother smoother(5);
  addCosts(&smoother, 0.0, {0.0, 1.0}, nullptr);
  // Hypothesis 0 of the new frame is impossible: the best path ends at 1.
  addCosts(&smoother, 1.0, {inf, 5.0}, [](int, int, double) { return 0.0; });
  EXPECT_EQ(smoother.bestCurrent(), 1);
  EXPECT_EQ(smoother.bestAtLag(1), 0);
  // Every transition impossible: the trellis restarts from this frame's observations.
  addCosts(&smoother, 2.0, {3.0, 2.0, 4.0}, [&](int, int, double) { return inf; });
  EXPECT_EQ(smoother.bestCurrent(), 1);
  EXPECT_EQ(smoother.bestAtLag(1), -1);
  EXPECT_DOUBLE_EQ(smoother.cumulativeCosts()[0], 1.0);
  EXPECT_THROW(addCosts(&smoother, 3.0, {}, nullptr), std::invalid_argument);
  std::vector<int> two = {0, 1};
  EXPECT_THROW(smoother.addFrame(3.0, &two, {1.0}, nullptr), std::invalid_argument);
  EXPECT_THROW(Smoother(0), std::invalid_argument);
}

TEST(ViterbiSmoother, TransitionsAreEvaluatedOncePerPairWhateverTheWindowAndMode) {
  for (ViterbiMode mode : {ViterbiMode::kIncremental, ViterbiMode::kSlidingWindow}) {
    for (int window_frames : {2, 10, 50}) {
      Smoother smoother(window_frames, mode);
      long calls = 0;
      addCosts(&smoother, 0.0, {1.0, 2.0, 3.0}, nullptr);
      for (int t = 1; t <= 100; ++t) {
        addCosts(&smoother, t, {1.0, 2.0, 3.0}, [&](int, int, double) { ++calls; return 1.0; });
      }
      EXPECT_EQ(calls, 100 * 9) << "window " << window_frames;
    }
  }
}
