#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "skeleton_fusion/sim/nite_error_model.h"

using namespace skeleton_fusion;
using namespace skeleton_fusion::sim;

namespace {

// A person standing at `position`, facing `heading` (radians from +x), arms down.
core::Skeleton standing(const Eigen::Vector3d& position, double heading) {
  const Eigen::Vector3d forward(std::cos(heading), std::sin(heading), 0.0);
  const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(forward);
  const double height[core::kJointCount] = {1.65, 1.48, 1.2, 1.45, 1.18, 0.92, 1.45, 1.18, 0.92,
                                            0.95, 0.5,  0.08, 0.95, 0.5,  0.08};
  const double side[core::kJointCount] = {0, 0, 0, 0.18, 0.2, 0.21, -0.18, -0.2, -0.21,
                                          0.1, 0.1, 0.1, -0.1, -0.1, -0.1};
  core::Skeleton skeleton;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    skeleton.positions[joint] = position + side[joint] * left + height[joint] * Eigen::Vector3d::UnitZ();
    skeleton.confidences[joint] = 1.0;
  }
  return skeleton;
}

core::PinholeCamera sensorAt(const Eigen::Vector3d& position) {
  return core::PinholeCamera::lookingAt(
      core::intrinsicsFromFieldOfView(58.0 * M_PI / 180, 45.0 * M_PI / 180, 320, 240), position,
      Eigen::Vector3d(0, 0, 0.9));
}

DepthImage emptyDepth() {
  DepthImage depth;
  depth.width = 320;
  depth.height = 240;
  depth.depth.assign(320 * 240, 0.0f);
  return depth;
}

// A wall 1 m in front of the sensor over every image row from `first_row` down.
DepthImage wallBelowRow(int first_row) {
  DepthImage depth = emptyDepth();
  for (int y = first_row; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) depth.depth[y * 320 + x] = 1.0f;
  }
  return depth;
}

NiteErrorParams quiet() {
  NiteErrorParams params;
  params.jitter_at_2m = 0.0;
  params.outlier_probability = 0.0;
  params.hidden_drift = 0.0;
  params.stamp_jitter = 0.0;
  params.clock_offset_max = 0.0;
  return params;
}

