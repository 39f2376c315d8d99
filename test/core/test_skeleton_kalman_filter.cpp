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

// mirror(): the filter was following a swapped labelling. Each left joint's filter (state,
// covariance) becomes its right twin's and back, head, neck and torso stay, the estimate and
// the prediction are mirrored, and the next step takes the swapped labelling's measurements.
TEST(SkeletonKalmanFilter, MirrorSwapsTheLeftAndRightJointsStatesAndCovariances) {
  // Joint j at (0.5 j, 0.2, 1) (twins 1.5 m apart), moving at 0.2 m/s along y; the left
  // joints get a second sensor in the second step, so their covariances differ from their twins'.
  auto at = [](int joint, double t) {
    return Eigen::Vector3d(0.5 * joint, 0.2 + 0.2 * t, 1.0);
  };
  const bool left[kJointCount] = {false, false, false, true, true, true, false, false, false,
                                  true, true, true, false, false, false};
  Skeleton first, second, second_left_only;
  second_left_only.confidences.fill(0.0);
  for (int joint = 0; joint < kJointCount; ++joint) {
    first.positions[joint] = at(joint, 0.0);
    first.confidences[joint] = 1.0;
    second.positions[joint] = at(joint, 0.05);
    second.confidences[joint] = 1.0;
    if (left[joint]) {
      second_left_only.positions[joint] = at(joint, 0.05) + Eigen::Vector3d(0.0, 0.0, 0.01);
      second_left_only.confidences[joint] = 1.0;
    }
  }
  SkeletonKalmanFilter filter(1);
  filter.step(0.0, {first});
  filter.step(0.05, {second, second_left_only});

  // By hand, the left hand's filter: starts at the first measurement (zero velocity), predicts
  // 0.05 s, takes the first sensor's measurement (0.01 m from the prediction), then the second
  // sensor's (0.01 m farther off in z: the larger innovation comes second).
  JointKalmanFilter left_hand(1);
  left_hand.initialize(at(kLeftHand, 0.0));
  left_hand.predict(0.05);
  ASSERT_TRUE(left_hand.update(at(kLeftHand, 0.05)));
  ASSERT_TRUE(left_hand.update(at(kLeftHand, 0.05) + Eigen::Vector3d(0.0, 0.0, 0.01)));
  JointKalmanFilter right_hand(1);
  right_hand.initialize(at(kRightHand, 0.0));
  right_hand.predict(0.05);
  ASSERT_TRUE(right_hand.update(at(kRightHand, 0.05)));
  ASSERT_LT((filter.jointFilter(kLeftHand).state() - left_hand.state()).norm(), 1e-12);
  ASSERT_LT((filter.jointFilter(kRightHand).state() - right_hand.state()).norm(), 1e-12);
  // Two updates against one: the twins' covariances differ, so a swap is visible.
  ASSERT_LT(left_hand.covariance()(0, 0), right_hand.covariance()(0, 0) - 1e-6);
  EXPECT_EQ(filter.acceptedLastStep()[kLeftHand], 2);
  EXPECT_EQ(filter.acceptedLastStep()[kRightHand], 1);

  std::array<JointKalmanFilter, kJointCount> before;
  for (int joint = 0; joint < kJointCount; ++joint) before[joint] = filter.jointFilter(joint);
  const Skeleton estimate = filter.estimate();
  const Skeleton prediction = filter.prediction();
  filter.mirror();

  EXPECT_EQ(mirroredJoint(kLeftHand), kRightHand);
  EXPECT_EQ(mirroredJoint(kHead), kHead);
  // The right hand now has the left hand's hand-computed state and covariance, and back.
  EXPECT_LT((filter.jointFilter(kRightHand).state() - left_hand.state()).norm(), 1e-12);
  EXPECT_LT((filter.jointFilter(kRightHand).covariance() - left_hand.covariance()).norm(), 1e-12);
  EXPECT_LT((filter.jointFilter(kLeftHand).state() - right_hand.state()).norm(), 1e-12);
  EXPECT_LT((filter.jointFilter(kLeftHand).covariance() - right_hand.covariance()).norm(), 1e-12);
  for (int joint = 0; joint < kJointCount; ++joint) {
    const int twin = mirroredJoint(joint);
    EXPECT_EQ(filter.jointFilter(twin).state(), before[joint].state()) << jointName(joint);
    EXPECT_EQ(filter.jointFilter(twin).covariance(), before[joint].covariance()) << jointName(joint);
    EXPECT_EQ(filter.estimate().positions[twin], estimate.positions[joint]) << jointName(joint);
    EXPECT_EQ(filter.estimate().confidences[twin], estimate.confidences[joint]) << jointName(joint);
    EXPECT_EQ(filter.prediction().positions[twin], prediction.positions[joint]) << jointName(joint);
    // What was accepted for a joint follows its filter.
    EXPECT_EQ(filter.acceptedLastStep()[twin], left[joint] ? 2 : 1) << jointName(joint);
  }
  EXPECT_EQ(filter.estimate().positions[kRightHand], Eigen::Vector3d(left_hand.position()));

  // The next step in the swapped labelling (the left hand's measurement labelled right, 1.5 m
  // from the old right hand) is accepted for every joint; unmirrored, the hands' are rejected.
  Skeleton third = mirrored(second);
  for (Eigen::Vector3d& position : third.positions) position += Eigen::Vector3d(0.0, 0.01, 0.0);
  SkeletonKalmanFilter unmirrored(1);
  unmirrored.step(0.0, {first});
  unmirrored.step(0.05, {second, second_left_only});
  filter.step(0.05, {third});
  unmirrored.step(0.05, {third});
  for (int joint = 0; joint < kJointCount; ++joint) {
    EXPECT_EQ(filter.acceptedLastStep()[joint], 1) << jointName(joint);
  }
  EXPECT_EQ(unmirrored.acceptedLastStep()[kRightHand], 0);
  EXPECT_EQ(unmirrored.acceptedLastStep()[kLeftHand], 0);
}
