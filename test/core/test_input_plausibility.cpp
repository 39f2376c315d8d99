#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "skeleton_fusion/core/input_plausibility.h"

namespace sf = skeleton_fusion::core;

namespace {

// Every joint 2 m in front of the sensor, confident.
sf::Skeleton nearSkeleton() {
  sf::Skeleton skeleton;
  for (int joint = 0; joint < sf::kJointCount; ++joint) {
    skeleton.positions[joint] = Eigen::Vector3d(0.1 * joint, 0.0, 2.0);
    skeleton.confidences[joint] = 1.0;
  }
  return skeleton;
}

}  // namespace

TEST(InputPlausibility, JointsBeyondTheBoundAreRemovedAndReportedWithTheirDistance) {
  sf::Skeleton skeleton = nearSkeleton();
  skeleton.positions[sf::kLeftHand] = Eigen::Vector3d(1e30, 1e30, 1e30);
  skeleton.positions[sf::kHead] = Eigen::Vector3d(0.0, 6e5, 8e5);  // 1e6 m
  skeleton.positions[sf::kTorso] = Eigen::Vector3d(6.0, 0.0, 8.0);  // exactly 10 m: kept
  skeleton.positions[sf::kRightFoot] = Eigen::Vector3d(1e200, 0.0, 1e200);  // overflows a plain norm
  skeleton.positions[sf::kLeftFoot] = Eigen::Vector3d(NAN, 0.0, 1.0);  // the engine's to count
  skeleton.positions[sf::kNeck] = Eigen::Vector3d(0.0, 0.0, 50.0);
  skeleton.confidences[sf::kNeck] = 0.0;  // not a measurement: removed, not reported

  const std::vector<sf::FarJoint> refused = sf::refuseFarJoints(&skeleton, 10.0);
  ASSERT_EQ(refused.size(), 3u);
  EXPECT_EQ(refused[0].joint, sf::kHead);
  EXPECT_DOUBLE_EQ(refused[0].distance, 1e6);
  EXPECT_EQ(refused[1].joint, sf::kLeftHand);
  EXPECT_NEAR(refused[1].distance / 1e30, std::sqrt(3.0), 1e-12);
  EXPECT_EQ(refused[2].joint, sf::kRightFoot);
  EXPECT_NEAR(refused[2].distance / 1e200, std::sqrt(2.0), 1e-12);
  for (int joint : {sf::kHead, sf::kLeftHand, sf::kRightFoot, sf::kNeck}) {
    EXPECT_EQ(skeleton.confidences[joint], 0.0) << sf::jointName(joint);
    EXPECT_EQ(skeleton.positions[joint], Eigen::Vector3d::Zero()) << sf::jointName(joint);
  }
  EXPECT_EQ(skeleton.positions[sf::kTorso], Eigen::Vector3d(6.0, 0.0, 8.0));
  EXPECT_EQ(skeleton.confidences[sf::kTorso], 1.0);
  EXPECT_TRUE(std::isnan(skeleton.positions[sf::kLeftFoot].x()));
  EXPECT_EQ(skeleton.validJointCount(), sf::kJointCount - 5);  // 4 removed, 1 NaN
  EXPECT_EQ(sf::describeFarJoints({refused[0]}, 10.0), "head at 1e+06 m (over 10 m)");
}

TEST(InputPlausibility, FusedJointsFarFromEverySensorOrNotFiniteAreWithheld) {
  sf::Skeleton fused = nearSkeleton();
  fused.positions[sf::kLeftElbow] = Eigen::Vector3d(0.0, 14.0, 0.0);   // 14 m from A, 10 m from B
  fused.positions[sf::kRightElbow] = Eigen::Vector3d(0.0, 0.0, 12.0);  // 12 and 15.6 m: withheld
  fused.positions[sf::kRightHand] = Eigen::Vector3d(INFINITY, 0.0, 0.0);
  fused.positions[sf::kLeftKnee] = Eigen::Vector3d(0.0, 0.0, 12.0);
  fused.confidences[sf::kLeftKnee] = 0.0;  // not valid: nothing to withhold
  const std::vector<Eigen::Vector3d> sensors = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 4.0, 0.0)};
  const std::vector<sf::FarJoint> withheld = sf::withholdImplausibleJoints(&fused, sensors, 10.0);
  ASSERT_EQ(withheld.size(), 2u);
  EXPECT_EQ(withheld[0].joint, sf::kRightElbow);
  EXPECT_DOUBLE_EQ(withheld[0].distance, 12.0);
  EXPECT_EQ(withheld[1].joint, sf::kRightHand);
  EXPECT_TRUE(std::isinf(withheld[1].distance));
  EXPECT_TRUE(fused.isValid(sf::kLeftElbow));
  EXPECT_FALSE(fused.isValid(sf::kRightElbow));
  EXPECT_FALSE(fused.isValid(sf::kRightHand));
  EXPECT_EQ(fused.validJointCount(), sf::kJointCount - 3);

  // No sensor to compare with: every valid joint is withheld.
  sf::Skeleton alone = nearSkeleton();
  EXPECT_EQ(sf::withholdImplausibleJoints(&alone, {}, 10.0).size(),
            static_cast<size_t>(sf::kJointCount));
}

TEST(InputPlausibility, AFrameIsCheckedAgainstTheSensorsThatSawThePersonElseThosePresent) {
  const sf::CameraIntrinsics intrinsics{285.0, 285.0, 159.5, 119.5, 320, 240};
  auto sensorAt = [&](const Eigen::Vector3d& position, bool has_skeleton) {
    sf::SensorFrame frame;
    frame.present = true;
    frame.camera = sf::PinholeCamera::lookingAt(intrinsics, position, Eigen::Vector3d::Zero(),
                                                Eigen::Vector3d::UnitZ());
    frame.users.resize(2);  // a user segmented without a skeleton, and one maybe with
    frame.users[1].has_skeleton = has_skeleton;
    return frame;
  };
  std::vector<sf::SensorFrame> inputs = {sensorAt({3.0, 0.0, 1.0}, false), sf::SensorFrame(),
                                         sensorAt({0.0, 3.0, 1.0}, true)};
  std::vector<Eigen::Vector3d> positions = sf::observingSensorPositions(inputs);
  ASSERT_EQ(positions.size(), 1u);
  EXPECT_NEAR((positions[0] - Eigen::Vector3d(0.0, 3.0, 1.0)).norm(), 0.0, 1e-9);
  inputs[2].users[1].has_skeleton = false;  // nobody sees the person: the two present (not the absent one)
  positions = sf::observingSensorPositions(inputs);
  ASSERT_EQ(positions.size(), 2u);
  EXPECT_NEAR((positions[0] - Eigen::Vector3d(3.0, 0.0, 1.0)).norm(), 0.0, 1e-9);
  // A sensor without masks has no intrinsics; its skeleton counts by its pose all the same.
  inputs[2].users[1].has_skeleton = true;
  inputs[2].camera = sf::PinholeCamera(sf::CameraIntrinsics(), inputs[2].camera.worldToCamera());
  positions = sf::observingSensorPositions(inputs);
  ASSERT_EQ(positions.size(), 1u);
  EXPECT_NEAR((positions[0] - Eigen::Vector3d(0.0, 3.0, 1.0)).norm(), 0.0, 1e-9);
}
