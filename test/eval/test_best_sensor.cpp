#include <gtest/gtest.h>

#include <stdexcept>

#include "skeleton_fusion/eval/best_sensor.h"
#include "test_skeletons.h"

using namespace skeleton_fusion;
using core::Skeleton;
using eval::bestSensor;
using eval::bestSensorSkeleton;

using eval::test::tPose;
using eval::test::shifted;

TEST(BestSensor, PicksTheSensorNearestTheTruthAndSkipsMissingOnes) {
  const Skeleton truth = tPose();
  const std::vector<std::optional<Skeleton>> sensors = {
      shifted(truth, {0.10, 0.0, 0.0}), std::nullopt, shifted(truth, {0.0, 0.03, 0.0}),
      Skeleton(),  // present but tracking nothing: no joint in common, not a candidate
      core::mirrored(truth)};
  const auto best = bestSensor(sensors, truth);
  ASSERT_TRUE(best);
  EXPECT_EQ(best->sensor, 2);
  EXPECT_NEAR(best->mean_distance, 0.03, 1e-12);
  EXPECT_NEAR(best->skeleton.positions[core::kLeftHand].y(), 0.03, 1e-12);

  const auto skeleton = bestSensorSkeleton(sensors, truth);
  ASSERT_TRUE(skeleton);
  EXPECT_NEAR(skeleton->positions[core::kHead].y(), 0.03, 1e-12);
}

TEST(BestSensor, WholeSkeletonIsTakenNotJointByJoint) {
  // Sensor 0 has the better hands, sensor 1 the better body on average: sensor 1 wins and its
  // hands come with it.
  const Skeleton truth = tPose();
  Skeleton good_hands = shifted(truth, {0.0, 0.08, 0.0});
  good_hands.positions[core::kLeftHand] = truth.positions[core::kLeftHand];
  good_hands.positions[core::kRightHand] = truth.positions[core::kRightHand];
  Skeleton bad_hands = shifted(truth, {0.0, 0.02, 0.0});
  bad_hands.positions[core::kLeftHand].y() = 0.3;
  bad_hands.positions[core::kRightHand].y() = 0.3;
  const auto best = bestSensor({good_hands, bad_hands}, truth);
  ASSERT_TRUE(best);
  EXPECT_EQ(best->sensor, 1);
  EXPECT_NEAR(best->mean_distance, (13 * 0.02 + 2 * 0.3) / 15.0, 1e-12);
  EXPECT_NEAR(best->skeleton.positions[core::kLeftHand].y(), 0.3, 1e-12);
}

TEST(BestSensor, NoCandidateGivesNothingAndTiesGoToTheLowerIndex) {
  const Skeleton truth = tPose();
  EXPECT_FALSE(bestSensor({std::nullopt, std::nullopt}, truth));
  EXPECT_FALSE(bestSensor({Skeleton()}, truth));
  EXPECT_FALSE(bestSensorSkeleton({truth}, Skeleton()));  // truth tracks nothing

  const Skeleton offset = shifted(truth, {0.05, 0.0, 0.0});
  const auto best = bestSensor({std::nullopt, offset, shifted(truth, {-0.05, 0.0, 0.0})}, truth);
  ASSERT_TRUE(best);
  EXPECT_EQ(best->sensor, 1);
}

TEST(BestSensor, NoSensorsIsAProgrammingError) {
  EXPECT_THROW(bestSensor({}, tPose()), std::invalid_argument);
}
