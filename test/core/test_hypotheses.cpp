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
  JointNoise noise_a{}, kalman_noise{};
  noise_a[kLeftHand] = 0.07;
  const std::vector<SensorSkeleton> sensors = {{&a, noise_a}, {nullptr, {}}, {&b, {}}};
  std::vector<Hypothesis> out;

  buildHypotheses(sensors, &kalman, kalman_noise, HypothesisOptions{true, false, false}, &out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].sensor, 0);
  EXPECT_EQ(out[1].sensor, 2);

  buildHypotheses(sensors, &kalman, kalman_noise, HypothesisOptions{true, true, true}, &out);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_DOUBLE_EQ(out[0].noise[kLeftHand], 0.07);
  EXPECT_EQ(out[2].kind, HypothesisKind::kMirroredSensor);
  EXPECT_EQ(out[2].sensor, 0);
  EXPECT_EQ(out[2].skeleton.positions[kLeftHand], a.positions[kRightHand]);
  EXPECT_DOUBLE_EQ(out[2].noise[kRightHand], 0.07);  // the noise follows its joint
  EXPECT_DOUBLE_EQ(out[2].noise[kLeftHand], 0.0);
  EXPECT_EQ(out[4].kind, HypothesisKind::kKalman);
  EXPECT_EQ(out[4].skeleton.positions[kHead], kalman.positions[kHead]);

  buildHypotheses(sensors, nullptr, kalman_noise, HypothesisOptions{false, false, true}, &out);
  EXPECT_TRUE(out.empty());
  EXPECT_STREQ(hypothesisKindName(HypothesisKind::kMirroredSensor), "mirrored_sensor");
}

TEST(Hypotheses, SkeletonsWithoutValidJointsAreLeftOut) {
  const Skeleton empty;
  const Skeleton a = numbered(0.0);
  std::vector<Hypothesis> out;
  buildHypotheses({{&empty, {}}, {&a, {}}}, &empty, JointNoise{}, HypothesisOptions{true, true, true},
                  &out);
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

TEST(Hypotheses, SensorNoiseGrowsWithTheSquareOfDepth) {
  CameraIntrinsics intrinsics = intrinsicsFromFieldOfView(1.0, 0.8, 160, 120);
  const PinholeCamera camera(intrinsics, Eigen::Isometry3d::Identity());
  Skeleton skeleton = numbered(0.0);
  skeleton.positions[kHead] = Eigen::Vector3d(0.1, 0.0, 2.0);
  skeleton.positions[kNeck] = Eigen::Vector3d(0.0, 0.3, 4.0);
  skeleton.confidences[kTorso] = 0.0;
  const JointNoise noise = sensorJointNoise(skeleton, camera, 0.02);
  EXPECT_NEAR(noise[kHead], 0.02, 1e-12);
  EXPECT_NEAR(noise[kNeck], 0.08, 1e-12);
  EXPECT_DOUBLE_EQ(noise[kTorso], kFilledJointNoise);
}
