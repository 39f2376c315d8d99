// The association's label-invariant points and its per-sensor matching.
#include <gtest/gtest.h>

#include <cmath>

#include "skeleton_fusion/core/person_association.h"
#include "skeleton_fusion/core/track_starter.h"
#include "synthetic_scene.h"

using namespace skeleton_fusion::core;

TEST(PersonAssociation, AnchorsDoNotChangeWhenLeftAndRightSwap) {
  const Skeleton person = walkingSkeleton(0.7);
  const BodyAnchors anchors = bodyAnchors(person), swapped = bodyAnchors(mirrored(person));
  for (int i = 0; i < BodyAnchors::kCount; ++i) {
    ASSERT_TRUE(anchors.valid[i]);
    EXPECT_NEAR((anchors.points[i] - swapped.points[i]).norm(), 0.0, 1e-12);
  }
  EXPECT_NEAR(anchorDistance(anchors, swapped), 0.0, 1e-12);
  // The hip centre is the mean of the hips.
  EXPECT_NEAR((anchors.points[4] - 0.5 * (person.positions[kLeftHip] + person.positions[kRightHip])).norm(),
              0.0, 1e-12);
}

TEST(PersonAssociation, DistanceIsTheMeanOverSharedPoints) {
  const Skeleton person = walkingSkeleton(0.0);
  Skeleton moved = shifted(person, {0.3, 0.4, 0.0});  // 0.5 m at every point
  EXPECT_NEAR(anchorDistance(bodyAnchors(person), bodyAnchors(moved)), 0.5, 1e-12);
  moved.confidences[kHead] = 0.0;  // one point fewer, the same mean
  moved.positions[kHead] += Eigen::Vector3d(9, 9, 9);
  EXPECT_NEAR(anchorDistance(bodyAnchors(person), bodyAnchors(moved)), 0.5, 1e-12);
  Skeleton nothing;
  EXPECT_TRUE(std::isinf(anchorDistance(bodyAnchors(person), bodyAnchors(nothing))));
}

TEST(PersonAssociation, EachSkeletonGoesToItsNearestFreeTrackWithinTheGate) {
  const Skeleton a = walkingSkeleton(0.0);
  const std::vector<BodyAnchors> tracks = {bodyAnchors(a), bodyAnchors(shifted(a, {1.0, 0, 0}))};
  // Skeletons: the second track's person mirrored, then the first's 0.1 m off, then a stranger.
  const std::vector<BodyAnchors> skeletons = {bodyAnchors(mirrored(shifted(a, {1.0, 0, 0}))),
                                              bodyAnchors(shifted(a, {0.1, 0, 0})),
                                              bodyAnchors(shifted(a, {0, 3.0, 0}))};
  EXPECT_EQ(associateSkeletons(tracks, skeletons, 0.4), (std::vector<int>{1, 0, -1}));
  // Two skeletons near one track: only the nearer takes it.
  const std::vector<BodyAnchors> two = {bodyAnchors(shifted(a, {0.2, 0, 0})), bodyAnchors(shifted(a, {0.05, 0, 0}))};
  EXPECT_EQ(associateSkeletons({tracks[0]}, two, 0.4), (std::vector<int>{-1, 0}));
}

TEST(TrackStarter, StartsACandidateOnlyWhenEnoughSensorsAgreeForStartFrames) {
  TrackingParams params;
  params.start_frames = 3;
  TrackStarter starter(params);
  const Skeleton a = walkingSkeleton(0.0);
  auto two_sensors = [&](double spread) {
    return std::vector<UnclaimedSkeleton>{{0, 0, bodyAnchors(a)}, {1, 0, bodyAnchors(shifted(a, {spread, 0, 0}))}};
  };
  auto need_two = [](const Eigen::Vector3d&) { return 2; };
  EXPECT_TRUE(starter.update(two_sensors(0.1), need_two).empty());
  EXPECT_TRUE(starter.update(two_sensors(0.1), need_two).empty());
  // Third frame in a row: it starts, with both sensors' skeletons.
  const auto started = starter.update(two_sensors(0.1), need_two);
  ASSERT_EQ(started.size(), 1u);
  EXPECT_EQ(started[0].size(), 2u);
  // Sensors that disagree by more than the gate are two lone skeletons: nothing starts.
  for (int f = 0; f < 5; ++f) EXPECT_TRUE(starter.update(two_sensors(1.0), need_two).empty());
  // Two skeletons of one sensor never make one candidate.
  const std::vector<UnclaimedSkeleton> one_sensor = {{0, 0, bodyAnchors(a)}, {0, 1, bodyAnchors(a)}};
  for (int f = 0; f < 5; ++f) EXPECT_TRUE(starter.update(one_sensor, need_two).empty());
  // A frame without agreement breaks the run.
  EXPECT_TRUE(starter.update(two_sensors(0.1), need_two).empty());
  EXPECT_TRUE(starter.update(two_sensors(0.1), need_two).empty());
  EXPECT_TRUE(starter.update({}, need_two).empty());
  EXPECT_TRUE(starter.update(two_sensors(0.1), need_two).empty());
  EXPECT_EQ(starter.candidateCount(), 1u);
}
