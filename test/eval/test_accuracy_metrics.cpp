#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "skeleton_fusion/eval/accuracy_metrics.h"
#include "test_skeletons.h"

using namespace skeleton_fusion;
using core::Skeleton;
using eval::AccuracyAccumulator;
using eval::AccuracyOptions;
using eval::AccuracySummary;

using eval::test::tPose;
using eval::test::shifted;

namespace {
constexpr double kDt = 1.0 / 30.0;
}  // namespace

TEST(AccuracyAccumulator, ConstantOffsetOf75MillimetresIsWithin100NotWithin50) {
  AccuracyAccumulator accumulator;
  const Skeleton truth = tPose();
  for (int frame = 0; frame < 10; ++frame) {
    accumulator.add(frame * kDt, shifted(truth, {0.0, 0.075, 0.0}), truth);
  }
  const AccuracySummary summary = accumulator.summary();
  EXPECT_EQ(summary.frames, 10);
  EXPECT_EQ(summary.overall.count, 10 * core::kJointCount);
  EXPECT_EQ(summary.overall.misses, 0);
  EXPECT_DOUBLE_EQ(summary.overall.within[0], 0.0);
  EXPECT_DOUBLE_EQ(summary.overall.within[1], 1.0);
  EXPECT_DOUBLE_EQ(summary.overall.within[2], 1.0);
  EXPECT_DOUBLE_EQ(summary.overall.within[3], 1.0);
  EXPECT_NEAR(summary.overall.mpjpe, 0.075, 1e-12);
  EXPECT_NEAR(summary.overall.median, 0.075, 1e-12);
  EXPECT_NEAR(summary.overall.p95, 0.075, 1e-12);
  EXPECT_NEAR(summary.overall.max, 0.075, 1e-12);
  EXPECT_EQ(summary.overall.swaps, 0);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    EXPECT_EQ(summary.per_joint[joint].count, 10);
    EXPECT_DOUBLE_EQ(summary.per_joint[joint].within[0], 0.0);
    EXPECT_DOUBLE_EQ(summary.per_joint[joint].within[1], 1.0);
    EXPECT_NEAR(summary.per_joint[joint].mpjpe, 0.075, 1e-12);
  }
}

TEST(AccuracyAccumulator, ErrorsTenToHundredMillimetresGiveHandComputedPercentiles) {
  AccuracyAccumulator accumulator;
  const Skeleton truth = tPose();
  for (int step = 1; step <= 10; ++step) {
    accumulator.add(step * kDt, shifted(truth, {0.0, step / 100.0, 0.0}), truth);
  }
  const AccuracySummary summary = accumulator.summary();
  // Per joint the errors are 10, 20, ..., 100 mm: rank 0.5 * 9 = 4.5 -> (50 + 60) / 2;
  // rank 0.95 * 9 = 8.55 -> 90 + 0.55 * 10.
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    EXPECT_NEAR(summary.per_joint[joint].median, 0.055, 1e-12);
    EXPECT_NEAR(summary.per_joint[joint].p95, 0.0955, 1e-12);
    EXPECT_NEAR(summary.per_joint[joint].max, 0.100, 1e-12);
    EXPECT_NEAR(summary.per_joint[joint].mpjpe, 0.055, 1e-12);
  }
  // Overall each error appears 15 times (150 values): rank 74.5 lies between the last 50 mm
  // (index 74) and the first 60 mm (index 75); rank 141.55 lies among the 100 mm ones.
  EXPECT_NEAR(summary.overall.median, 0.055, 1e-12);
  EXPECT_NEAR(summary.overall.p95, 0.100, 1e-12);
  EXPECT_NEAR(summary.overall.max, 0.100, 1e-12);
  EXPECT_DOUBLE_EQ(summary.overall.within[0], 0.5);  // 10..50 mm, the threshold included
  EXPECT_DOUBLE_EQ(summary.overall.within[1], 1.0);
}