// The message parseNiteErrorParams throws for `text`; empty when it accepts it.
std::string errorOf(const std::string& text) {
  try {
    parseNiteErrorParams(text, "errors.yaml");
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST(NiteErrorModel, MeasuredJitterMatchesTheConfiguredOne) {
  NiteErrorParams params = quiet();
  params.jitter_at_2m = 0.02;
  params.jitter_correlation = 0.5;
  const core::PinholeCamera camera = sensorAt({3.0, 0.0, 1.2});
  NiteErrorModel model(params, camera, 0.5, 5.0, 4, 1);
  const core::Skeleton truth = standing({0, 0, 0}, 0.0);
  const DepthImage depth = emptyDepth();  // nothing hides anything
  double sum_squares = 0.0;
  int count = 0;
  const int frames = 3000;
  for (int f = 0; f < frames; ++f) {
    const NiteOutput output = model.observe(f / 30.0, truth, depth);
    ASSERT_TRUE(output.tracked);
    const Eigen::Vector3d error = output.skeleton.positions[core::kTorso] -
                                  camera.toCamera(truth.positions[core::kTorso]);
    sum_squares += error.squaredNorm() / 3.0;
    ++count;
  }
  const double z = camera.toCamera(truth.positions[core::kTorso]).z();
  const double expected = 0.02 * (z / 2.0) * (z / 2.0);
  EXPECT_NEAR(std::sqrt(sum_squares / count), expected, 0.1 * expected) << "seed 4";
}

TEST(NiteErrorModel, SensorBehindTheSubjectSwapsAtTheConfiguredRate) {
  NiteErrorParams params = quiet();
  params.mirror_probability = 0.7;
  const core::Skeleton truth = standing({0, 0, 0}, M_PI);  // back to a sensor on +x
  const DepthImage depth = emptyDepth();
  int mirrored = 0;
  const int trials = 1000;
  for (unsigned seed = 1; seed <= trials; ++seed) {
    NiteErrorModel model(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, seed, 1);
    const NiteOutput output = model.observe(0.0, truth, depth);
    mirrored += output.mirrored ? 1 : 0;
    if (output.mirrored) {
      // Left and right labels swapped, positions kept.
      ASSERT_NEAR((output.skeleton.positions[core::kLeftHand] -
                   sensorAt({2.5, 0.0, 1.2}).toCamera(truth.positions[core::kRightHand])).norm(),
                  0.0, 1e-9);
    }
  }
  EXPECT_NEAR(mirrored / static_cast<double>(trials), 0.7, 0.05);
  // Facing the sensor: never swapped.
  NiteErrorModel facing(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, 1, 1);
  for (int f = 0; f < 50; ++f) EXPECT_FALSE(facing.observe(f / 30.0, standing({0, 0, 0}, 0.0), depth).mirrored);
}

TEST(NiteErrorModel, HiddenJointSticksToTheNearestVisibleOneWithLowConfidence) {
  NiteErrorParams params = quiet();
  const core::PinholeCamera camera = sensorAt({2.5, 0.0, 1.2});
  const core::Skeleton truth = standing({0, 0, 0}, 0.0);
  // A wall 1 m in front of the sensor hides everything below the image's middle row.
  const DepthImage depth = wallBelowRow(120);
  NiteErrorModel model(params, camera, 0.5, 5.0, 1, 1);
  const NiteOutput output = model.observe(0.0, truth, depth);
  ASSERT_TRUE(output.tracked);
  EXPECT_TRUE(output.hidden[core::kLeftFoot]);
  EXPECT_FALSE(output.hidden[core::kHead]);
  EXPECT_DOUBLE_EQ(output.skeleton.confidences[core::kLeftFoot], params.hidden_confidence);
  EXPECT_DOUBLE_EQ(output.skeleton.confidences[core::kHead], 1.0);
  // The hidden foot moved hidden_stick_weight of the way to its nearest visible joint.
  const Eigen::Vector3d foot = camera.toCamera(truth.positions[core::kLeftFoot]);
  const Eigen::Vector3d measured = output.skeleton.positions[core::kLeftFoot];
  EXPECT_GT((measured - foot).norm(), 0.3);
  EXPECT_NEAR((output.skeleton.positions[core::kHead] - camera.toCamera(truth.positions[core::kHead])).norm(), 0.0, 1e-9);
}

TEST(NiteErrorModel, LostOutOfViewAndBackWithANewIdAfterTheDelay) {
  NiteErrorParams params = quiet();
  params.reacquire_delay = 1.0;
  NiteErrorModel model(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, 1, 1);
  const DepthImage depth = emptyDepth();
  EXPECT_TRUE(model.observe(0.0, standing({0, 0, 0}, 0.0), depth).tracked);
  EXPECT_EQ(model.userId(), 1);
  const NiteOutput away = model.observe(0.5, standing({0, 5.0, 0}, 0.0), depth);  // off to the side
  EXPECT_FALSE(away.tracked);
  EXPECT_FALSE(model.observe(1.0, standing({0, 0, 0}, 0.0), depth).tracked);
  EXPECT_FALSE(model.observe(1.9, standing({0, 0, 0}, 0.0), depth).tracked);
  const NiteOutput back = model.observe(2.0, standing({0, 0, 0}, 0.0), depth);
  EXPECT_TRUE(back.tracked);
  EXPECT_EQ(back.user_id, 2);
}

TEST(NiteErrorModel, SideOnTheFarLegCollapsesOntoTheNearOne) {
  NiteErrorParams params = quiet();
  const core::PinholeCamera camera = sensorAt({2.5, 0.0, 1.2});
  NiteErrorModel model(params, camera, 0.5, 5.0, 1, 1);
  // Facing +y: the left side (at -x... ) -- the right hip is nearer the sensor on +x.
  const core::Skeleton truth = standing({0, 0, 0}, M_PI / 2);
  const NiteOutput output = model.observe(0.0, truth, emptyDepth());
  EXPECT_NEAR((output.skeleton.positions[core::kLeftFoot] - output.skeleton.positions[core::kRightFoot]).norm(), 0.0, 1e-9);
  EXPECT_NEAR((output.skeleton.positions[core::kRightFoot] - camera.toCamera(truth.positions[core::kRightFoot])).norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(output.skeleton.confidences[core::kLeftKnee], params.collapse_confidence);
}

TEST(NiteErrorModel, StampsCarryTheClockOffsetAndJitter) {
  NiteErrorParams params = quiet();
  params.clock_offset_max = 0.005;
  params.stamp_jitter = 0.001;
  NiteErrorModel model(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, 9, 1);
  EXPECT_LE(std::abs(model.clockOffset()), 0.005);
  double sum = 0.0, sum_squares = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double error = model.stamp(i / 30.0) - i / 30.0 - model.clockOffset();
    sum += error;
    sum_squares += error * error;
  }
  EXPECT_NEAR(sum / n, 0.0, 1e-4);
  EXPECT_NEAR(std::sqrt(sum_squares / n), 0.001, 1e-4);
}

TEST(NiteErrorModel, ParameterFileErrorsNameTheKey) {
  const NiteErrorParams params = loadNiteErrorParams(SKELETON_FUSION_SOURCE_DIR "/config/nite_error_model.yaml");
  EXPECT_DOUBLE_EQ(params.mirror_probability, NiteErrorParams().mirror_probability);
  EXPECT_DOUBLE_EQ(params.jitter_at_2m, NiteErrorParams().jitter_at_2m);
  EXPECT_NE(errorOf("jitter_at_2m: 0.01\nmirror_prob: 0.5\n").find("line 2: unknown key 'mirror_prob'"), std::string::npos);
  EXPECT_NE(errorOf("outlier_range: far\n").find("outlier_range is not a number"), std::string::npos);
  EXPECT_NE(errorOf("mirror_probability: 1.5\n").find("mirror_probability = 1.5 is outside 0..1"), std::string::npos);
}

namespace {

// The jitter of joint `joint` (camera frame) over `frames` frames at `rate` Hz of a person
// standing still 3 m from the sensor, nothing hidden.
std::vector<Eigen::Vector3d> jitterSeries(const NiteErrorParams& params, double rate, int frames,
                                          int joint, unsigned seed) {
  const core::PinholeCamera camera = sensorAt({3.0, 0.0, 1.2});
  NiteErrorModel model(params, camera, 0.5, 5.0, seed, 1);
  const core::Skeleton truth = standing({0, 0, 0}, 0.0);
  const DepthImage depth = emptyDepth();
  std::vector<Eigen::Vector3d> series;
  for (int f = 0; f < frames; ++f) {
    const NiteOutput output = model.observe(f / rate, truth, depth);
    series.push_back(output.skeleton.positions[joint] - camera.toCamera(truth.positions[joint]));
  }
  return series;
}

// Sample autocorrelation at `lag` of one axis, pooled over the series given.
double autocorrelation(const std::vector<std::vector<Eigen::Vector3d>>& all, int axis, int lag) {
  double products = 0.0, squares = 0.0;
  for (const auto& series : all) {
    for (size_t i = 0; i < series.size(); ++i) {
      squares += series[i][axis] * series[i][axis];
      if (i + lag < series.size()) products += series[i][axis] * series[i + lag][axis];
    }
  }
  return products / squares;
}

}  // namespace

TEST(NiteErrorModel, JitterCorrelationAtLagKIsExpOfMinusKDtOverTheTimeConstant) {
  NiteErrorParams params = quiet();
  params.jitter_at_2m = 0.02;
  params.jitter_time_constant = 0.15;
  // At 30 Hz and at 60 Hz: the correlation depends on the time lag, not on the frame lag.
  for (const double rate : {30.0, 60.0}) {
    std::vector<std::vector<Eigen::Vector3d>> all;
    for (const int joint : {core::kTorso, core::kHead, core::kNeck, core::kLeftHip}) {
      all.push_back(jitterSeries(params, rate, 6000, joint, 11 + joint));
    }
    for (const int lag : {1, 3, 6, 12}) {
      const double expected = std::exp(-lag / rate / 0.15);
      for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(autocorrelation(all, axis, lag), expected, 0.05)
            << rate << " Hz, lag " << lag << ", axis " << axis << ", seeds 11..";
      }
    }
  }
}

TEST(NiteErrorModel, AxialJitterIsTheRatioTimesTheLateralOne) {
  NiteErrorParams params = quiet();
  params.jitter_at_2m = 0.01;
  params.jitter_time_constant = 0.1;
  params.jitter_axial_ratio = 2.5;
  const std::vector<Eigen::Vector3d> series = jitterSeries(params, 30.0, 20000, core::kTorso, 5);
  Eigen::Vector3d squares = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& error : series) squares += error.cwiseProduct(error);
  const Eigen::Vector3d std_dev = (squares / series.size()).cwiseSqrt();
  // The lateral std is jitter_at_2m (z / 2)^2 at the torso's depth.
  const double z = sensorAt({3.0, 0.0, 1.2}).toCamera(standing({0, 0, 0}, 0.0).positions[core::kTorso]).z();
  const double lateral = 0.01 * (z / 2.0) * (z / 2.0);
  EXPECT_NEAR(std_dev.x(), lateral, 0.08 * lateral) << "seed 5";
  EXPECT_NEAR(std_dev.y(), lateral, 0.08 * lateral);
  EXPECT_NEAR(std_dev.z() / std_dev.x(), 2.5, 0.2);
}

