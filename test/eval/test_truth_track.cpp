#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "skeleton_fusion/eval/truth_track.h"

using namespace skeleton_fusion;
using core::Skeleton;
using eval::TruthAppend;
using eval::TruthTrack;

namespace {
// Every joint at `position`, fully confident.
Skeleton uniform(const Eigen::Vector3d& position) {
  Skeleton skeleton;
  skeleton.positions.fill(position);
  skeleton.confidences.fill(1.0);
  return skeleton;
}
}  // namespace

TEST(TruthTrack, MidwayIsTheAverageOfTheTwoSamples) {
  TruthTrack track(0.1);
  EXPECT_EQ(track.append(1.00, uniform({0.0, 1.0, 2.0})), TruthAppend::kAppended);
  EXPECT_EQ(track.append(1.01, uniform({0.2, 1.0, 1.0})), TruthAppend::kAppended);
  const auto midway = track.at(1.005);
  ASSERT_TRUE(midway.has_value());
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    EXPECT_TRUE(midway->isValid(joint));
    EXPECT_NEAR(midway->positions[joint].x(), 0.1, 1e-12);
    EXPECT_NEAR(midway->positions[joint].y(), 1.0, 1e-12);
    EXPECT_NEAR(midway->positions[joint].z(), 1.5, 1e-12);
  }
  const auto quarter = track.at(1.0025);
  ASSERT_TRUE(quarter.has_value());
  EXPECT_NEAR(quarter->positions[core::kHead].x(), 0.05, 1e-12);
}

TEST(TruthTrack, ExactStampGivesTheSampleAndEndsAreInside) {
  TruthTrack track;
  track.append(0.0, uniform({1, 0, 0}));
  track.append(0.05, uniform({2, 0, 0}));
  track.append(0.10, uniform({3, 0, 0}));
  ASSERT_TRUE(track.at(0.0));
  EXPECT_DOUBLE_EQ(track.at(0.0)->positions[0].x(), 1.0);
  EXPECT_DOUBLE_EQ(track.at(0.05)->positions[0].x(), 2.0);
  ASSERT_TRUE(track.at(0.10));
  EXPECT_DOUBLE_EQ(track.at(0.10)->positions[0].x(), 3.0);
  EXPECT_FALSE(track.at(-0.001));
  EXPECT_FALSE(track.at(0.1001));
  EXPECT_FALSE(track.at(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_DOUBLE_EQ(track.startTime(), 0.0);
  EXPECT_DOUBLE_EQ(track.endTime(), 0.10);
}

TEST(TruthTrack, GapBeyondMaxGapGivesNothing) {
  TruthTrack track(0.1);
  track.append(0.0, uniform({0, 0, 0}));
  track.append(0.05, uniform({0, 0, 0}));
  track.append(0.20, uniform({1, 0, 0}));  // 0.15 s hole
  track.append(0.25, uniform({1, 0, 0}));
  EXPECT_TRUE(track.at(0.03));
  EXPECT_FALSE(track.at(0.10));
  EXPECT_FALSE(track.at(0.19));
  EXPECT_TRUE(track.at(0.20));  // a sample itself
  EXPECT_TRUE(track.at(0.22));
}

TEST(TruthTrack, JointValidOnlyWhenValidInBothSamples) {
  TruthTrack track;
  Skeleton first = uniform({0, 0, 0});
  Skeleton second = uniform({1, 0, 0});
  first.confidences[core::kLeftHand] = 0.0;
  second.positions[core::kRightFoot].x() = std::numeric_limits<double>::quiet_NaN();
  second.confidences[core::kHead] = 0.5;
  track.append(0.0, first);
  track.append(0.02, second);
  const auto between = track.at(0.01);
  ASSERT_TRUE(between);
  EXPECT_FALSE(between->isValid(core::kLeftHand));
  EXPECT_FALSE(between->isValid(core::kRightFoot));
  EXPECT_TRUE(between->isValid(core::kHead));
  EXPECT_NEAR(between->confidences[core::kHead], 0.75, 1e-12);
  EXPECT_EQ(between->validJointCount(), core::kJointCount - 2);
}

TEST(TruthTrack, StampGoingBackwardsResetsTheTrack) {
  TruthTrack track;
  track.append(5.0, uniform({0, 0, 0}));
  track.append(5.01, uniform({1, 0, 0}));
  EXPECT_EQ(track.append(5.01, uniform({2, 0, 0})), TruthAppend::kReplacedLast);
  EXPECT_DOUBLE_EQ(track.at(5.01)->positions[0].x(), 2.0);
  EXPECT_EQ(track.append(std::numeric_limits<double>::infinity(), uniform({0, 0, 0})),
            TruthAppend::kIgnored);
  EXPECT_EQ(track.size(), 2u);

  EXPECT_EQ(track.append(1.0, uniform({7, 0, 0})), TruthAppend::kReset);
  EXPECT_EQ(track.resets(), 1);
  EXPECT_EQ(track.size(), 1u);
  EXPECT_FALSE(track.at(5.005));
  EXPECT_DOUBLE_EQ(track.at(1.0)->positions[0].x(), 7.0);
}

TEST(TruthTrack, BinarySearchFindsTheRightPairOnALongTrack) {
  // x = stamp on a 100 Hz track: interpolation of a linear motion is exact everywhere.
  TruthTrack track;
  for (int sample = 0; sample <= 10000; ++sample) {
    const double stamp = sample * 0.01;
    track.append(stamp, uniform({stamp, 0, 0}));
  }
  for (double stamp : {0.0, 0.004, 12.345, 50.0001, 99.999, 100.0}) {
    const auto truth = track.at(stamp);
    ASSERT_TRUE(truth) << stamp;
    EXPECT_NEAR(truth->positions[core::kTorso].x(), stamp, 1e-9) << stamp;
  }
}

TEST(TruthTrack, NonPositiveMaxGapIsAProgrammingError) {
  EXPECT_THROW(TruthTrack(0.0), std::invalid_argument);
  EXPECT_THROW(TruthTrack(-1.0), std::invalid_argument);
  TruthTrack empty;
  EXPECT_FALSE(empty.at(0.0));
  EXPECT_TRUE(std::isnan(empty.startTime()));
}
