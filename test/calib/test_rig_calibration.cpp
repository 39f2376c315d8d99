// The calibration core on synthetic skeletons: a rigid 15-joint body walking a known path,
// seen by sensors at known poses, with seeded noise; the answers are the poses the skeletons
// were made from.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "skeleton_fusion/calib/calibration_progress.h"
#include "skeleton_fusion/calib/rig_calibration.h"
#include "skeleton_fusion/core/pinhole_camera.h"

namespace calib = skeleton_fusion::calib;
namespace core = skeleton_fusion::core;

namespace {

constexpr double kDeg = M_PI / 180.0;

// A person standing upright at (x, y) facing `heading` (rad from +x), arms slightly forward;
// `swing` (m) moves the left hand and right foot forward and the others back (a gait's).
core::Skeleton standingPerson(double x, double y, double heading, double swing = 0.0) {
  const Eigen::Vector3d body[core::kJointCount] = {
      {0, 0, 1.65},       {0, 0, 1.45},       {0, 0, 1.15},       {0, 0.2, 1.42},   {0.08, 0.26, 1.16},
      {0.2, 0.25, 0.95},  {0, -0.2, 1.42},    {0.04, -0.26, 1.16}, {0.1, -0.24, 0.92}, {0, 0.1, 0.95},
      {0.04, 0.1, 0.52},  {0, 0.1, 0.07},     {0, -0.1, 0.95},    {0.04, -0.1, 0.52}, {0, -0.1, 0.07}};
  const Eigen::Isometry3d place = Eigen::Translation3d(x, y, 0.0) * Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ());
  double forward[core::kJointCount] = {};
  forward[core::kLeftHand] = forward[core::kRightFoot] = swing;
  forward[core::kRightHand] = forward[core::kLeftFoot] = -swing;
  forward[core::kLeftElbow] = forward[core::kRightKnee] = swing / 2.0;
  forward[core::kRightElbow] = forward[core::kLeftKnee] = -swing / 2.0;
  core::Skeleton skeleton;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    skeleton.positions[joint] = place * (body[joint] + Eigen::Vector3d(forward[joint], 0, 0));
    skeleton.confidences[joint] = 1.0;
  }
  return skeleton;
}

// Walks counter-clockwise round a circle of radius 1 m about (cx, cy), one lap in 12 s, a
// stride a second.
core::Skeleton walker(double t, double cx = 0.0, double cy = 0.0) {
  const double angle = 2.0 * M_PI * t / 12.0;
  return standingPerson(cx + std::cos(angle), cy + std::sin(angle), angle + M_PI / 2.0,
                        0.25 * std::sin(2.0 * M_PI * t));
}

Eigen::Isometry3d sensorPose(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  return core::PinholeCamera::lookingAt(core::CameraIntrinsics(), position, target).worldToCamera().inverse();
}

// The 3-sensor rig of config/rig_3_xtion.yaml.
std::vector<Eigen::Isometry3d> threeSensors() {
  const Eigen::Vector3d centre(0, 0, 0.9);
  return {sensorPose({2.5, 0, 1.3}, centre), sensorPose({-1.607, 1.915, 1.3}, centre),
          sensorPose({-1.607, -1.915, 1.3}, centre)};
}

struct Recorder {
  double noise = 0.0;         // m, per-axis std of each joint
  double clock_offset = 0.0;  // s, added to this sensor's stamps
  double rate = 30.0;
  double duration = 12.0;
  unsigned seed = 1;
  bool mirror_back_views = false;  // left and right exchanged while the person faces away
  // whether the sensor sees a world skeleton (default: always)
  std::function<bool(const core::Skeleton&)> sees = [](const core::Skeleton&) { return true; };
};

