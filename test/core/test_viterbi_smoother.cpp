#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "skeleton_fusion/core/viterbi_smoother.h"

using skeleton_fusion::core::ViterbiSmoother;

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

void feed(ViterbiSmoother* smoother, const Trellis& trellis, int t) {
  smoother->addFrame(trellis.observation[t], [&](int from, int to) {
    return trellis.transition[t][from][to];
  });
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
      ViterbiSmoother smoother(window);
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

TEST(ViterbiSmoother, InfiniteCostsAreAvoidedAndAllInfiniteRestarts) {
  const double inf = std::numeric_limits<double>::infinity();
  ViterbiSmoother smoother(5);
  smoother.addFrame({0.0, 1.0}, nullptr);
  // Hypothesis 0 of the new frame is impossible: the best path ends at 1.
  smoother.addFrame({inf, 5.0}, [](int, int) { return 0.0; });
  EXPECT_EQ(smoother.bestCurrent(), 1);
  EXPECT_EQ(smoother.bestAtLag(1), 0);
  // Every transition impossible: the trellis restarts from this frame's observations.
  smoother.addFrame({3.0, 2.0, 4.0}, [&](int, int) { return inf; });
  EXPECT_EQ(smoother.bestCurrent(), 1);
  EXPECT_EQ(smoother.bestAtLag(1), -1);
  EXPECT_DOUBLE_EQ(smoother.cumulativeCosts()[0], 1.0);
  EXPECT_THROW(smoother.addFrame({}, nullptr), std::invalid_argument);
  EXPECT_THROW(ViterbiSmoother(0), std::invalid_argument);
}

TEST(ViterbiSmoother, TransitionsAreEvaluatedOncePerPairWhateverTheWindow) {
  for (int window : {2, 10, 50}) {
    ViterbiSmoother smoother(window);
    long calls = 0;
    smoother.addFrame({1.0, 2.0, 3.0}, nullptr);
    for (int t = 0; t < 100; ++t) {
      smoother.addFrame({1.0, 2.0, 3.0}, [&](int, int) { ++calls; return 1.0; });
    }
    EXPECT_EQ(calls, 100 * 9) << "window " << window;
  }
}