TEST(NiteErrorModel, FixedHipBiasMovesTheHipsUpAndOutwardInTheBodyFrame) {
  NiteErrorParams params = quiet();
  params.bias_hip_up = 0.05;
  params.bias_hip_out = 0.03;
  params.bias_shoulder_forward = 0.02;
  const core::PinholeCamera camera = sensorAt({2.5, 0.0, 1.2});
  NiteErrorModel model(params, camera, 0.5, 5.0, 1, 1);
  // Facing +y (heading pi/2): the person's left is -x, forward +y. Seen from +x, side-on but
  // the legs are not collapsed onto the hips.
  const core::Skeleton truth = standing({0, 0, 0}, M_PI / 2);
  const NiteOutput output = model.observe(0.0, truth, emptyDepth());
  const auto expected = [&](int joint, const Eigen::Vector3d& offset) {
    return camera.toCamera(truth.positions[joint] + offset);
  };
  EXPECT_LT((output.skeleton.positions[core::kLeftHip] - expected(core::kLeftHip, {-0.03, 0, 0.05})).norm(), 1e-9);
  EXPECT_LT((output.skeleton.positions[core::kRightHip] - expected(core::kRightHip, {0.03, 0, 0.05})).norm(), 1e-9);
  EXPECT_LT((output.skeleton.positions[core::kLeftShoulder] - expected(core::kLeftShoulder, {0, 0.02, 0})).norm(), 1e-9);
  EXPECT_LT((output.skeleton.positions[core::kHead] - expected(core::kHead, {0, 0, 0})).norm(), 1e-9);
}

