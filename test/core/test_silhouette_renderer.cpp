#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "skeleton_fusion/core/silhouette_renderer.h"

using namespace skeleton_fusion::core;

namespace {

PinholeCamera vgaCamera(int width = 640, double cx = 319.5) {
  CameraIntrinsics intrinsics;
  intrinsics.fx = intrinsics.fy = 570.0;
  intrinsics.cx = cx;
  intrinsics.cy = 239.5;
  intrinsics.width = width;
  intrinsics.height = 480;
  return PinholeCamera(intrinsics, Eigen::Isometry3d::Identity());
}

Skeleton withJoints(std::initializer_list<std::pair<int, Eigen::Vector3d>> joints) {
  Skeleton skeleton;
  for (const auto& joint : joints) {
    skeleton.positions[joint.first] = joint.second;
    skeleton.confidences[joint.first] = 1.0;
  }
  return skeleton;
}

SilhouetteRenderer oneCylinder(double radius) {
  return SilhouetteRenderer({BodyShape{ShapeKind::kCylinder, {kLeftHip, kLeftKnee, -1, -1}, radius, 0.0}});
}

double relativeError(double value, double expected) { return std::abs(value - expected) / expected; }

}  // namespace

TEST(SilhouetteRenderer, CylinderSideOnCoversTheProjectedRectangle) {
  // Axis 0.4 m long across the view at 3 m, radius 0.05 m.
  const Skeleton skeleton = withJoints({{kLeftHip, {-0.2, 0.013, 3.0}}, {kLeftKnee, {0.2, 0.013, 3.0}}});
  Silhouette silhouette;
  oneCylinder(0.05).render(skeleton, vgaCamera(), &silhouette);
  const double length_px = 0.4 * 570.0 / 3.0;                                 // 76
  const double height_px = 2.0 * 570.0 * 0.05 / std::sqrt(9.0 - 0.05 * 0.05);  // 19.0
  EXPECT_LT(relativeError(silhouette.area(), length_px * height_px), 0.02)
      << "area " << silhouette.area() << " expected " << length_px * height_px;
}

TEST(SilhouetteRenderer, CylinderHeadOnIsItsNearDisk) {
  const Skeleton skeleton = withJoints({{kLeftHip, {0.0, 0.0, 2.0}}, {kLeftKnee, {0.0, 0.0, 2.4}}});
  Silhouette silhouette;
  oneCylinder(0.1).render(skeleton, vgaCamera(), &silhouette);
  const double radius_px = 570.0 * 0.1 / 2.0;  // the near end at 2 m
  EXPECT_LT(relativeError(silhouette.area(), M_PI * radius_px * radius_px), 0.02)
      << "area " << silhouette.area();
}

TEST(SilhouetteRenderer, HeadSphereIsADisk) {
  const SilhouetteRenderer renderer({BodyShape{ShapeKind::kSphere, {kHead, -1, -1, -1}, 0.1, 0.0}});
  Silhouette silhouette;
  renderer.render(withJoints({{kHead, {0.0, 0.0, 2.0}}}), vgaCamera(), &silhouette);
  const double radius_px = 570.0 * 0.1 / std::sqrt(4.0 - 0.01);
  EXPECT_LT(relativeError(silhouette.area(), M_PI * radius_px * radius_px), 0.02);
}

TEST(SilhouetteRenderer, TorsoBoxFacingTheCameraIsItsNearFace) {
  const SilhouetteRenderer renderer(
      {BodyShape{ShapeKind::kBox, {kLeftShoulder, kRightShoulder, kRightHip, kLeftHip}, 0.1, 0.0}});
  const Skeleton skeleton = withJoints({{kLeftShoulder, {0.2, -0.3, 2.0}},
                                        {kRightShoulder, {-0.2, -0.3, 2.0}},
                                        {kRightHip, {-0.2, 0.3, 2.0}},
                                        {kLeftHip, {0.2, 0.3, 2.0}}});
  Silhouette silhouette;
  renderer.render(skeleton, vgaCamera(), &silhouette);
  const double expected = (0.4 * 570.0 / 1.9) * (0.6 * 570.0 / 1.9);  // 120 x 180
  EXPECT_LT(relativeError(silhouette.area(), expected), 0.02) << silhouette.area();
}

TEST(SilhouetteRenderer, BodyBehindTheCameraRendersNothing) {
  Skeleton skeleton;
  skeleton.confidences.fill(1.0);
  for (int joint = 0; joint < kJointCount; ++joint) {
    skeleton.positions[joint] = Eigen::Vector3d(0.01 * joint, 0.05 * joint - 0.4, -2.5);
  }
  Silhouette silhouette;
  SilhouetteRenderer().render(skeleton, vgaCamera(), &silhouette);
  EXPECT_EQ(silhouette.area(), 0);
  // A limb crossing the camera plane is left out rather than drawn wrongly.
  oneCylinder(0.05).render(withJoints({{kLeftHip, {0, 0, -1.0}}, {kLeftKnee, {0, 0, 2.0}}}),
                           vgaCamera(), &silhouette);
  EXPECT_EQ(silhouette.area(), 0);
}