TEST(AccuracyAccumulator, MissesCountBeyondEveryThresholdButNotInTheErrors) {
  AccuracyAccumulator accumulator;
  const Skeleton truth = tPose();
  for (int frame = 0; frame < 3; ++frame) {
    accumulator.add(frame * kDt, shifted(truth, {0.0, 0.075, 0.0}), truth);
  }
  accumulator.addMissing(3 * kDt, truth);
  Skeleton without_hand = shifted(truth, {0.0, 0.075, 0.0});
  without_hand.confidences[core::kLeftHand] = 0.0;
  Skeleton truth_without_head = truth;
  truth_without_head.confidences[core::kHead] = 0.0;  // not scored at all
  accumulator.add(4 * kDt, without_hand, truth_without_head);

  const AccuracySummary summary = accumulator.summary();
  EXPECT_EQ(summary.frames, 5);
  EXPECT_EQ(summary.missing_frames, 1);
  EXPECT_EQ(summary.overall.count, 5 * core::kJointCount - 1);
  EXPECT_EQ(summary.overall.misses, core::kJointCount + 1);
  EXPECT_DOUBLE_EQ(summary.overall.within[0], 0.0);
  EXPECT_DOUBLE_EQ(summary.overall.within[1], 58.0 / 74.0);
  EXPECT_DOUBLE_EQ(summary.overall.within[3], 58.0 / 74.0);
  EXPECT_NEAR(summary.overall.mpjpe, 0.075, 1e-12);
  EXPECT_NEAR(summary.overall.max, 0.075, 1e-12);

  EXPECT_EQ(summary.per_joint[core::kLeftHand].count, 5);
  EXPECT_EQ(summary.per_joint[core::kLeftHand].misses, 2);
  EXPECT_DOUBLE_EQ(summary.per_joint[core::kLeftHand].within[1], 0.6);
  EXPECT_EQ(summary.per_joint[core::kHead].count, 4);
  EXPECT_EQ(summary.per_joint[core::kHead].misses, 1);
}

TEST(AccuracyAccumulator, NoDataGivesNaN) {
  AccuracyAccumulator accumulator;
  accumulator.addMissing(0.0, tPose());
  const AccuracySummary summary = accumulator.summary();
  EXPECT_EQ(summary.overall.count, core::kJointCount);
  EXPECT_DOUBLE_EQ(summary.overall.within[3], 0.0);
  EXPECT_TRUE(std::isnan(summary.overall.mpjpe));
  EXPECT_TRUE(std::isnan(summary.overall.median));
  EXPECT_TRUE(std::isnan(summary.overall.p95));
  EXPECT_TRUE(std::isnan(summary.overall.max));
  EXPECT_TRUE(std::isnan(summary.overall.jitter));
  EXPECT_TRUE(std::isnan(summary.overall.bone_std));

  const AccuracySummary empty = AccuracyAccumulator().summary();
  EXPECT_EQ(empty.overall.count, 0);
  EXPECT_TRUE(std::isnan(empty.overall.within[0]));
}

TEST(AccuracyAccumulator, MirroredEstimateIsASwapAndAnUnmirroredOneIsNot) {
  const Skeleton truth = tPose();
  AccuracyAccumulator swapped;
  AccuracyAccumulator correct;
  for (int frame = 0; frame < 5; ++frame) {
    // 20 mm of error in alternating directions on the correct one.
    const Eigen::Vector3d noise(frame % 2 ? 0.02 : -0.02, 0.01, 0.0);
    swapped.add(frame * kDt, shifted(core::mirrored(truth), noise), truth);
    correct.add(frame * kDt, shifted(truth, noise), truth);
  }
  const AccuracySummary swapped_summary = swapped.summary();
  const AccuracySummary correct_summary = correct.summary();
  EXPECT_EQ(swapped_summary.overall.swaps, 5);
  EXPECT_EQ(correct_summary.overall.swaps, 0);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    const bool lateral = core::mirroredJoint(joint) != joint;
    EXPECT_EQ(swapped_summary.per_joint[joint].swaps, lateral ? 5 : 0) << core::jointName(joint);
    EXPECT_EQ(correct_summary.per_joint[joint].swaps, 0) << core::jointName(joint);
  }
}