TEST(NiteErrorModel, CommonBiasIsTheSameForEverySensorOfARunAndTheOwnPartDiffers) {
  NiteErrorParams params = quiet();
  params.bias_common_std = 0.04;
  const core::PinholeCamera camera = sensorAt({2.5, 0.0, 1.2});
  const NiteErrorModel a(params, camera, 0.5, 5.0, 101, 7), b(params, camera, 0.5, 5.0, 202, 7);
  const NiteErrorModel other_run(params, camera, 0.5, 5.0, 101, 8);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    EXPECT_EQ(a.bias()[joint], b.bias()[joint]) << core::jointName(joint);
    EXPECT_GT(a.bias()[joint].norm(), 0.0);
  }
  EXPECT_NE(a.bias()[core::kLeftHip], other_run.bias()[core::kLeftHip]);

  // Own part only: two sensors of a run differ, and over many sensors the per-axis std is
  // bias_sensor_std at hips and shoulders, times bias_other_joints_ratio elsewhere.
  params.bias_common_std = 0.0;
  params.bias_sensor_std = 0.03;
  params.bias_other_joints_ratio = 0.5;
  double hip_squares = 0.0, hand_squares = 0.0;
  const int sensors = 2000;
  for (int s = 0; s < sensors; ++s) {
    const NiteErrorModel sensor(params, camera, 0.5, 5.0, 1000 + s, 7);
    hip_squares += sensor.bias()[core::kLeftHip].squaredNorm() / 3.0;
    hand_squares += sensor.bias()[core::kRightHand].squaredNorm() / 3.0;
  }
  EXPECT_NEAR(std::sqrt(hip_squares / sensors), 0.03, 0.0015) << "seeds 1000..2999";
  EXPECT_NEAR(std::sqrt(hand_squares / sensors), 0.015, 0.00075);
  const NiteErrorModel c(params, camera, 0.5, 5.0, 101, 7), d(params, camera, 0.5, 5.0, 202, 7);
  EXPECT_NE(c.bias()[core::kLeftHip], d.bias()[core::kLeftHip]);
}

