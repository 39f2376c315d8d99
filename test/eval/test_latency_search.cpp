#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "skeleton_fusion/eval/latency_search.h"
#include "test_skeletons.h"

using namespace skeleton_fusion;
using core::Skeleton;
using eval::estimateLatency;
using eval::LatencySearchParams;
using eval::StampedSkeleton;
using eval::TruthTrack;

using eval::test::tPose;

namespace {
// Smooth motion: every joint sways on its own sinusoids (periods 0.9 to 2.5 s).
Skeleton poseAt(double t) {
  Skeleton pose = tPose();
  constexpr double kTwoPi = 2.0 * M_PI;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    pose.positions[joint] += Eigen::Vector3d(0.15 * std::sin(kTwoPi * 0.7 * t + joint),
                                             0.10 * std::sin(kTwoPi * 0.4 * t + 2.0 * joint),
                                             0.05 * std::sin(kTwoPi * 1.1 * t + 0.5 * joint));
  }
  return pose;
}

// Motion capture at 100 Hz over [0, duration].
TruthTrack captureTruth(double duration) {
  TruthTrack truth;
  for (int sample = 0; sample * 0.01 <= duration + 1e-9; ++sample) {
    truth.append(sample * 0.01, poseAt(sample * 0.01));
  }
  return truth;
}

// A 30 Hz estimate stream over [start, end] stamped `latency` after the pose it shows, with
// 5 mm of Gaussian noise per coordinate (fixed seed).
std::vector<StampedSkeleton> lateEstimates(double start, double end, double latency) {
  std::mt19937 generator(20240611);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<StampedSkeleton> estimates;
  for (double stamp = start; stamp <= end; stamp += 1.0 / 30.0) {
    Skeleton shown = poseAt(stamp - latency);
    for (Eigen::Vector3d& position : shown.positions) {
      position += Eigen::Vector3d(noise(generator), noise(generator), noise(generator));
    }
    estimates.push_back({stamp, shown});
  }
  return estimates;
}
}  // namespace

TEST(LatencySearch, FindsEstimatesStamped70MillisecondsLate) {
  const TruthTrack truth = captureTruth(10.0);
  LatencySearchParams params;
  params.step = 0.02;  // 0.07 is off the grid: the refinement has to find it
  const auto found = estimateLatency(lateEstimates(0.0, 10.0, 0.07), truth, params);
  ASSERT_TRUE(found);
  EXPECT_NEAR(found->latency, 0.07, 0.005);
  // The mean length of the noise alone (5 mm per axis) is 1.6 * 5 = 8 mm.
  EXPECT_LT(found->mean_error, 0.010);
  // Estimates whose window [t - 0.5, t + 0.5] lies in the 10 s truth: t in [0.5, 9.5].
  EXPECT_NEAR(static_cast<double>(found->matched_frames), 9.0 * 30.0, 2.0);
}

TEST(LatencySearch, EstimatesStampedEarlyGiveANegativeLatency) {
  const TruthTrack truth = captureTruth(10.0);
  const auto found = estimateLatency(lateEstimates(0.0, 10.0, -0.043), truth);
  ASSERT_TRUE(found);
  EXPECT_NEAR(found->latency, -0.043, 0.005);
}

TEST(LatencySearch, SkipsFramesInATruthGap) {
  // Truth missing between 4 and 5 s: those frames are skipped, the latency still found.
  TruthTrack truth;
  for (int sample = 0; sample <= 1000; ++sample) {
    const double stamp = sample * 0.01;
    if (stamp > 4.0 && stamp < 5.0) continue;
    truth.append(stamp, poseAt(stamp));
  }
  const auto found = estimateLatency(lateEstimates(0.0, 10.0, 0.07), truth);
  ASSERT_TRUE(found);
  EXPECT_NEAR(found->latency, 0.07, 0.005);
  EXPECT_LT(found->matched_frames, 9 * 30 - 25);
}

TEST(LatencySearch, TooFewMatchedFramesGiveNothing) {
  const TruthTrack truth = captureTruth(10.0);
  LatencySearchParams params;
  params.min_matched_frames = 30;
  // 20 frames, all within the usable window.
  EXPECT_FALSE(estimateLatency(lateEstimates(2.0, 2.0 + 19.5 / 30.0, 0.07), truth, params));
  // Estimates outside the truth's span match nothing.
  EXPECT_FALSE(estimateLatency(lateEstimates(20.0, 30.0, 0.07), truth, params));
  params.min_matched_frames = 10;
  EXPECT_TRUE(estimateLatency(lateEstimates(2.0, 2.0 + 19.5 / 30.0, 0.07), truth, params));
}

TEST(LatencySearch, InvalidInputsAreProgrammingErrors) {
  const TruthTrack truth = captureTruth(2.0);
  const auto estimates = lateEstimates(0.0, 2.0, 0.0);
  LatencySearchParams reversed;
  reversed.min_latency = 0.5;
  reversed.max_latency = -0.5;
  EXPECT_THROW(estimateLatency(estimates, truth, reversed), std::invalid_argument);
  LatencySearchParams zero_step;
  zero_step.step = 0.0;
  EXPECT_THROW(estimateLatency(estimates, truth, zero_step), std::invalid_argument);
  EXPECT_THROW(estimateLatency({}, truth), std::invalid_argument);
  EXPECT_THROW(estimateLatency(estimates, TruthTrack()), std::invalid_argument);
  EXPECT_TRUE(LatencySearchParams().validationError().empty());
}