// One sensor's recording of the people `at(t)` gives, in its optical frame.
calib::SensorRecording record(const std::string& name, const Eigen::Isometry3d& pose,
                              const std::function<std::vector<core::Skeleton>(double)>& at, const Recorder& options) {
  calib::SensorRecording recording;
  recording.name = name;
  std::mt19937 random(options.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::Isometry3d world_to_sensor = pose.inverse();
  for (int frame = 0; frame < static_cast<int>(options.duration * options.rate); ++frame) {
    const double t = frame / options.rate;
    calib::Capture capture;
    capture.stamp = 100.0 + t + options.clock_offset;
    const std::vector<core::Skeleton> people = at(t);
    for (size_t p = 0; p < people.size(); ++p) {
      if (!options.sees(people[p])) continue;
      core::Skeleton seen = core::transformed(people[p], world_to_sensor);
      for (auto& position : seen.positions) {
        if (options.noise > 0.0) position += Eigen::Vector3d(noise(random), noise(random), noise(random)) * options.noise;
      }
      if (options.mirror_back_views) {
        // Facing away: the facing direction points away from the sensor.
        const Eigen::Vector3d facing = core::facingDirection(people[p]);
        const Eigen::Vector3d to_sensor = pose.translation() - people[p].positions[core::kTorso];
        if (facing.dot(to_sensor) < 0.0) seen = core::mirrored(seen);
      }
      capture.users.push_back({static_cast<int>(p + 1), seen});
    }
    recording.captures.push_back(capture);
  }
  return recording;
}

std::vector<core::Skeleton> oneWalker(double t) { return {walker(t)}; }

void expectPose(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth, double metres, double degrees,
                const std::string& what) {
  const calib::PoseError error = calib::poseError(estimate, truth);
  EXPECT_LT(error.position, metres) << what;
  EXPECT_LT(error.angle, degrees) << what;
}

std::string errorOf(const std::vector<calib::SensorRecording>& recordings) {
  try {
    calib::calibrateRig(recordings);
  } catch (const calib::CalibrationError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST(CapturePairing, InterpolatesTheOtherSensorAtTheStampPlusTheOffset) {
  calib::SensorRecording a{"a", {}}, b{"b", {}};
  core::Skeleton at0 = standingPerson(0, 0, 0), at1 = standingPerson(0.3, 0, 0);
  a.captures.push_back({10.0, {{1, at0}}});
  b.captures.push_back({10.00, {{7, at0}}});
  b.captures.push_back({10.05, {{7, at1}}});
  // B at 10.0 + 0.02: two fifths of the way from its first capture to its second.
  const auto pairs = calib::pairCaptures(a, b, 0.02, calib::PairingParams());
  ASSERT_EQ(pairs.size(), 1u);
  ASSERT_EQ(pairs[0].b.size(), 1u);
  EXPECT_EQ(pairs[0].b[0].user_id, 7);
  EXPECT_NEAR(pairs[0].b[0].skeleton.positions[core::kTorso].x(), 0.12, 1e-12);
  // Beyond B's captures and the sync window: no pair.
  EXPECT_TRUE(calib::pairCaptures(a, b, 0.2, calib::PairingParams()).empty());
  // Within the window of B's last capture: that capture as it is.
  const auto near_last = calib::pairCaptures(a, b, 0.06, calib::PairingParams());
  ASSERT_EQ(near_last.size(), 1u);
  EXPECT_NEAR(near_last[0].b[0].skeleton.positions[core::kTorso].x(), 0.3, 1e-12);
}

TEST(PairwiseFit, RecoversTheRelativePoseExactlyFromExactSkeletons) {
  const auto poses = threeSensors();
  Recorder options;
  const auto a = record("a", poses[0], oneWalker, options);
  const auto b = record("b", poses[1], oneWalker, options);
  const calib::PairwiseFit fit = calib::fitSensorPair(a, b);
  ASSERT_TRUE(fit.ok) << fit.problem;
  expectPose(fit.b_to_a, poses[0].inverse() * poses[1], 1e-6, 1e-4, "exact");
  EXPECT_NEAR(fit.clock_offset, 0.0, 1e-3);
  EXPECT_EQ(fit.frames, 360);  // 12 s at 30 Hz, every one agreeing
  EXPECT_LT(fit.median, 1e-6);
}

TEST(PairwiseFit, NoiseSwapsASecondPersonAndAClockOffsetAreHandled) {
  const auto poses = threeSensors();
  // A second person stands still 1.2 m from the walker's circle centre for the whole time.
  const auto two_people = [](double t) { return std::vector<core::Skeleton>{walker(t), standingPerson(0.3, -0.2, 1.0)}; };
  Recorder options_a, options_b;
  options_a.noise = 0.01;
  options_b.noise = 0.01;
  options_b.seed = 2;
  options_b.clock_offset = 0.04;  // B's clock 40 ms ahead
  options_b.mirror_back_views = true;
  const auto a = record("a", poses[0], two_people, options_a);
  const auto b = record("b", poses[1], two_people, options_b);
  const calib::PairwiseFit fit = calib::fitSensorPair(a, b);
  ASSERT_TRUE(fit.ok) << fit.problem;
  expectPose(fit.b_to_a, poses[0].inverse() * poses[1], 0.005, 0.3, "noisy");
  EXPECT_NEAR(fit.clock_offset, 0.04, 0.004);
  // Both people in every frame, each matched to themselves.
  EXPECT_GT(fit.frames, 2 * 360 - 20);
  // B mirrored the walker about half the time (facing away) and the static person never.
  EXPECT_GT(fit.mirrored, 100);
  EXPECT_LT(fit.mirrored, 260);
  // 1 cm per axis on each side: a residual of about sqrt(2 * 3) cm.
  EXPECT_GT(fit.median, 0.015);
  EXPECT_LT(fit.median, 0.03);
}

TEST(PairwiseFit, AStaticPersonIsRefusedAsDegenerate) {
  const auto poses = threeSensors();
  const auto still = [](double) { return std::vector<core::Skeleton>{standingPerson(0.1, 0.2, 0.3)}; };
  Recorder options;
  options.noise = 0.005;
  const calib::PairwiseFit fit =
      calib::fitSensorPair(record("a", poses[0], still, options), record("b", poses[1], still, options));
  EXPECT_FALSE(fit.ok);
  EXPECT_NE(fit.problem.find("hardly moved"), std::string::npos) << fit.problem;
  EXPECT_NE(fit.problem.find("a and b"), std::string::npos) << fit.problem;
}

TEST(JointRefinement, PullsAPerturbedPoseBackOntoTheCorrespondences) {
  // Three frames: 0 fixed, 1 and 2 the truth; 2's start is off by 5 cm and 3 degrees.
  const std::vector<Eigen::Isometry3d> truth = {
      Eigen::Isometry3d::Identity(), Eigen::Translation3d(1, 0, 0) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()),
      Eigen::Translation3d(0, 2, 0.5) * Eigen::AngleAxisd(-1.0, Eigen::Vector3d::UnitY())};
  std::vector<calib::RefinementEdge> edges;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (const auto& [a, b] : {std::pair<int, int>{0, 1}, {1, 2}, {0, 2}}) {
    calib::RefinementEdge edge{a, b, {}};
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector3d common(uniform(random), uniform(random), uniform(random));
      edge.correspondences.push_back({truth[a].inverse() * common, truth[b].inverse() * common, 0});
    }
    edges.push_back(edge);
  }
  std::vector<Eigen::Isometry3d> start = truth;
  start[2] = start[2] * Eigen::AngleAxisd(3 * kDeg, Eigen::Vector3d::UnitX());
  start[2].translation() += Eigen::Vector3d(0.05, 0, 0);
  const calib::RefinementResult result = calib::refinePoses(start, 0, edges);
  for (int k = 0; k < 3; ++k) expectPose(result.poses[k], truth[k], 1e-6, 1e-4, "sensor " + std::to_string(k));
  EXPECT_GT(result.rms_before, 0.03);
  EXPECT_LT(result.rms_after, 1e-6);
}

TEST(WorldFrame, PutsTheFloorAtZeroTheOriginAtTheCentreAndXTowardsTheReference) {
  // The people in a frame turned and shifted from the world: the world must come back.
  const Eigen::Isometry3d world_to_common =
      Eigen::Translation3d(0.4, -1.0, 2.0) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  std::vector<core::Skeleton> skeletons;
  for (int frame = 0; frame < 360; ++frame) {
    skeletons.push_back(core::transformed(walker(frame / 30.0, 0.5, -0.25), world_to_common));
  }
  // The reference sensor stands at (3, -0.25, 1.3): straight along +x from the centre.
  const calib::WorldFrame world =
      calib::worldFrameOf(skeletons, world_to_common * Eigen::Vector3d(3.0, -0.25, 1.3));
  const Eigen::Isometry3d expected = Eigen::Translation3d(-0.5, 0.25, 0.0) * world_to_common.inverse();
  expectPose(world.common_to_world, expected, 0.01, 0.1, "world");
  EXPECT_TRUE(world.up_from_floor);
  EXPECT_NE(world.axes.find("floor plane"), std::string::npos) << world.axes;
}

TEST(RigCalibration, ThreeSensorsFromNoisySkeletonsWithinACentimetre) {
  const auto poses = threeSensors();
  std::vector<calib::SensorRecording> recordings;
  for (int k = 0; k < 3; ++k) {
    Recorder options;
    options.noise = 0.01;
    options.seed = 10 + k;
    options.clock_offset = 0.003 * k;
    recordings.push_back(record("s" + std::to_string(k + 1), poses[k], oneWalker, options));
  }
  const calib::CalibrationResult result = calib::calibrateRig(recordings);
  EXPECT_EQ(result.reference, "s1");
  ASSERT_EQ(result.sensors.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    // The walker's circle is centred on the origin and s1 is along +x: the rig's own world.
    expectPose(result.sensors[k].optical_to_world, poses[k], 0.01, 0.3, result.sensors[k].name);
    EXPECT_NEAR(result.sensors[k].clock_offset, 0.003 * k, 0.003) << result.sensors[k].name;
    EXPECT_LT(result.sensors[k].residual_median, 0.03);
    EXPECT_GT(result.sensors[k].pairs, 600);
  }
  EXPECT_TRUE(result.warnings.empty());
}

TEST(RigCalibration, ASensorThatNeverOverlapsTheReferenceIsReachedThroughOthers) {
  // Four sensors in a line along y = -2.5 looking at +y; the person walks along x from -4 to
  // 4 m and back; each sensor sees them within 1.8 m of its x: 1 and 4 never at once.
  std::vector<calib::SensorRecording> recordings;
  std::vector<Eigen::Isometry3d> poses;
  const auto walk = [](double t) {
    const double phase = std::fmod(t, 16.0);
    const double x = phase < 8.0 ? -4.0 + phase : 4.0 - (phase - 8.0);
    return std::vector<core::Skeleton>{standingPerson(x, 0.3 * std::sin(t), phase < 8.0 ? 0.0 : M_PI)};
  };
  for (int k = 0; k < 4; ++k) {
    const double x = -3.0 + 2.0 * k;
    poses.push_back(sensorPose({x, -2.5, 1.3}, {x, 0.0, 0.9}));
    Recorder options;
    options.noise = 0.005;
    options.seed = 20 + k;
    options.duration = 32.0;
    options.sees = [x](const core::Skeleton& s) { return std::abs(s.positions[core::kTorso].x() - x) < 1.8; };
    recordings.push_back(record("line" + std::to_string(k + 1), poses[k], walk, options));
  }
  const calib::CalibrationResult result = calib::calibrateRig(recordings);
  ASSERT_EQ(result.sensors.size(), 4u);
  EXPECT_EQ(result.sensors[3].reached_from, "line3");
  for (const auto& pair : result.pairs) {
    if (pair.a == "line1" && pair.b == "line4") {
      EXPECT_FALSE(pair.ok);
    }
  }
  // Relative to the reference (the world's axes here depend on the path, not on the rig).
  for (int k = 1; k < 4; ++k) {
    expectPose(result.sensors[0].optical_to_world.inverse() * result.sensors[k].optical_to_world,
               poses[0].inverse() * poses[k], 0.01, 0.3, result.sensors[k].name);
  }
}

TEST(RigCalibration, BadInputNamesTheSensorAndWhatToDo) {
  const auto poses = threeSensors();
  Recorder options;
  const auto s1 = record("s1", poses[0], oneWalker, options);
  const auto s2 = record("s2", poses[1], oneWalker, options);
  // One sensor.
  const std::string one = errorOf({s1});
  EXPECT_NE(one.find("at least two sensors"), std::string::npos) << one;
  EXPECT_NE(one.find("s1"), std::string::npos) << one;
  // A sensor that saw nobody.
  Recorder blind = options;
  blind.sees = [](const core::Skeleton&) { return false; };
  const std::string nobody = errorOf({s1, s2, record("s3", poses[2], oneWalker, blind)});
  EXPECT_NE(nobody.find("sensor s3 saw nobody"), std::string::npos) << nobody;
  // Two groups that never saw the person at once: s1 + s2 in the first 6 s, s3 + s4 after.
  Recorder early = options, late = options;
  early.sees = [](const core::Skeleton& s) { return s.positions[core::kTorso].y() >= 0.0; };
  late.sees = [](const core::Skeleton& s) { return s.positions[core::kTorso].y() < -0.05; };
  const auto s4pose = sensorPose({0, -2.5, 1.3}, {0, 0, 0.9});
  const std::string groups =
      errorOf({record("s1", poses[0], oneWalker, early), record("s2", poses[1], oneWalker, early),
               record("s3", poses[2], oneWalker, late), record("s4", s4pose, oneWalker, late)});
  EXPECT_NE(groups.find("sensors s3, s4 cannot be placed"), std::string::npos) << groups;
  EXPECT_NE(groups.find("(s1, s2)"), std::string::npos) << groups;
  // A person who stood still.
  const auto still = [](double) { return std::vector<core::Skeleton>{standingPerson(0.1, 0.2, 0.3)}; };
  const std::string degenerate = errorOf({record("s1", poses[0], still, options), record("s2", poses[1], still, options)});
  EXPECT_NE(degenerate.find("sensor s2 cannot be placed"), std::string::npos) << degenerate;
  EXPECT_NE(degenerate.find("hardly moved"), std::string::npos) << degenerate;
}

// Two sensors by hand: A sees someone at 0.0, 0.1, 0.2 s, B at 0.13 and 0.5 s (and nobody at
// 0.3 s); with a 50 ms window A's 0.1 (B's 0.13 is 30 ms away) and B's 0.13 are shared.
// A's torsos at depths 1, 2, 3 m and angles 0, +45, -45 degrees: with no percentile trimming
// the area is 1-3 m deep and 90 degrees wide.
TEST(CalibrationProgress, CountsSharedViewsAndTheAreaCoveredByHand) {
  const auto torsoAt = [](double x, double z) {
    calib::UserSkeleton user;
    user.user_id = 1;
    user.skeleton.positions[core::kTorso] = Eigen::Vector3d(x, 0.0, z);
    user.skeleton.confidences[core::kTorso] = 1.0;
    return user;
  };
  calib::SensorRecording a{"a", {}}, b{"b", {}};
  a.captures = {{0.0, {torsoAt(0.0, 1.0)}}, {0.1, {torsoAt(2.0, 2.0)}}, {0.2, {torsoAt(-3.0, 3.0)}}};
  b.captures = {{0.13, {torsoAt(0.0, 2.0)}}, {0.3, {}}, {0.5, {torsoAt(0.0, 2.0)}}};
  calib::ProgressParams params;
  params.percentile = 0.0;
  const std::vector<calib::SensorProgress> progress = calib::calibrationProgress({a, b}, params);
  ASSERT_EQ(progress.size(), 2u);
  EXPECT_EQ(progress[0].captures, 3);
  EXPECT_EQ(progress[0].with_someone, 3);
  EXPECT_EQ(progress[0].shared_views, 1);
  EXPECT_EQ(progress[1].captures, 3);
  EXPECT_EQ(progress[1].with_someone, 2);
  EXPECT_EQ(progress[1].shared_views, 1);
  EXPECT_DOUBLE_EQ(progress[0].nearest, 1.0);
  EXPECT_DOUBLE_EQ(progress[0].farthest, 3.0);
  EXPECT_NEAR(progress[0].width_degrees, 90.0, 1e-9);
  EXPECT_NEAR(progress[1].width_degrees, 0.0, 1e-9);
  EXPECT_EQ(progress[0].text(), "a: 3/3 with someone, 1 shared, area 1.0-3.0 m deep, 90 deg wide");
  // A torso of NiTE's inferred confidence (0.5) does not count for the area.
  b.captures = {{0.13, {torsoAt(0.0, 2.0)}}};
  b.captures[0].users[0].skeleton.confidences[core::kTorso] = 0.5;
  const calib::SensorProgress unsure = calib::calibrationProgress({a, b}, params)[1];
  EXPECT_EQ(unsure.nearest, 0.0);
  EXPECT_EQ(unsure.text(), "b: 1/1 with someone, 1 shared, nobody confidently seen yet");
}
