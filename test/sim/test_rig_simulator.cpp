#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "synthetic_scene.h"
#include "skeleton_fusion/sim/rig_simulator.h"

using namespace skeleton_fusion;
using namespace skeleton_fusion::sim;

namespace {
Motion walking(double duration) {
  Motion motion;
  motion.name = "walk";
  motion.frame_period = 1.0 / 60.0;
  for (double t = 0.0; t <= duration + 1e-9; t += motion.frame_period) {
    motion.frames.push_back(core::walkingSkeleton(t));
  }
  return motion;
}

RigConfig rig() { return loadRigConfig(SKELETON_FUSION_SOURCE_DIR "/config/rig_3_xtion.yaml"); }

// Someone standing still at (x, y) for `duration`, facing +x.
Motion standingAt(double x, double y, double duration) {
  Motion motion;
  motion.name = "standing";
  motion.frame_period = 1.0 / 30.0;
  const core::Skeleton base = core::walkingSkeleton(0.0);
  const Eigen::Vector3d torso = base.positions[core::kTorso];
  const core::Skeleton pose = core::shifted(base, Eigen::Vector3d(x - torso.x(), y - torso.y(), 0.0));
  for (double t = 0.0; t <= duration + 1e-9; t += motion.frame_period) motion.frames.push_back(pose);
  return motion;
}

PlacedMotion placed(const Motion& motion, double start = 0.0, double stop = 1e9) {
  ScenePerson person;
  person.start = start;
  person.stop = stop;
  return PlacedMotion(person, motion);
}

int pixelsLabelled(const SensorCapture& capture, int label) {
  int count = 0;
  for (uint8_t value : capture.user_map) count += label != 0 && value == label;
  return count;
}

bool tracks(const SensorCapture& capture, int person) {
  for (const NiteOutput& user : capture.users) {
    if (user.person == person) return true;
  }
  return false;
}
}  // namespace

TEST(RigSimulator, CapturesComeInTimeOrderAtEachSensorsRate) {
  RigSimulator simulator(rig(), NiteErrorParams(), walking(2.0));
  SensorCapture capture;
  std::vector<int> counts(3, 0);
  double last_time = -1.0;
  while (simulator.next(&capture)) {
    EXPECT_GE(capture.capture_time, last_time);
    last_time = capture.capture_time;
    ++counts[capture.sensor];
  }
  for (int count : counts) EXPECT_EQ(count, 60);  // 2 s at 30 Hz, phases under one period
  EXPECT_EQ(simulator.captureCount(), 180);
}

TEST(RigSimulator, MasksAreTheVisibleBodyLabelledWithTheUserId) {
  SimulatorOptions options;
  options.depth_images = true;
  RigSimulator simulator(rig(), NiteErrorParams(), walking(0.5), options);
  SensorCapture capture;
  ASSERT_TRUE(simulator.next(&capture));
  ASSERT_EQ(capture.width, 320);
  ASSERT_EQ(capture.users.size(), 1u);
  const int user_id = capture.users[0].user_id;
  int labelled = 0, with_depth = 0, other_labels = 0;
  for (size_t i = 0; i < capture.user_map.size(); ++i) {
    labelled += capture.user_map[i] == user_id;
    other_labels += capture.user_map[i] != 0 && capture.user_map[i] != user_id;
    with_depth += capture.depth.depth[i] > 0.0f;
  }
  // A 1.75 m person 1.5 to 3.5 m away covers thousands of the 76,800 pixels.
  EXPECT_GT(labelled, 2000);
  EXPECT_LT(labelled, 30000);
  EXPECT_EQ(other_labels, 0);
  // Ragged edges flip some pixels, but the mask follows the depth.
  EXPECT_NEAR(labelled, with_depth, 0.25 * with_depth);
}

TEST(RigSimulator, SameSeedSameCapturesOtherSeedOther) {
  auto firstSkeletons = [](unsigned seed) {
    SimulatorOptions options;
    options.seed = seed;
    RigSimulator simulator(rig(), NiteErrorParams(), walking(0.3), options);
    SensorCapture capture;
    std::vector<Eigen::Vector3d> heads;
    std::vector<uint8_t> first_mask;
    while (simulator.next(&capture)) {
      heads.push_back(capture.users.empty() ? Eigen::Vector3d::Constant(-1.0)
                                            : capture.users[0].skeleton.positions[core::kHead]);
      if (first_mask.empty()) first_mask = capture.user_map;
    }
    return std::make_pair(heads, first_mask);
  };
  const auto a = firstSkeletons(5), b = firstSkeletons(5), c = firstSkeletons(6);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first);
}

TEST(RigSimulator, TruthIsInterpolatedBetweenMotionFrames) {
  RigSimulator simulator(rig(), NiteErrorParams(), walking(1.0));
  const Motion& motion = simulator.motion();
  const core::Skeleton middle = simulator.personTruthAt(0, 1.5 * motion.frame_period);
  const Eigen::Vector3d expected =
      0.5 * (motion.frames[1].positions[core::kHead] + motion.frames[2].positions[core::kHead]);
  EXPECT_NEAR((middle.positions[core::kHead] - expected).norm(), 0.0, 1e-12);
}

// --- Several people ----------------------------------------------------------------------------