TEST(NiteErrorModel, BurstsHitHandsAndFeetOnlyAndLastWithinTheirBounds) {
  NiteErrorParams params = quiet();
  params.burst_rate = 1.0;
  params.burst_min_duration = 0.1;
  params.burst_max_duration = 0.5;
  params.burst_offset = 0.3;
  const core::PinholeCamera camera = sensorAt({2.5, 0.0, 1.2});
  NiteErrorModel model(params, camera, 0.5, 5.0, 3, 1);
  const core::Skeleton truth = standing({0, 0, 0}, 0.0);
  const DepthImage depth = emptyDepth();
  const double rate = 30.0, dt = 1.0 / rate;
  const int frames = 30 * 600;
  std::array<int, core::kJointCount> run{};
  std::array<Eigen::Vector3d, core::kJointCount> shift;
  std::vector<double> durations;
  int frames_outside = 0;
  for (int f = 0; f < frames; ++f) {
    const double t = f * dt;
    const NiteOutput output = model.observe(t, truth, depth);
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      const Eigen::Vector3d offset = output.skeleton.positions[joint] - camera.toCamera(truth.positions[joint]);
      const double error = offset.norm();
      if (model.inBurst(joint, t)) {
        // A burst keeps its shift: a new shift is a new burst begun as the last one ended.
        if (run[joint] > 0 && (offset - shift[joint]).norm() > 1e-9) {
          durations.push_back(run[joint] * dt);
          run[joint] = 0;
        }
        shift[joint] = offset;
        ++run[joint];
        EXPECT_GE(error, 0.15 - 1e-9);
        EXPECT_LE(error, 0.3 + 1e-9);
      } else {
        EXPECT_LT(error, 1e-9) << core::jointName(joint) << " at " << t << " s";
        if (run[joint] > 0) durations.push_back(run[joint] * dt);
        run[joint] = 0;
        if (joint == core::kLeftHand) ++frames_outside;
      }
    }
  }
  for (const int central : {core::kHead, core::kTorso, core::kLeftElbow, core::kRightKnee}) {
    EXPECT_EQ(run[central], 0);
  }
  ASSERT_GT(durations.size(), 100u) << "seed 3";
  for (const double duration : durations) {
    EXPECT_GE(duration, 0.1 - dt - 1e-9);
    EXPECT_LE(duration, 0.5 + dt + 1e-9);
  }
  // Onsets at burst_rate per second out of a burst: per joint about 1 per s outside bursts.
  const double onsets_per_joint = durations.size() / 4.0;
  EXPECT_NEAR(onsets_per_joint / (frames_outside * dt), 1.0, 0.15);
}

