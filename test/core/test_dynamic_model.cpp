#include <gtest/gtest.h>

#include <cmath>

#include "skeleton_fusion/core/dynamic_model.h"

using namespace skeleton_fusion::core;

namespace {
Skeleton still() {
  Skeleton skeleton;
  skeleton.confidences.fill(1.0);
  for (int joint = 0; joint < kJointCount; ++joint) skeleton.positions[joint] = Eigen::Vector3d(0, 0, joint * 0.1);
  return skeleton;
}
}  // namespace

TEST(DynamicModel, CostIsEquationSevenWithTheNoiseOfBothEnds) {
  JointSigmas speeds;
  speeds.fill(0.9);
  const DynamicModel model(speeds, 1.0, 0.03);
  const double dt = 1.0 / 30.0;
  // sigma^2 = (0.9 / 30)^2 + 0.03^2 + 0.03^2 = 3 * 0.0009 (both ends at the floor).
  EXPECT_NEAR(model.sigma(kLeftHand, dt), std::sqrt(0.0027), 1e-12);
  Skeleton next = still();
  next.positions[kLeftHand] += Eigen::Vector3d(0.03, 0.0, 0.0);
  next.positions[kHead] += Eigen::Vector3d(0.0, 0.03, 0.03);
  // 0.0009 / 0.0027 + 0.0018 / 0.0027
  EXPECT_NEAR(model.cost(still(), next, dt), 1.0, 1e-9);
  // With the next skeleton's head noise at 0.06 m: 0.0018 / (0.0009 * 2 + 0.0036).
  JointNoise floor, noisy;
  floor.fill(0.0);
  noisy.fill(0.01);  // below the floor: raised to it
  noisy[kHead] = 0.06;
  EXPECT_NEAR(model.cost(still(), floor, next, noisy, dt), 1.0 / 3.0 + 0.0018 / 0.0054, 1e-9);
  // An invalid joint is left out.
  next.confidences[kHead] = 0.0;
  EXPECT_NEAR(model.cost(still(), next, dt), 1.0 / 3.0, 1e-9);
}

TEST(DynamicModel, WithoutFloorSigmaScalesWithTheStep) {
  JointSigmas speeds = defaultJointSpeedSigmas();
  const DynamicModel model(speeds, 2.0, 0.0);
  EXPECT_NEAR(model.sigma(kRightFoot, 0.05), 2.0 * speeds[kRightFoot] * 0.05, 1e-12);
  EXPECT_NEAR(model.sigma(kRightFoot, 0.1), 2.0 * model.sigma(kRightFoot, 0.05), 1e-12);
}

TEST(DynamicModel, RejectsNonPositiveSigma) {
  JointSigmas speeds = defaultJointSpeedSigmas();
  speeds[kNeck] = 0.0;
  try {
    DynamicModel model(speeds);
    FAIL() << "a zero sigma was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("neck"), std::string::npos) << error.what();
  }
}

TEST(DynamicModel, FitRecoversTheRmsSpeedPerAxis) {
  std::vector<Skeleton> truth;
  std::vector<double> stamps;
  for (int t = 0; t < 20; ++t) {
    Skeleton skeleton = still();
    skeleton.positions[kLeftHand].x() = 1.0 * t * 0.05;         // 1 m/s along x
    skeleton.positions[kRightFoot] += Eigen::Vector3d(0.3, 0.3, 0.3) * (t * 0.05);
    if (t == 10) skeleton.confidences[kHead] = 0.0;              // skipped pairs
    truth.push_back(skeleton);
    stamps.push_back(t * 0.05);
  }
  const JointSigmas sigmas = fitJointSpeedSigmas(truth, stamps);
  EXPECT_NEAR(sigmas[kLeftHand], std::sqrt(1.0 / 3.0), 1e-9);
  EXPECT_NEAR(sigmas[kRightFoot], 0.3, 1e-9);  // |v|^2 = 0.27, /3 = 0.09
  EXPECT_NEAR(sigmas[kTorso], 0.0, 1e-12);
  EXPECT_NEAR(sigmas[kHead], 0.0, 1e-12);
  EXPECT_THROW(fitJointSpeedSigmas(truth, {0.0}), std::invalid_argument);
}
