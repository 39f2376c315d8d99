#include <gtest/gtest.h>

#include "skeleton_fusion/core/joint_error_stats.h"

using namespace skeleton_fusion::core;

namespace {
Skeleton at(const Eigen::Vector3d& position) {
  Skeleton skeleton;
  skeleton.positions.fill(position);
  skeleton.confidences.fill(1.0);
  return skeleton;
}
}  // namespace

TEST(JointErrorStats, ConstantOffsetOf75MillimetresCountsIn100NotIn50) {
  JointErrorStats stats;
  for (int frame = 0; frame < 10; ++frame) stats.add(at({0.075, 0, 0}), at({0, 0, 0}));
  EXPECT_EQ(stats.count(), 10 * kJointCount);
  EXPECT_DOUBLE_EQ(stats.fractionWithin(0.05), 0.0);
  EXPECT_DOUBLE_EQ(stats.fractionWithin(0.10), 1.0);
  EXPECT_NEAR(stats.meanError(), 0.075, 1e-12);
}

TEST(JointErrorStats, MissesCountAgainstEveryThreshold) {
  JointErrorStats stats;
  stats.add(at({0.01, 0, 0}), at({0, 0, 0}));
  stats.addMissing(at({0, 0, 0}));
  Skeleton partial = at({0.3, 0, 0});
  partial.confidences[kHead] = 0.0;
  Skeleton truth = at({0, 0, 0});
  truth.confidences[kTorso] = 0.0;  // not counted at all
  stats.add(partial, truth);
  EXPECT_EQ(stats.count(), 3 * kJointCount - 1);
  EXPECT_EQ(stats.misses(), kJointCount + 1);
  EXPECT_NEAR(stats.fractionWithin(0.05), 15.0 / 44.0, 1e-12);
  EXPECT_NEAR(stats.fractionWithin(0.20), 15.0 / 44.0, 1e-12);
  EXPECT_NEAR(stats.meanError(), (15 * 0.01 + 13 * 0.3) / 28.0, 1e-12);
}
