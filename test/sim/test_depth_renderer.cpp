#include <gtest/gtest.h>

#include <cmath>

#include "skeleton_fusion/sim/depth_renderer.h"

using namespace skeleton_fusion;
using namespace skeleton_fusion::sim;

namespace {
core::PinholeCamera camera() {
  core::CameraIntrinsics k;
  k.fx = k.fy = 285.0;
  k.cx = 159.5;
  k.cy = 119.5;
  k.width = 320;
  k.height = 240;
  return core::PinholeCamera(k, Eigen::Isometry3d::Identity());
}

int coveredPixels(const DepthImage& depth) {
  int count = 0;
  for (float z : depth.depth) count += z > 0.0f ? 1 : 0;
  return count;
}
}  // namespace

TEST(DepthRenderer, BallIsADiskAtItsNearSurface) {
  DepthImage depth;
  const Eigen::Vector3d centre(0.0, 0.0, 2.0);
  renderDepth({Capsule{centre, centre, 0.1}}, camera(), &depth);
  // The ray through the centre meets the ball at z = 2 - 0.1.
  EXPECT_NEAR(depth.at(160, 120), 1.9, 2e-3);  // pixel 160 is 0.5 px off the axis
  const double radius_px = 285.0 * 0.1 / std::sqrt(4.0 - 0.01);
  EXPECT_NEAR(coveredPixels(depth), M_PI * radius_px * radius_px, 0.03 * M_PI * radius_px * radius_px);
}

TEST(DepthRenderer, SideOnCapsuleIsARectangleWithRoundEnds) {
  DepthImage depth;
  renderDepth({Capsule{{-0.3, 0.0, 2.5}, {0.3, 0.0, 2.5}, 0.05}}, camera(), &depth);
  // Centre of the cylinder part: depth 2.45.
  EXPECT_NEAR(depth.at(159, 120), 2.45, 2e-3);
  // Rectangle 0.6 x 0.1 m plus two half disks of 0.05 m, at 2.5 m: 882 pixels. The band is
  // 11.4 pixels tall, centred between two rows: 12 rows of pixel centres, so up to 5 % more.
  const double scale = 285.0 / 2.5;
  const double expected = (0.6 * 0.1 + M_PI * 0.05 * 0.05) * scale * scale;
  EXPECT_NEAR(coveredPixels(depth), expected, 0.07 * expected);
}

TEST(DepthRenderer, NearerSurfaceWinsTheZBuffer) {
  DepthImage depth;
  const Capsule far{{-0.3, 0.0, 3.0}, {0.3, 0.0, 3.0}, 0.1};
  const Capsule near{{0.0, -0.3, 2.0}, {0.0, 0.3, 2.0}, 0.05};
  renderDepth({far, near}, camera(), &depth);
  EXPECT_NEAR(depth.at(160, 120), 1.95, 2e-3);
  renderDepth({near, far}, camera(), &depth);  // order does not matter
  EXPECT_NEAR(depth.at(160, 120), 1.95, 2e-3);
  // Beside the near one, the far one shows.
  EXPECT_NEAR(depth.at(160 + 20, 120), 2.9, 5e-3);
}

TEST(DepthRenderer, BehindTheCameraNothingAndMissesAreNegative) {
  DepthImage depth;
  renderDepth({Capsule{{0, 0, -2.0}, {0, 0.3, -2.0}, 0.1}}, camera(), &depth);
  EXPECT_EQ(coveredPixels(depth), 0);
  EXPECT_LT(rayCapsuleDepth({1.0, 0.0, 1.0}, Capsule{{0, 0, 2}, {0, 0.2, 2}, 0.1}), 0.0);
}
