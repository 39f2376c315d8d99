#include <gtest/gtest.h>

#include <cmath>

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

NiteErrorParams quiet() {
  NiteErrorParams params;
  params.jitter_at_2m = 0.0;
  params.outlier_probability = 0.0;
  params.hidden_drift = 0.0;
  params.stamp_jitter = 0.0;
  params.clock_offset_max = 0.0;
  return params;
}

}  // namespace

TEST(NiteErrorModel, MeasuredJitterMatchesTheConfiguredOne) {
  NiteErrorParams params = quiet();
  params.jitter_at_2m = 0.02;
  params.jitter_correlation = 0.5;
  const core::PinholeCamera camera = sensorAt({3.0, 0.0, 1.2});
  NiteErrorModel model(params, camera, 0.5, 5.0, 4);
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
    NiteErrorModel model(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, seed);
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
  NiteErrorModel facing(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, 1);
  for (int f = 0; f < 50; ++f) EXPECT_FALSE(facing.observe(f / 30.0, standing({0, 0, 0}, 0.0), depth).mirrored);
}

TEST(NiteErrorModel, HiddenJointSticksToTheNearestVisibleOneWithLowConfidence) {
  NiteErrorParams params = quiet();
  const core::PinholeCamera camera = sensorAt({2.5, 0.0, 1.2});
  const core::Skeleton truth = standing({0, 0, 0}, 0.0);
  // A wall 1 m in front of the sensor hides everything below the image's middle row.
  DepthImage depth = emptyDepth();
  for (int y = 120; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) depth.depth[y * 320 + x] = 1.0f;
  }
  NiteErrorModel model(params, camera, 0.5, 5.0, 1);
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
  NiteErrorModel model(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, 1);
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
  NiteErrorModel model(params, camera, 0.5, 5.0, 1);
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
  NiteErrorModel model(params, sensorAt({2.5, 0.0, 1.2}), 0.5, 5.0, 9);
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
  auto errorOf = [](const std::string& text) {
    try {
      parseNiteErrorParams(text, "errors.yaml");
    } catch (const std::runtime_error& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_NE(errorOf("jitter_at_2m: 0.01\nmirror_prob: 0.5\n").find("line 2: unknown key 'mirror_prob'"), std::string::npos);
  EXPECT_NE(errorOf("outlier_range: far\n").find("outlier_range is not a number"), std::string::npos);
  EXPECT_NE(errorOf("mirror_probability: 1.5\n").find("mirror_probability = 1.5 is outside 0..1"), std::string::npos);
}