TEST(AccuracyAccumulator, SwapNeedsTheMargin) {
  // True hips at x = +-0.1 m. The estimate's left hip (x = 0.03) is 0.07 m from the true left
  // hip and 0.13 m from the right one: nearer its own, no swap. Its right hip (x = 0.02) is
  // 0.12 m from the true right hip and 0.08 m from the left one: nearer the twin, but by
  // 0.04 m only, less than the default 0.05 m margin.
  const Skeleton truth = tPose();
  Skeleton estimate = truth;
  estimate.positions[core::kLeftHip].x() = 0.03;
  estimate.positions[core::kRightHip].x() = 0.02;
  AccuracyAccumulator accumulator;
  accumulator.add(0.0, estimate, truth);
  EXPECT_EQ(accumulator.summary().per_joint[core::kRightHip].swaps, 0);
  EXPECT_EQ(accumulator.summary().per_joint[core::kLeftHip].swaps, 0);

  AccuracyOptions no_margin;
  no_margin.swap_margin = 0.0;
  AccuracyAccumulator strict(no_margin);
  strict.add(0.0, estimate, truth);
  EXPECT_EQ(strict.summary().per_joint[core::kRightHip].swaps, 1);
  EXPECT_EQ(strict.summary().per_joint[core::kLeftHip].swaps, 0);
  EXPECT_EQ(strict.summary().overall.swaps, 0);  // the rest of the body is right
}

TEST(AccuracyAccumulator, ConstantVelocityHasNoJitter) {
  AccuracyAccumulator accumulator;
  const Skeleton start = tPose();
  const Eigen::Vector3d velocity(0.5, 0.2, -0.1);
  for (int frame = 0; frame < 30; ++frame) {
    const double stamp = 10.0 + frame * kDt;
    const Skeleton pose = shifted(start, velocity * (stamp - 10.0));
    accumulator.add(stamp, pose, pose);
  }
  const AccuracySummary summary = accumulator.summary();
  EXPECT_NEAR(summary.overall.jitter, 0.0, 1e-9);
  EXPECT_NEAR(summary.per_joint[core::kLeftHand].jitter, 0.0, 1e-9);
}

TEST(AccuracyAccumulator, ParabolaHasJitterEqualToItsAcceleration) {
  // x = a t^2 / 2 with a = 3 m/s^2 on irregular stamps: second differences are exact.
  constexpr double kAcceleration = 3.0;
  AccuracyAccumulator accumulator;
  const Skeleton start = tPose();
  double stamp = 0.0;
  for (int frame = 0; frame < 40; ++frame) {
    stamp += frame % 3 == 0 ? 0.030 : (frame % 3 == 1 ? 0.036 : 0.034);
    const Skeleton pose = shifted(start, {kAcceleration * stamp * stamp / 2.0, 0.0, 0.0});
    accumulator.add(stamp, pose, pose);
  }
  const AccuracySummary summary = accumulator.summary();
  EXPECT_NEAR(summary.overall.jitter, kAcceleration, 1e-6);
  EXPECT_NEAR(summary.per_joint[core::kHead].jitter, kAcceleration, 1e-6);
}

TEST(AccuracyAccumulator, JitterSkipsGapsAndMissingFrames) {
  // Constant velocity, but the body jumps by 0.5 m across a 0.2 s gap and again across a
  // missing frame: neither jump may count as acceleration.
  const Skeleton start = tPose();
  const Eigen::Vector3d velocity(0.5, 0.0, 0.0);
  const auto feed = [&](AccuracyAccumulator& accumulator) {
    for (int frame = 0; frame < 10; ++frame) {
      const double stamp = frame * kDt;
      const Skeleton pose = shifted(start, velocity * stamp);
      accumulator.add(stamp, pose, pose);
    }
    for (int frame = 0; frame < 10; ++frame) {
      const double stamp = 9 * kDt + 0.2 + frame * kDt;
      const Skeleton pose = shifted(start, velocity * stamp + Eigen::Vector3d(0.5, 0, 0));
      accumulator.add(stamp, pose, pose);
    }
    accumulator.addMissing(19 * kDt + 0.2 + kDt, start);
    for (int frame = 0; frame < 10; ++frame) {
      const double stamp = 19 * kDt + 0.2 + (frame + 2) * kDt;
      const Skeleton pose = shifted(start, velocity * stamp + Eigen::Vector3d(1.0, 0, 0));
      accumulator.add(stamp, pose, pose);
    }
  };
  AccuracyAccumulator accumulator;
  feed(accumulator);
  EXPECT_NEAR(accumulator.summary().overall.jitter, 0.0, 1e-9);

  // With a gap allowance above 0.2 s the first jump does count.
  AccuracyOptions loose;
  loose.max_jitter_gap = 0.5;
  AccuracyAccumulator loose_accumulator(loose);
  feed(loose_accumulator);
  EXPECT_GT(loose_accumulator.summary().overall.jitter, 1.0);
}

