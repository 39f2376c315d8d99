#include <gtest/gtest.h>

#include "skeleton_fusion/core/skeleton_kalman_filter.h"
#include "synthetic_scene.h"

using namespace skeleton_fusion::core;

namespace {
Skeleton uniformSkeleton(const Eigen::Vector3d& position, double confidence = 1.0) {
  Skeleton skeleton;
  skeleton.positions.fill(position);
  skeleton.confidences.fill(confidence);
  return skeleton;
}
}  // namespace

TEST(SkeletonKalmanFilter, StartsAtTheMedianOfTheSensors) {
  SkeletonKalmanFilter filter(1);
  filter.step(0.0, {uniformSkeleton({0, 0, 0}), uniformSkeleton({1, 5, 0}), uniformSkeleton({0.2, 1, 3})});
  EXPECT_NEAR((filter.estimate().positions[kHead] - Eigen::Vector3d(0.2, 1, 0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(filter.acceptedLastStep()[kHead], 3);
}

TEST(SkeletonKalmanFilter, TakesSmallestInnovationFirstAndRejectsOutliers) {
  SkeletonKalmanFilter filter(1);
  filter.step(0.0, {uniformSkeleton({0, 0, 0})});
  // Far measurement listed first, near second: the near one is taken first, the far one is
  // then judged against the posterior and rejected.
  filter.step(0.05, {uniformSkeleton({1.0, 0, 0}), uniformSkeleton({0.1, 0, 0})});
  JointKalmanFilter reference(1);
  reference.initialize(Eigen::Vector3d::Zero());
  reference.predict(0.05);
  ASSERT_TRUE(reference.update(Eigen::Vector3d(0.1, 0, 0)));
  ASSERT_FALSE(reference.update(Eigen::Vector3d(1.0, 0, 0)));
  EXPECT_NEAR((filter.estimate().positions[kTorso] - reference.position()).norm(), 0.0, 1e-12);
  EXPECT_EQ(filter.acceptedLastStep()[kTorso], 1);
  EXPECT_EQ(filter.gateCounts().rejected, kJointCount);
  EXPECT_EQ(filter.gateCounts().accepted, kJointCount);
}

TEST(SkeletonKalmanFilter, EachAcceptedPosteriorIsThePriorOfTheNext) {
  SkeletonKalmanFilter filter(1);
  filter.step(0.0, {uniformSkeleton({0, 0, 0})});
  filter.step(0.05, {uniformSkeleton({0.12, 0, 0}), uniformSkeleton({0.05, 0, 0})});
  JointKalmanFilter reference(1);
  reference.initialize(Eigen::Vector3d::Zero());
  reference.predict(0.05);
  ASSERT_TRUE(reference.update(Eigen::Vector3d(0.05, 0, 0)));
  ASSERT_TRUE(reference.update(Eigen::Vector3d(0.12, 0, 0)));
  EXPECT_NEAR((filter.estimate().positions[kLeftFoot] - reference.position()).norm(), 0.0, 1e-12);
  EXPECT_EQ(filter.acceptedLastStep()[kLeftFoot], 2);
}

TEST(SkeletonKalmanFilter, WithoutMeasurementsTheEstimateIsThePrediction) {
  SkeletonKalmanFilter filter(1);
  filter.step(0.0, {uniformSkeleton({0, 0, 0}, 0.8)});
  filter.step(0.05, {uniformSkeleton({0.1, 0, 0}, 0.8)});
  const Eigen::Vector3d ahead = filter.predictAhead(0.05).positions[kHead];
  filter.step(0.05, {});
  EXPECT_NEAR((filter.estimate().positions[kHead] - ahead).norm(), 0.0, 1e-12);
  EXPECT_NEAR((filter.prediction().positions[kHead] - ahead).norm(), 0.0, 1e-12);
  EXPECT_NEAR(filter.estimate().confidences[kHead], 0.8 * SkeletonKalmanFilter::kConfidenceDecay, 1e-12);
  // The gate widens while nothing is accepted: a jump of 0.8 m (r^2 / S = 0.64 / 0.1 > 4)
  // rejected at first passes later.
  SkeletonKalmanFilter lost(1);
  lost.step(0.0, {uniformSkeleton({0, 0, 0})});
  lost.step(0.05, {uniformSkeleton({0.8, 0, 0})});
  EXPECT_EQ(lost.acceptedLastStep()[kHead], 0);
  int steps = 1;
  while (lost.acceptedLastStep()[kHead] == 0 && steps < 20) {
    lost.step(0.05, {uniformSkeleton({0.8, 0, 0})});
    ++steps;
  }
  EXPECT_EQ(lost.acceptedLastStep()[kHead], 1);
  EXPECT_GT(steps, 1);
}

TEST(SkeletonKalmanFilter, MeasurementNoiseGrowsWithDepthSquaredAndForInferredJoints) {
  // A camera 4 m out on the +x axis, looking at the centre: joints 2 to 5 m deep.
  const PinholeCamera camera = ringOfCameras(1, 4.0, 160, 120)[0];
  Skeleton skeleton = walkingSkeleton(0.0);
  skeleton.confidences[kLeftHand] = 0.5;
  const JointNoise noise = measurementNoise(skeleton, camera, 0.07, 2.0, 10.0);
  for (int joint = 0; joint < kJointCount; ++joint) {
    const double depth = camera.toCamera(skeleton.positions[joint]).z();
    const double expected = 0.07 * (depth / 2.0) * (depth / 2.0) * (joint == kLeftHand ? 10.0 : 1.0);
    EXPECT_NEAR(noise[joint], expected, 1e-12) << jointName(joint);
  }
  const JointNoise flat = measurementNoise(skeleton, camera, 0.07, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(flat[kLeftHand], 0.07);
}

TEST(SkeletonKalmanFilter, AMeasurementTenTimesNoisierPullsAHundredTimesLess) {
  SkeletonKalmanFilter filter(1);
  Skeleton start = walkingSkeleton(0.0);
  filter.step(0.0, {start});
  Skeleton near = start, far = start;
  for (auto& position : far.positions) position += Eigen::Vector3d(0.0, 0.0, 0.1);
  JointNoise tracked, inferred;
  tracked.fill(0.07);
  inferred.fill(0.7);
  SkeletonKalmanFilter weighted = filter, unweighted = filter;
  const std::vector<JointNoise> noises = {tracked, inferred};
  weighted.step(0.05, {near, far}, &noises);
  unweighted.step(0.05, {near, far});
  const double weighted_pull = (weighted.estimate().positions[kHead] - start.positions[kHead]).z();
  const double unweighted_pull = (unweighted.estimate().positions[kHead] - start.positions[kHead]).z();
  EXPECT_GT(unweighted_pull, 0.03);  // two measurements alike: about half way
  EXPECT_LT(weighted_pull, 0.002);   // gains in the ratio of the variances, 1/100
}