TEST(NiteErrorModel, HiddenLimbsCollapseOntoTheTorsoWithConfidenceOneHalf) {
  NiteErrorParams params = quiet();
  params.hidden_stick_weight = 0.0;
  params.hidden_collapse_weight = 1.0;
  const core::PinholeCamera camera = sensorAt({2.5, 0.0, 1.2});
  const core::Skeleton truth = standing({0, 0, 0}, 0.0);
  // A wall 1 m in front of the sensor hides everything below row 100: the hips (row ~114)
  // and below, not the torso (row ~84).
  const DepthImage depth = wallBelowRow(100);
  NiteErrorModel model(params, camera, 0.5, 5.0, 1, 1);
  const NiteOutput output = model.observe(0.0, truth, depth);
  ASSERT_FALSE(output.hidden[core::kTorso]);
  ASSERT_TRUE(output.hidden[core::kLeftFoot]);
  ASSERT_TRUE(output.hidden[core::kRightKnee]);
  ASSERT_TRUE(output.hidden[core::kLeftHip]);
  const Eigen::Vector3d torso = camera.toCamera(truth.positions[core::kTorso]);
  EXPECT_LT((output.skeleton.positions[core::kLeftFoot] - torso).norm(), 1e-9);
  EXPECT_LT((output.skeleton.positions[core::kRightKnee] - torso).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(output.skeleton.confidences[core::kLeftFoot], 0.5);
  EXPECT_DOUBLE_EQ(output.skeleton.confidences[core::kRightKnee], 0.5);
  // A hip is not a limb joint: hidden, low confidence, but where it is.
  EXPECT_LT((output.skeleton.positions[core::kLeftHip] - camera.toCamera(truth.positions[core::kLeftHip])).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(output.skeleton.confidences[core::kLeftHip], 0.5);

  // Half-way: the foot halfway between itself and the torso.
  params.hidden_collapse_weight = 0.5;
  NiteErrorModel half(params, camera, 0.5, 5.0, 1, 1);
  const Eigen::Vector3d foot = camera.toCamera(truth.positions[core::kLeftFoot]);
  EXPECT_LT((half.observe(0.0, truth, depth).skeleton.positions[core::kLeftFoot] - 0.5 * (foot + torso)).norm(), 1e-9);
}

TEST(NiteErrorModel, MirrorProbabilityOneMirrorsEveryBackView) {
  NiteErrorParams params = quiet();
  params.mirror_probability = 1.0;
  const DepthImage depth = emptyDepth();
  for (unsigned seed = 1; seed <= 200; ++seed) {
    NiteErrorModel model(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, seed, 1);
    // Turning away and back ten times, starting either way.
    for (int f = 0; f < 40; ++f) {
      const bool away = ((f / 2) + seed) % 2 == 0;
      const NiteOutput output = model.observe(f / 30.0, standing({0, 0, 0}, away ? M_PI : 0.0), depth);
      ASSERT_EQ(output.mirrored, away) << "seed " << seed << ", frame " << f;
    }
  }
}

TEST(NiteErrorModel, CorrelationAndTimeConstantTogetherAreRefused) {
  EXPECT_NE(errorOf("jitter_correlation: 0.5\njitter_time_constant: 0.15\n").find("give one of them"), std::string::npos);
  EXPECT_EQ(errorOf("jitter_correlation: 0.5\njitter_time_constant: 0\n"), "");
  EXPECT_NE(errorOf("burst_min_duration: 0.6\n").find("burst_min_duration = 0.6 is above burst_max_duration = 0.5"), std::string::npos);
}

TEST(NiteErrorModel, EveryShippedProfileLoadsAndSetsWhatItSays) {
  const std::string config = SKELETON_FUSION_SOURCE_DIR "/config/";
  const NiteErrorParams literature = loadNiteErrorParams(config + "nite_error_model_literature.yaml");
  EXPECT_DOUBLE_EQ(literature.jitter_time_constant, 0.15);
  EXPECT_DOUBLE_EQ(literature.jitter_axial_ratio, 2.0);
  EXPECT_GT(literature.bias_hip_up, 0.0);
  EXPECT_GT(literature.burst_rate, 0.0);
  EXPECT_DOUBLE_EQ(literature.hidden_confidence, 0.5);
  const NiteErrorParams harsh = loadNiteErrorParams(config + "nite_error_model_harsh.yaml");
  EXPECT_DOUBLE_EQ(harsh.mirror_probability, 1.0);
  EXPECT_GT(harsh.hidden_collapse_weight, literature.hidden_collapse_weight);
  // The default file leaves every new error off: each key as the struct's default (off).
  const NiteErrorParams defaults = loadNiteErrorParams(config + "nite_error_model.yaml");
  for (double NiteErrorParams::*key :
       {&NiteErrorParams::jitter_time_constant, &NiteErrorParams::jitter_axial_ratio,
        &NiteErrorParams::bias_common_std, &NiteErrorParams::bias_sensor_std,
        &NiteErrorParams::bias_hip_up, &NiteErrorParams::bias_hip_out,
        &NiteErrorParams::bias_shoulder_up, &NiteErrorParams::burst_rate,
        &NiteErrorParams::hidden_collapse_weight}) {
    EXPECT_DOUBLE_EQ(defaults.*key, NiteErrorParams().*key);
  }
  EXPECT_DOUBLE_EQ(NiteErrorParams().burst_rate, 0.0);
  EXPECT_DOUBLE_EQ(NiteErrorParams().jitter_axial_ratio, 1.0);
}

// --- Several people ----------------------------------------------------------------------------

namespace {
PersonView viewOf(int person, const core::Skeleton& truth, bool from_start = true) {
  PersonView view;
  view.person = person;
  view.truth = truth;
  view.present_from_start = from_start;
  return view;
}

const NiteOutput* userOfPerson(const NiteFrame& frame, int person) {
  for (const NiteOutput& user : frame.users) {
    if (user.person == person) return &user;
  }
  return nullptr;
}
}  // namespace

TEST(NiteErrorModel, UserIdsAreEachSensorsOwnAndALostPersonComesBackWithANewOne) {
  const NiteErrorParams params = quiet();
  // Two people on the x axis; a sensor on each side numbers the nearer one first.
  NiteErrorModel front(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, 1, 1);
  NiteErrorModel back(params, sensorAt({-2.5, 0.0, 1.2}), 0.5, 5.0, 2, 1);
  const std::vector<PersonView> people = {viewOf(0, standing({0.6, 0.3, 0}, 0.0)),
                                          viewOf(1, standing({-0.6, -0.3, 0}, 0.0))};
  const DepthImage depth = emptyDepth();
  const NiteFrame seen_front = front.observe(0.0, people, depth);
  const NiteFrame seen_back = back.observe(0.0, people, depth);
  ASSERT_EQ(seen_front.users.size(), 2u);
  ASSERT_EQ(seen_back.users.size(), 2u);
  EXPECT_EQ(userOfPerson(seen_front, 0)->user_id, 1);
  EXPECT_EQ(userOfPerson(seen_front, 1)->user_id, 2);
  EXPECT_EQ(userOfPerson(seen_back, 0)->user_id, 2);
  EXPECT_EQ(userOfPerson(seen_back, 1)->user_id, 1);
  EXPECT_EQ(seen_front.labels, (std::vector<uint16_t>{1, 2}));

  // Person 0 steps out of view, then back: not tracked for reacquire_delay, then a new id (3),
  // not their old one, while person 1 keeps 2.
  std::vector<PersonView> away = people;
  away[0].truth = standing({0.0, 6.0, 0}, 0.0);
  const NiteFrame gone = front.observe(0.5, away, depth);
  ASSERT_EQ(gone.users.size(), 1u);
  EXPECT_EQ(gone.users[0].person, 1);
  EXPECT_EQ(gone.users[0].user_id, 2);
  EXPECT_EQ(front.observe(1.0, people, depth).users.size(), 1u);
  EXPECT_EQ(front.observe(1.0 + params.reacquire_delay - 0.05, people, depth).users.size(), 1u);
  const NiteFrame again = front.observe(1.0 + params.reacquire_delay, people, depth);
  ASSERT_EQ(again.users.size(), 2u);
  EXPECT_EQ(userOfPerson(again, 0)->user_id, 3);
  EXPECT_EQ(userOfPerson(again, 1)->user_id, 2);
  EXPECT_EQ(again.users[0].user_id, 2);  // in ascending id
}

TEST(NiteErrorModel, APersonWhoEntersIsTrackedOnlyAfterTheDetectionDelay) {
  NiteErrorParams params = quiet();
  params.detection_delay = 1.5;
  NiteErrorModel model(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, 1, 1);
  const DepthImage depth = emptyDepth();
  const PersonView subject = viewOf(0, standing({0.0, 0.4, 0}, 0.0));
  const PersonView newcomer = viewOf(1, standing({0.0, -0.6, 0}, 0.0), /*from_start=*/false);
  EXPECT_EQ(model.observe(0.0, {subject}, depth).users.size(), 1u);  // there from the start
  int tracked_frames = 0;
  for (int f = 0; f <= 90; ++f) {  // 30 Hz, from t = 1 s, for 3 s
    const double t = 1.0 + f / 30.0;
    const NiteFrame frame = model.observe(t, {subject, newcomer}, depth);
    EXPECT_EQ(frame.labels[1], 2);  // labelled in the user map at once ...
    const bool tracked = userOfPerson(frame, 1) != nullptr;
    EXPECT_EQ(tracked, t - 1.0 >= 1.5 - 1e-9) << "t = " << t;  // ... tracked after the delay
    tracked_frames += tracked;
  }
  EXPECT_EQ(tracked_frames, 46);  // t = 2.5 .. 4.0 s
}

TEST(NiteErrorModel, TwoPeopleMergeOnlyWhenCloseIntoOneUserBlendingThem) {
  NiteErrorParams params = quiet();
  params.merge_rate = 50.0;            // a merge within a frame or two once they are close ...
  params.merge_mean_duration = 600.0;  // ... that lasts while they stay close
  params.merge_blend = 0.25;
  params.mirror_probability = 0.0;
  const DepthImage depth = emptyDepth();
  // 0.8 m apart: never merged.
  NiteErrorModel apart(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, 1, 1);
  for (int f = 0; f < 300; ++f) {
    const NiteFrame frame = apart.observe(f / 30.0, {viewOf(0, standing({0, 0.4, 0}, 0.0)),
                                                     viewOf(1, standing({0, -0.4, 0}, 0.0))}, depth);
    ASSERT_EQ(frame.users.size(), 2u) << "frame " << f;
    EXPECT_NE(frame.labels[0], frame.labels[1]);
  }
  // 0.4 m apart (under merge_distance, 0.5 m): one user, one label, the skeleton of the more
  // visible person moved a quarter of the way to the other's.
  NiteErrorModel close(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, 1, 1);
  PersonView near_one = viewOf(0, standing({0, 0.2, 0}, 0.0));
  PersonView far_one = viewOf(1, standing({0, -0.2, 0}, 0.0));
  near_one.visible_pixels = 900;
  far_one.visible_pixels = 500;
  int merged_frames = 0;
  for (int f = 0; f < 30; ++f) {
    const NiteFrame frame = close.observe(f / 30.0, {near_one, far_one}, depth);
    if (frame.users.size() != 1u) continue;
    ++merged_frames;
    EXPECT_EQ(frame.labels[0], frame.labels[1]);
    EXPECT_EQ(frame.users[0].person, 0);
    EXPECT_EQ(frame.users[0].merged_person, 1);
    const core::PinholeCamera camera = sensorAt({2.5, 0.0, 1.2});
    const Eigen::Vector3d expected = camera.toCamera(near_one.truth.positions[core::kHead] +
                                                     0.25 * (far_one.truth.positions[core::kHead] -
                                                             near_one.truth.positions[core::kHead]));
    EXPECT_NEAR((frame.users[0].skeleton.positions[core::kHead] - expected).norm(), 0.0, 1e-9);
  }
  EXPECT_GE(merged_frames, 27);  // from the second or third frame on
  // They move apart: the merge ends, and the absorbed person comes back with a new id after the
  // reacquire delay.
  far_one.truth = standing({0, -0.9, 0}, 0.0);
  const NiteFrame split = close.observe(1.0, {near_one, far_one}, depth);
  EXPECT_EQ(split.users.size(), 1u);
  EXPECT_NE(split.labels[0], split.labels[1]);
  const NiteFrame back = close.observe(1.0 + params.reacquire_delay, {near_one, far_one}, depth);
  ASSERT_EQ(back.users.size(), 2u);
  EXPECT_EQ(userOfPerson(back, 1)->user_id, 3);
}

TEST(NiteErrorModel, AMostlyHiddenPersonLosesTrackingAfterTheOcclusionTime) {
  NiteErrorParams params = quiet();
  params.occlusion_lost_fraction = 0.2;
  params.occlusion_lost_time = 0.3;
  NiteErrorModel model(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, 1, 1);
  const DepthImage depth = emptyDepth();
  PersonView front = viewOf(0, standing({0.5, 0, 0}, 0.0));
  PersonView behind = viewOf(1, standing({-0.5, 0, 0}, 0.0));
  EXPECT_EQ(model.observe(0.0, {front, behind}, depth).users.size(), 2u);
  behind.visible_fraction = 0.25;  // partly hidden: kept
  EXPECT_EQ(model.observe(0.1, {front, behind}, depth).users.size(), 2u);
  behind.visible_fraction = 0.1;   // mostly hidden from t = 0.2 s
  for (double t : {0.2, 0.3, 0.4, 0.45}) {
    EXPECT_EQ(model.observe(t, {front, behind}, depth).users.size(), 2u) << "t = " << t;
  }
  EXPECT_EQ(model.observe(0.5, {front, behind}, depth).users.size(), 1u);
  // Still hidden: not found again however long; seen again: found after the reacquire delay.
  EXPECT_EQ(model.observe(2.0, {front, behind}, depth).users.size(), 1u);
  behind.visible_fraction = 1.0;
  EXPECT_EQ(model.observe(2.5, {front, behind}, depth).users.size(), 1u);
  EXPECT_EQ(model.observe(3.0, {front, behind}, depth).users.size(), 1u);
  EXPECT_EQ(model.observe(2.5 + params.reacquire_delay, {front, behind}, depth).users.size(), 2u);
}
