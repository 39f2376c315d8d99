#include <gtest/gtest.h>

#include "skeleton_fusion/core/pinhole_camera.h"

using namespace skeleton_fusion::core;

namespace {
CameraIntrinsics xtionVga() {
  CameraIntrinsics intrinsics;
  intrinsics.fx = intrinsics.fy = 570.0;
  intrinsics.cx = 319.5;
  intrinsics.cy = 239.5;
  intrinsics.width = 640;
  intrinsics.height = 480;
  return intrinsics;
}
}  // namespace

TEST(PinholeCamera, ProjectsAsComputedByHand) {
  const PinholeCamera camera(xtionVga(), Eigen::Isometry3d::Identity());
  Eigen::Vector2d pixel;
  ASSERT_TRUE(camera.project(Eigen::Vector3d(0.1, -0.2, 2.0), &pixel));
  EXPECT_NEAR(pixel.x(), 570.0 * 0.05 + 319.5, 1e-9);   // 348.0
  EXPECT_NEAR(pixel.y(), 570.0 * -0.1 + 239.5, 1e-9);   // 182.5
  EXPECT_FALSE(camera.project(Eigen::Vector3d(0.0, 0.0, -1.0), &pixel));
}

TEST(PinholeCamera, ScalingKeepsTheFieldOfView) {
  const CameraIntrinsics quarter = xtionVga().scaledTo(160, 120);
  EXPECT_DOUBLE_EQ(quarter.fx, 142.5);
  EXPECT_DOUBLE_EQ(quarter.fy, 142.5);
  EXPECT_DOUBLE_EQ(quarter.cx, 79.5);
  EXPECT_DOUBLE_EQ(quarter.cy, 59.5);
  // A point at the right edge of the VGA image stays at the right edge.
  const PinholeCamera vga(xtionVga(), Eigen::Isometry3d::Identity());
  const PinholeCamera qqvga = vga.scaledTo(160, 120);
  Eigen::Vector2d big, small;
  const Eigen::Vector3d point((639.5 - 319.5) / 570.0 * 2.0, 0.0, 2.0);
  ASSERT_TRUE(vga.project(point, &big));
  ASSERT_TRUE(qqvga.project(point, &small));
  EXPECT_NEAR(big.x(), 639.5, 1e-9);
  EXPECT_NEAR(small.x(), 159.5, 1e-9);
}

TEST(PinholeCamera, FieldOfViewGivesXtionFocalLength) {
  const CameraIntrinsics intrinsics =
      intrinsicsFromFieldOfView(58.0 * M_PI / 180.0, 45.0 * M_PI / 180.0, 640, 480);
  EXPECT_NEAR(intrinsics.fx, 320.0 / std::tan(29.0 * M_PI / 180.0), 1e-9);  // 577.3
  EXPECT_NEAR(intrinsics.fy, 240.0 / std::tan(22.5 * M_PI / 180.0), 1e-9);  // 579.4
}

TEST(PinholeCamera, LookingAtPutsTheTargetOnTheAxisWithYDown) {
  const PinholeCamera camera = PinholeCamera::lookingAt(
      xtionVga(), Eigen::Vector3d(3.0, 0.0, 1.2), Eigen::Vector3d(0.0, 0.0, 1.2));
  Eigen::Vector2d pixel;
  ASSERT_TRUE(camera.project(Eigen::Vector3d(0.0, 0.0, 1.2), &pixel));
  EXPECT_NEAR(pixel.x(), 319.5, 1e-9);
  EXPECT_NEAR(pixel.y(), 239.5, 1e-9);
  EXPECT_NEAR(camera.toCamera(Eigen::Vector3d(0, 0, 1.2)).z(), 3.0, 1e-12);
  // A point above the target appears higher in the image (smaller v).
  ASSERT_TRUE(camera.project(Eigen::Vector3d(0.0, 0.0, 1.7), &pixel));
  EXPECT_LT(pixel.y(), 239.5);
  EXPECT_NEAR((camera.position() - Eigen::Vector3d(3.0, 0.0, 1.2)).norm(), 0.0, 1e-12);
}

TEST(PinholeCamera, ValidationNamesTheBadValue) {
  CameraIntrinsics intrinsics = xtionVga();
  EXPECT_EQ(intrinsics.validationError(), "");
  intrinsics.fx = 0.0;
  EXPECT_NE(intrinsics.validationError().find("fx=0"), std::string::npos);
  intrinsics = xtionVga();
  intrinsics.cx = 900.0;
  EXPECT_NE(intrinsics.validationError().find("cx=900"), std::string::npos);
  intrinsics = xtionVga();
  intrinsics.width = 0;
  EXPECT_NE(intrinsics.validationError().find("0x480"), std::string::npos);
}
