#include <gtest/gtest.h>

#include "skeleton_fusion/core/hypotheses.h"

using namespace skeleton_fusion::core;

namespace {
Skeleton numbered(double offset) {
  Skeleton skeleton;
  for (int joint = 0; joint < kJointCount; ++joint) {
    skeleton.positions[joint] = Eigen::Vector3d(offset + joint, 0, 0);
    skeleton.confidences[joint] = 1.0;
  }
  return skeleton;
}
}  // namespace

TEST(Hypotheses, EveryKindCanBeSwitched) {
  const Skeleton a = numbered(0.0), b = numbered(100.0), kalman = numbered(50.0);
  const std::vector<const Skeleton*> sensors = {&a, nullptr, &b};
  std::vector<Hypothesis> out;

  buildHypotheses(sensors, &kalman, HypothesisOptions{true, false, false}, &out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].sensor, 0);
  EXPECT_EQ(out[1].sensor, 2);

  buildHypotheses(sensors, &kalman, HypothesisOptions{true, true, true}, &out);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out[2].kind, HypothesisKind::kMirroredSensor);
  EXPECT_EQ(out[2].sensor, 0);
  EXPECT_EQ(out[2].skeleton.positions[kLeftHand], a.positions[kRightHand]);
  EXPECT_EQ(out[4].kind, HypothesisKind::kKalman);
  EXPECT_EQ(out[4].skeleton.positions[kHead], kalman.positions[kHead]);

  buildHypotheses(sensors, nullptr, HypothesisOptions{false, false, true}, &out);
  EXPECT_TRUE(out.empty());
  EXPECT_STREQ(hypothesisKindName(HypothesisKind::kMirroredSensor), "mirrored_sensor");
}

TEST(Hypotheses, SkeletonsWithoutValidJointsAreLeftOut) {
  const Skeleton empty;
  const Skeleton a = numbered(0.0);
  std::vector<Hypothesis> out;
  buildHypotheses({&empty, &a}, &empty, HypothesisOptions{true, true, true}, &out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].sensor, 1);
  EXPECT_EQ(out[1].kind, HypothesisKind::kMirroredSensor);
}

TEST(Hypotheses, CompletionFillsOnlyMissingJointsWithLowConfidence) {
  Skeleton partial = numbered(0.0);
  partial.confidences[kLeftFoot] = 0.0;
  partial.positions[kRightHand].x() = std::nan("");
  const Skeleton fallback = numbered(10.0);
  const Skeleton completed = completedSkeleton(partial, fallback);
  EXPECT_EQ(completed.positions[kLeftFoot], fallback.positions[kLeftFoot]);
  EXPECT_EQ(completed.positions[kRightHand], fallback.positions[kRightHand]);
  EXPECT_DOUBLE_EQ(completed.confidences[kLeftFoot], kFilledJointConfidence);
  EXPECT_EQ(completed.positions[kHead], partial.positions[kHead]);
  EXPECT_DOUBLE_EQ(completed.confidences[kHead], 1.0);
  EXPECT_EQ(completed.validJointCount(), kJointCount);
}
