#include <gtest/gtest.h>

#include <cmath>

#include "skeleton_fusion/ros/conversions.h"

namespace sf = skeleton_fusion;

TEST(Conversions, SkeletonRoundTrip) {
  sf::core::Skeleton skeleton;
  for (int joint = 0; joint < sf::core::kJointCount; ++joint) {
    skeleton.positions[joint] = Eigen::Vector3d(joint, -joint, 0.5 * joint);
    skeleton.confidences[joint] = joint / 15.0;
  }
  const sf::Skeleton msg = sf::toMsg(skeleton, 7);
  EXPECT_EQ(msg.user_id, 7);
  EXPECT_DOUBLE_EQ(msg.positions[sf::Skeleton::LEFT_HAND].x, 5.0);
  EXPECT_FLOAT_EQ(msg.confidences[sf::Skeleton::RIGHT_FOOT], 14.0f / 15.0f);
  const sf::core::Skeleton back = sf::fromMsg(msg);
  for (int joint = 0; joint < sf::core::kJointCount; ++joint) {
    EXPECT_EQ(back.positions[joint], skeleton.positions[joint]);
    EXPECT_NEAR(back.confidences[joint], skeleton.confidences[joint], 1e-6);
  }
  // The message constants and the core's joint order agree.
  EXPECT_EQ(sf::Skeleton::RIGHT_SHOULDER, sf::core::kRightShoulder);
  EXPECT_EQ(sf::Skeleton::JOINT_COUNT, sf::core::kJointCount);
}

TEST(Conversions, CameraInfoWithZerosIsRefusedByName) {
  sensor_msgs::CameraInfo info;
  info.header.frame_id = "xtion1_depth_optical_frame";
  info.width = 320;
  info.height = 240;
  info.K = {285.0, 0.0, 159.5, 0.0, 285.0, 119.5, 0.0, 0.0, 1.0};
  const sf::core::CameraIntrinsics intrinsics = sf::intrinsicsFromCameraInfo(info);
  EXPECT_DOUBLE_EQ(intrinsics.fx, 285.0);
  EXPECT_DOUBLE_EQ(intrinsics.cy, 119.5);
  info.K[0] = 0.0;
  try {
    sf::intrinsicsFromCameraInfo(info);
    FAIL() << "fx = 0 was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("fx=0"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("xtion1_depth_optical_frame"), std::string::npos);
  }
}

TEST(Conversions, LabelImageBecomesOneUsersMask) {
  sensor_msgs::Image image;
  image.encoding = "mono8";
  image.width = 3;
  image.height = 2;
  image.step = 4;
  image.data = {0, 2, 2, 0, 1, 2, 0, 0};
  const sf::core::BinaryMask mask = sf::maskFromLabelImage(image, 2);
  EXPECT_EQ(mask.area(), 3);
  EXPECT_EQ(mask.at(1, 1), 1);
  image.encoding = "rgb8";
  try {
    sf::maskFromLabelImage(image, 2);
    FAIL() << "rgb8 was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("rgb8"), std::string::npos);
  }
  image.encoding = "mono8";
  image.data.resize(5);
  EXPECT_THROW(sf::maskFromLabelImage(image, 2), std::invalid_argument);
}

TEST(Conversions, TransformMessageBecomesAnIsometry) {
  geometry_msgs::Transform msg;
  msg.translation.x = 1.0;
  msg.rotation.z = std::sin(M_PI / 4);
  msg.rotation.w = std::cos(M_PI / 4);  // 90 degrees about z
  const Eigen::Isometry3d transform = sf::fromMsg(msg);
  EXPECT_NEAR((transform * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 1, 0)).norm(), 0.0, 1e-12);
}