TEST(SilhouetteRenderer, PartlyOutOfViewIsClippedToTheVisiblePart) {
  // The cylinder crosses the left border; a camera twice as wide, shifted, sees all of it.
  const Skeleton skeleton = withJoints({{kLeftHip, {-1.9, 0.013, 3.0}}, {kLeftKnee, {-1.5, 0.013, 3.0}}});
  Silhouette clipped, whole;
  oneCylinder(0.05).render(skeleton, vgaCamera(), &clipped);
  oneCylinder(0.05).render(skeleton, vgaCamera(1280, 319.5 + 640.0), &whole);
  const BinaryMask whole_mask = whole.toMask();
  int visible_part = 0;
  for (int y = 0; y < 480; ++y) {
    for (int x = 640; x < 1280; ++x) visible_part += whole_mask.at(x, y);
  }
  EXPECT_GT(visible_part, 0);
  EXPECT_LT(visible_part, whole.area());
  EXPECT_EQ(clipped.area(), visible_part);
  // 35 of its 76 columns are inside the image, plus the visible end cap, seen at
  // atan(1.5 / 3) off-axis: 570 * 0.05 * sin(26.6 deg) / 3 = 4.2 columns more.
  const double cap_px = 570.0 * 0.05 * std::sin(std::atan(0.5)) / 3.0;
  EXPECT_LT(relativeError(clipped.area(), (35.0 + cap_px) * 19.0), 0.03) << clipped.area();
}

TEST(SilhouetteRenderer, UnionAreaAndOverlapAgreeWithThePixels) {
  // Two overlapping cylinders: the union is counted once.
  const SilhouetteRenderer renderer(
      {BodyShape{ShapeKind::kCylinder, {kLeftHip, kLeftKnee, -1, -1}, 0.06, 0.0},
       BodyShape{ShapeKind::kCylinder, {kRightHip, kRightKnee, -1, -1}, 0.06, 0.0}});
  const Skeleton skeleton = withJoints({{kLeftHip, {-0.3, -0.2, 2.5}}, {kLeftKnee, {0.3, 0.2, 2.5}},
                                        {kRightHip, {-0.3, 0.2, 2.5}}, {kRightKnee, {0.3, -0.2, 2.5}}});
  Silhouette both, first;
  renderer.render(skeleton, vgaCamera(), &both);
  oneCylinder(0.06).render(skeleton, vgaCamera(), &first);
  const BinaryMask mask = both.toMask();
  EXPECT_EQ(both.area(), mask.area());
  EXPECT_GT(both.area(), first.area());
  EXPECT_LT(both.area(), 2 * first.area());

  const unsigned seed = 3;
  std::mt19937 random(seed);
  BinaryMask noise(640, 480);
  for (uint8_t& pixel : noise.pixels) pixel = random() % 2;
  int expected_overlap = 0;
  for (size_t i = 0; i < noise.pixels.size(); ++i) expected_overlap += noise.pixels[i] & mask.pixels[i];
  EXPECT_EQ(both.overlap(RowPrefixCounts(noise)), expected_overlap) << "seed " << seed;
}

TEST(SilhouetteRenderer, InvalidJointDropsOnlyItsShapes) {
  Skeleton skeleton;
  skeleton.confidences.fill(1.0);
  const double heights[kJointCount] = {1.65, 1.48, 1.2, 1.45, 1.2, 0.95, 1.45, 1.2, 0.95,
                                       0.95, 0.5,  0.05, 0.95, 0.5,  0.05};
  const double sides[kJointCount] = {0, 0, 0, 0.18, 0.2, 0.2, -0.18, -0.2, -0.2,
                                     0.1, 0.1, 0.1, -0.1, -0.1, -0.1};
  for (int joint = 0; joint < kJointCount; ++joint) {
    skeleton.positions[joint] = Eigen::Vector3d(-sides[joint], 0.9 - heights[joint], 2.5);
  }
  Silhouette full, without_foot;
  SilhouetteRenderer renderer;
  renderer.render(skeleton, vgaCamera(), &full);
  skeleton.confidences[kLeftFoot] = 0.0;
  renderer.render(skeleton, vgaCamera(), &without_foot);
  // The left shank (0.45 m x 0.11 m at 2.5 m, about 100 x 25 px) disappears.
  const double shank_px = (0.45 * 570 / 2.5) * (0.11 * 570 / 2.5);
  EXPECT_LT(relativeError(full.area() - without_foot.area(), shank_px), 0.15)
      << full.area() << " vs " << without_foot.area();
}

TEST(SilhouetteRenderer, MirroredSkeletonCoversExactlyTheSamePixels) {
  // The fusion engine relies on this to score a mirrored hypothesis without rendering it.
  Skeleton skeleton;
  skeleton.confidences.fill(1.0);
  const unsigned seed = 11;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  const double heights[kJointCount] = {1.65, 1.48, 1.2, 1.45, 1.2, 0.95, 1.45, 1.2, 0.95,
                                       0.95, 0.5,  0.05, 0.95, 0.5,  0.05};
  for (int joint = 0; joint < kJointCount; ++joint) {
    skeleton.positions[joint] =
        Eigen::Vector3d(jitter(random), 0.9 - heights[joint] + jitter(random), 2.5 + jitter(random));
  }
  const SilhouetteRenderer renderer;
  const BinaryMask original = renderer.renderMask(skeleton, vgaCamera());
  const BinaryMask swapped = renderer.renderMask(mirrored(skeleton), vgaCamera());
  EXPECT_GT(original.area(), 5000);
  EXPECT_EQ(xorCount(original, swapped), 0) << "seed " << seed;
}