TEST(AccuracyAccumulator, JitterSkipsAJointInvalidInOneFrameOfTheTriple) {
  AccuracyAccumulator accumulator;
  const Skeleton start = tPose();
  for (int frame = 0; frame < 3; ++frame) {
    Skeleton pose = shifted(start, {frame == 1 ? 0.1 : 0.0, 0.0, 0.0});
    pose.confidences[core::kHead] = frame == 1 ? 0.0 : 1.0;
    accumulator.add(frame * kDt, pose, start);
  }
  const AccuracySummary summary = accumulator.summary();
  EXPECT_TRUE(std::isnan(summary.per_joint[core::kHead].jitter));
  // Every other joint goes 0.1 m out and back in two steps of dt:
  // |(-0.1 / dt) - (0.1 / dt)| * 2 / (2 dt) = 0.2 / dt^2.
  EXPECT_NEAR(summary.per_joint[core::kNeck].jitter, 0.2 / (kDt * kDt), 1e-6);
  EXPECT_NEAR(summary.overall.jitter, 0.2 / (kDt * kDt), 1e-6);
}

TEST(AccuracyAccumulator, RigidSkeletonHasNoBoneLengthSpread) {
  AccuracyAccumulator accumulator;
  const Skeleton start = tPose();
  for (int frame = 0; frame < 20; ++frame) {
    const Skeleton pose = shifted(start, {0.01 * frame, 0.0, 0.0});
    accumulator.add(frame * kDt, pose, pose);
  }
  const AccuracySummary summary = accumulator.summary();
  EXPECT_NEAR(summary.overall.bone_std, 0.0, 1e-12);
  EXPECT_NEAR(summary.per_joint[core::kLeftElbow].bone_std, 0.0, 1e-12);
}

TEST(AccuracyAccumulator, AlternatingForearmHasKnownBoneLengthSpread) {
  // The left forearm is 0.25 m and 0.35 m in turn: population std 0.05 m. Averaged with the
  // 13 steady bones overall; with the steady upper arm at the elbow.
  AccuracyAccumulator accumulator;
  const Skeleton truth = tPose();
  for (int frame = 0; frame < 20; ++frame) {
    Skeleton estimate = truth;
    estimate.positions[core::kLeftHand].x() = frame % 2 ? 0.80 : 0.70;
    accumulator.add(frame * kDt, estimate, truth);
  }
  const AccuracySummary summary = accumulator.summary();
  EXPECT_NEAR(summary.overall.bone_std, 0.05 / 14.0, 1e-12);
  EXPECT_NEAR(summary.per_joint[core::kLeftHand].bone_std, 0.05, 1e-12);
  EXPECT_NEAR(summary.per_joint[core::kLeftElbow].bone_std, 0.025, 1e-12);
  EXPECT_NEAR(summary.per_joint[core::kRightHand].bone_std, 0.0, 1e-12);
}

TEST(AccuracyAccumulator, InvalidOptionsAreProgrammingErrors) {
  AccuracyOptions negative_margin;
  negative_margin.swap_margin = -0.01;
  EXPECT_THROW(AccuracyAccumulator{negative_margin}, std::invalid_argument);
  AccuracyOptions zero_gap;
  zero_gap.max_jitter_gap = 0.0;
  EXPECT_THROW(AccuracyAccumulator{zero_gap}, std::invalid_argument);
}
