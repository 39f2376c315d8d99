#include <gtest/gtest.h>

#include <cmath>

#include "skeleton_fusion/eval/truth_free_figures.h"
#include "test_skeletons.h"

namespace eval = skeleton_fusion::eval;
namespace core = skeleton_fusion::core;

namespace {

constexpr double kFrame = 1.0 / 30.0;  // s
constexpr double kSyncWindow = 1.0 / 60.0;
constexpr double kMaxGap = 0.1;

eval::StreamFrame frameOf(double stamp, const core::Skeleton& skeleton, int id = 1) {
  return eval::StreamFrame{stamp, {{id, skeleton}}};
}

// The bones of the T-pose (test_skeletons.h), by hand: head-neck 0.2, neck-shoulders
// hypot(0.2, 0.05), upper arms and forearms 0.25, ... Only the forearm is checked here.
size_t boneIndex(int from, int to) {
  const auto& bones = core::skeletonBones();
  for (size_t bone = 0; bone < bones.size(); ++bone) {
    if ((bones[bone][0] == from && bones[bone][1] == to) ||
        (bones[bone][0] == to && bones[bone][1] == from)) {
      return bone;
    }
  }
  throw std::runtime_error("no such bone");
}

}  // namespace

TEST(TruthFreeFigures, ARigidlyMovingSkeletonHasBonesOfConstantLength) {
  std::vector<eval::StreamFrame> stream;
  for (int frame = 0; frame < 60; ++frame) {
    Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
    move.linear() = Eigen::AngleAxisd(0.05 * frame, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    move.translation() = Eigen::Vector3d(0.02 * frame, std::sin(0.1 * frame), 0.0);
    stream.push_back(frameOf(frame * kFrame, core::transformed(eval::test::tPose(), move)));
  }
  const eval::TruthFreeFigures figures = eval::truthFreeFigures(stream, {}, kSyncWindow, kMaxGap);
  EXPECT_EQ(figures.frames, 60);
  EXPECT_EQ(figures.skeleton_frames, 60);
  EXPECT_NEAR(figures.steadiness.mean_bone_std, 0.0, 1e-12);
  for (size_t bone = 0; bone < core::skeletonBones().size(); ++bone) {
    EXPECT_NEAR(figures.steadiness.bone_std[bone], 0.0, 1e-12) << bone;
    EXPECT_EQ(figures.steadiness.bone_count[bone], 60);
  }
  const size_t forearm = boneIndex(core::kLeftElbow, core::kLeftHand);
  EXPECT_NEAR(figures.steadiness.bone_mean[forearm], 0.25, 1e-12);
  EXPECT_TRUE(figures.to_sensors.empty());

  // A forearm alternating 0.25 and 0.35 m: mean 0.30, std 0.05 (population form).
  for (size_t frame = 0; frame < stream.size(); frame += 2) {
    stream[frame].skeletons[0].skeleton.positions[core::kLeftHand] +=
        0.1 * (stream[frame].skeletons[0].skeleton.positions[core::kLeftHand] -
               stream[frame].skeletons[0].skeleton.positions[core::kLeftElbow]) / 0.25;
  }
  const eval::TruthFreeFigures stretched = eval::truthFreeFigures(stream, {}, kSyncWindow, kMaxGap);
  EXPECT_NEAR(stretched.steadiness.bone_mean[forearm], 0.30, 1e-12);
  EXPECT_NEAR(stretched.steadiness.bone_std[forearm], 0.05, 1e-12);
  EXPECT_NEAR(stretched.steadiness.mean_bone_std, 0.05 / 14.0, 1e-12);  // one bone of 14
}

TEST(TruthFreeFigures, JitterOfASinusoidIsItsSecondDifferenceByHand) {
  // Every joint at T-pose + A sin(k pi / 2) along x, frame k at 30 Hz: positions 0, A, 0, -A,
  // 0, ... The second difference |p(k+1) - 2 p(k) + p(k-1)| is 2A at odd k and 0 at even k;
  // over k = 1..7 (9 frames) four of seven triples give 2A / dt^2 = 2 * 0.01 * 900 = 18 m/s^2
  // (20 mm per frame^2): mean 72 / 7 m/s^2.
  const double amplitude = 0.01;
  std::vector<eval::StreamFrame> stream;
  for (int k = 0; k < 9; ++k) {
    const double x = amplitude * std::sin(k * M_PI / 2.0);
    stream.push_back(frameOf(k * kFrame, eval::test::shifted(eval::test::tPose(), {x, 0.0, 0.0})));
  }
  const eval::TruthFreeFigures figures = eval::truthFreeFigures(stream, {}, kSyncWindow, kMaxGap);
  EXPECT_NEAR(figures.steadiness.jitter, 72.0 / 7.0, 1e-9);
  EXPECT_EQ(figures.steadiness.jitter_samples, 7 * core::kJointCount);
  EXPECT_NEAR(figures.steadiness.joint_jitter[core::kHead], 72.0 / 7.0, 1e-9);
  EXPECT_NEAR(figures.steadiness.mean_bone_std, 0.0, 1e-12);

  // The frame at k = 4 without the person: the chains 0..3 and 5..8 each have two triples
  // (centres 1, 2 and 6, 7: 18, 0, 0, 18 m/s^2), none across the gap: mean 9.
  stream[4].skeletons.clear();
  const eval::TruthFreeFigures broken = eval::truthFreeFigures(stream, {}, kSyncWindow, kMaxGap);
  EXPECT_NEAR(broken.steadiness.jitter, 9.0, 1e-9);
  EXPECT_EQ(broken.skeleton_frames, 8);
}

TEST(TruthFreeFigures, TheMedianDistanceToEachSensorIsOverTheFramesItSawWithinTheWindow) {
  std::vector<eval::StreamFrame> fused, near_sensor, far_sensor;
  for (int k = 0; k < 10; ++k) {
    const double stamp = k * kFrame;
    fused.push_back(frameOf(stamp, eval::test::tPose(), 7));
    // 5 ms later, 30 mm off; and a second user of the sensor far away, who is not the nearest.
    eval::StreamFrame seen = frameOf(stamp + 0.005, eval::test::shifted(eval::test::tPose(), {0.03, 0, 0}));
    seen.skeletons.push_back({2, eval::test::shifted(eval::test::tPose(), {3.0, 0, 0})});
    near_sensor.push_back(seen);
    // Off by 10, 20, ..., 100 mm, but the last three 20 ms late: beyond the 1/60 s window.
    far_sensor.push_back(frameOf(stamp + (k >= 7 ? 0.02 : 0.0),
                                 eval::test::shifted(eval::test::tPose(), {0, 0, 0.01 * (k + 1)})));
  }
  const eval::TruthFreeFigures figures = eval::truthFreeFigures(
      fused, {{"xtion1", &near_sensor}, {"xtion2", &far_sensor}}, kSyncWindow, kMaxGap);
  ASSERT_EQ(figures.to_sensors.size(), 2u);
  EXPECT_EQ(figures.to_sensors[0].sensor, "xtion1");
  EXPECT_EQ(figures.to_sensors[0].count, 10);
  EXPECT_NEAR(figures.to_sensors[0].median, 0.03, 1e-12);
  EXPECT_EQ(figures.to_sensors[1].sensor, "xtion2");
  // Fused frames 0..6 meet their own sensor frame (10..70 mm). Fused 7 (233 ms) has the
  // sensor's 6 (200 ms) and 7 (253 ms) 33 and 20 ms away: none. Fused 8 (267 ms) meets sensor
  // 7 (253 ms, 13 ms): 80 mm; fused 9 (300 ms) sensor 8 (287 ms): 90 mm. Median of 10..90: 50.
  EXPECT_EQ(figures.to_sensors[1].count, 9);
  EXPECT_NEAR(figures.to_sensors[1].median, 0.05, 1e-12);
}

TEST(TruthFreeFigures, ABadWindowIsRefused) {
  EXPECT_THROW(eval::truthFreeFigures({}, {}, 0.0, kMaxGap), std::invalid_argument);
  EXPECT_THROW(eval::truthFreeFigures({}, {}, kSyncWindow, -1.0), std::invalid_argument);
  const eval::TruthFreeFigures nothing = eval::truthFreeFigures({}, {}, kSyncWindow, kMaxGap);
  EXPECT_EQ(nothing.frames, 0);
  EXPECT_TRUE(std::isnan(nothing.steadiness.jitter));
}