TEST(RigSimulator, APersonRightBehindAnotherIsHiddenFromThatSensorOnly) {
  // From xtion1 (at +2.5 m on x) person 0 at x = 0.8 m hides person 1 at x = -0.2 m but for a
  // few edges; xtion2 and xtion3 (130 degrees round either way) see them side by side.
  RigSimulator simulator(rig(), NiteErrorParams(), {placed(standingAt(0.8, 0.0, 2.0)),
                                                    placed(standingAt(-0.2, 0.0, 2.0))});
  SensorCapture capture;
  std::vector<int> frames(3, 0), tracked_behind(3, 0), late_tracked_behind(3, 0);
  double most_behind_per_front_xtion1 = 0.0;
  const double lost_fraction = NiteErrorParams().occlusion_lost_fraction;
  while (simulator.next(&capture)) {
    ++frames[capture.sensor];
    ASSERT_EQ(capture.person_labels.size(), 2u);
    EXPECT_NE(capture.person_labels[0], capture.person_labels[1]);
    tracked_behind[capture.sensor] += tracks(capture, 1);
    late_tracked_behind[capture.sensor] += capture.capture_time > 0.5 && tracks(capture, 1);
    EXPECT_TRUE(tracks(capture, 0)) << "sensor " << capture.sensor << " t " << capture.capture_time;
    const int behind = pixelsLabelled(capture, capture.person_labels[1]);
    if (capture.sensor == 0) {
      const int front = pixelsLabelled(capture, capture.person_labels[0]);
      most_behind_per_front_xtion1 = std::max(most_behind_per_front_xtion1, double(behind) / front);
      EXPECT_LT(capture.person_visible_fraction[1], lost_fraction);
    } else {
      EXPECT_GT(behind, 2000);  // a whole body 2-3 m away
      EXPECT_GT(capture.person_visible_fraction[1], 0.9);
    }
  }
  // A few pixels of the one behind show beside the one in front.
  EXPECT_LT(most_behind_per_front_xtion1, 0.05);
  // xtion1 drops them after occlusion_lost_time (0.3 s), the others track them throughout.
  const int lost_after = static_cast<int>(std::ceil(NiteErrorParams().occlusion_lost_time * 30.0)) + 1;
  EXPECT_LE(tracked_behind[0], lost_after);
  EXPECT_EQ(late_tracked_behind[0], 0);
  EXPECT_EQ(tracked_behind[1], frames[1]);
  EXPECT_EQ(tracked_behind[2], frames[2]);
}

TEST(RigSimulator, PeopleEnterAndLeaveTheTruthAndTheUserMaps) {
  const Motion motion = standingAt(0.0, 0.5, 5.0);
  ScenePerson visitor;
  visitor.offset = 1.0;
  visitor.x = 0.0;
  visitor.y = -1.0;  // the motion's (0, 0.5) goes to (0, -0.5)
  visitor.start = 1.0;
  visitor.stop = 3.0;
  RigSimulator simulator(rig(), NiteErrorParams(), {placed(motion), PlacedMotion(visitor, motion)});
  EXPECT_DOUBLE_EQ(simulator.duration(), 5.0);
  EXPECT_EQ(simulator.truthAt(0.5).size(), 1u);
  const std::vector<PersonTruth> both = simulator.truthAt(2.0);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[1].person, 1);
  EXPECT_NEAR(both[1].skeleton.positions[core::kTorso].y(), -0.5, 1e-9);
  EXPECT_NEAR(both[0].skeleton.positions[core::kTorso].y(), 0.5, 1e-9);
  const std::vector<PersonTruth> after = simulator.truthAt(3.5);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0].person, 0);

  const double delay = NiteErrorParams().detection_delay;
  SensorCapture capture;
  int tracked_visitor = 0;
  while (simulator.next(&capture)) {
    const double t = capture.capture_time;
    const bool present = t >= 1.0 && t <= 3.0;
    EXPECT_EQ(capture.person_labels[1] != 0, present) << "t " << t;
    if (!present) {
      EXPECT_EQ(pixelsLabelled(capture, capture.person_labels[1]), 0);
    }
    if (tracks(capture, 1)) {
      ++tracked_visitor;
      EXPECT_GE(t, 1.0 + delay - 1e-9) << "sensor " << capture.sensor;  // not before the delay
      EXPECT_LE(t, 3.0 + 1e-9);
    }
  }
  // Tracked from 1 + delay to 3 s in the sensors that see them: a second at 30 Hz, each.
  EXPECT_GT(tracked_visitor, 2 * 25);
}

TEST(RigSimulator, APlacementTurnsTheMotionAboutZAndMovesIt) {
  ScenePerson person;
  person.x = 1.0;
  person.y = -2.0;
  person.heading = 90.0;
  const Motion motion = walking(1.0);
  const PlacedMotion placed_motion(person, motion);
  const core::Skeleton original = skeletonAt(motion, 0.5), moved = placed_motion.skeletonAt(0.5);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    const Eigen::Vector3d& p = original.positions[joint];
    // 90 degrees counter-clockwise: (x, y) -> (-y, x), then the shift.
    EXPECT_NEAR((moved.positions[joint] - Eigen::Vector3d(-p.y() + 1.0, p.x() - 2.0, p.z())).norm(), 0.0, 1e-12);
  }
}
