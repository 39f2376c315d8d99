#include <gtest/gtest.h>

#include <cmath>

#include "skeleton_fusion/core/skeleton_model.h"

using namespace skeleton_fusion::core;

TEST(SkeletonModel, JointNamesFollowTheMessageOrder) {
  EXPECT_EQ(jointName(kHead), "head");
  EXPECT_EQ(jointName(kLeftHand), "left_hand");
  EXPECT_EQ(jointName(kRightFoot), "right_foot");
  for (int joint = 0; joint < kJointCount; ++joint) EXPECT_EQ(jointIndex(jointName(joint)), joint);
  EXPECT_EQ(jointIndex("left_toe"), -1);
}

TEST(SkeletonModel, MirroredJointSwapsSidesAndIsAnInvolution) {
  EXPECT_EQ(mirroredJoint(kLeftHand), kRightHand);
  EXPECT_EQ(mirroredJoint(kRightKnee), kLeftKnee);
  EXPECT_EQ(mirroredJoint(kTorso), kTorso);
  for (int joint = 0; joint < kJointCount; ++joint) {
    EXPECT_EQ(mirroredJoint(mirroredJoint(joint)), joint);
    const bool left = jointName(joint).rfind("left_", 0) == 0;
    if (left) {
      EXPECT_EQ(jointName(mirroredJoint(joint)), "right_" + jointName(joint).substr(5));
    }
  }
}

TEST(SkeletonModel, MirroredSkeletonSwapsPositionsAndConfidences) {
  Skeleton skeleton;
  for (int joint = 0; joint < kJointCount; ++joint) {
    skeleton.positions[joint] = Eigen::Vector3d(joint, 2.0 * joint, -joint);
    skeleton.confidences[joint] = 0.05 * joint;
  }
  const Skeleton swapped = mirrored(skeleton);
  EXPECT_EQ(swapped.positions[kLeftElbow], skeleton.positions[kRightElbow]);
  EXPECT_EQ(swapped.positions[kRightFoot], skeleton.positions[kLeftFoot]);
  EXPECT_EQ(swapped.positions[kNeck], skeleton.positions[kNeck]);
  EXPECT_DOUBLE_EQ(swapped.confidences[kLeftHip], skeleton.confidences[kRightHip]);
  const Skeleton back = mirrored(swapped);
  for (int joint = 0; joint < kJointCount; ++joint) {
    EXPECT_EQ(back.positions[joint], skeleton.positions[joint]);
  }
}

TEST(SkeletonModel, ValidityNeedsConfidenceAndFinitePosition) {
  Skeleton skeleton;
  EXPECT_EQ(skeleton.validJointCount(), 0);
  skeleton.confidences.fill(1.0);
  EXPECT_EQ(skeleton.validJointCount(), kJointCount);
  skeleton.positions[kHead].x() = std::nan("");
  skeleton.confidences[kTorso] = 0.0;
  EXPECT_FALSE(skeleton.isValid(kHead));
  EXPECT_FALSE(skeleton.isValid(kTorso));
  EXPECT_EQ(skeleton.validJointCount(), kJointCount - 2);
}

TEST(SkeletonModel, TransformedAndMeanDistance) {
  Skeleton skeleton;
  skeleton.confidences.fill(1.0);
  skeleton.positions[kHead] = Eigen::Vector3d(1, 0, 0);
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  transform.translation() = Eigen::Vector3d(0, 0, 1);
  const Skeleton moved = transformed(skeleton, transform);
  EXPECT_NEAR((moved.positions[kHead] - Eigen::Vector3d(0, 1, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((moved.positions[kTorso] - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-12);
  // 14 joints moved by 1 m, the head by |(1,0,0) - (0,1,1)| = sqrt(3).
  EXPECT_NEAR(meanJointDistance(skeleton, moved), (14.0 + std::sqrt(3.0)) / 15.0, 1e-12);
}

TEST(SkeletonModel, BodyShapesCoverEveryLimbWithTheGivenRadii) {
  BodyRadii radii;
  radii.thigh = 0.2;
  const std::vector<BodyShape> shapes = bodyShapes(radii);
  ASSERT_EQ(shapes.size(), 11u);
  int cylinders = 0, spheres = 0, boxes = 0;
  for (const BodyShape& shape : shapes) {
    cylinders += shape.kind == ShapeKind::kCylinder;
    spheres += shape.kind == ShapeKind::kSphere;
    boxes += shape.kind == ShapeKind::kBox;
    if (shape.kind == ShapeKind::kCylinder && shape.joints[0] == kLeftHip) {
      EXPECT_EQ(shape.joints[1], kLeftKnee);
      EXPECT_DOUBLE_EQ(shape.radius, 0.2);
    }
  }
  EXPECT_EQ(cylinders, 9);
  EXPECT_EQ(spheres, 1);
  EXPECT_EQ(boxes, 1);
}

TEST(SkeletonModel, OrientedLikeUndoesASwap) {
  Skeleton reference;
  reference.confidences.fill(1.0);
  for (int joint = 0; joint < kJointCount; ++joint) {
    const bool left = jointName(joint).rfind("left_", 0) == 0;
    const bool right = jointName(joint).rfind("right_", 0) == 0;
    reference.positions[joint] = Eigen::Vector3d(0.0, left ? 0.2 : right ? -0.2 : 0.0, 0.1 * joint);
  }
  Skeleton noisy = reference;
  noisy.positions[kLeftHand].x() += 0.05;
  const Skeleton swapped = mirrored(noisy);
  EXPECT_EQ(orientedLike(swapped, reference).positions[kLeftHand], noisy.positions[kLeftHand]);
  EXPECT_EQ(orientedLike(noisy, reference).positions[kLeftHand], noisy.positions[kLeftHand]);
}

namespace {

// A person standing at the origin facing +x (z up): left side at +y. Knees bent forward by
// `left_bend` and `right_bend` metres (hip and foot straight below each other).
Skeleton standingFacingX(double left_bend, double right_bend) {
  Skeleton s;
  auto set = [&s](int joint, double x, double y, double z) {
    s.positions[joint] = {x, y, z};
    s.confidences[joint] = 1.0;
  };
  set(kHead, 0, 0, 1.7);
  set(kNeck, 0, 0, 1.5);
  set(kTorso, 0, 0, 1.2);
  set(kLeftShoulder, 0, 0.2, 1.45);
  set(kRightShoulder, 0, -0.2, 1.45);
  set(kLeftElbow, 0, 0.25, 1.15);
  set(kRightElbow, 0, -0.25, 1.15);
  set(kLeftHand, 0, 0.25, 0.9);
  set(kRightHand, 0, -0.25, 0.9);
  set(kLeftHip, 0, 0.1, 0.9);
  set(kRightHip, 0, -0.1, 0.9);
  set(kLeftKnee, left_bend, 0.1, 0.5);
  set(kRightKnee, right_bend, -0.1, 0.5);
  set(kLeftFoot, 0, 0.1, 0.08);
  set(kRightFoot, 0, -0.1, 0.08);
  return s;
}

}  // namespace

TEST(SkeletonModel, FacingFollowsTheLabelsAndKneesBendForward) {
  const Skeleton person = standingFacingX(0.08, 0.05);
  EXPECT_NEAR((facingDirection(person) - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((facingDirection(mirrored(person)) + Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  // The less bent knee, 5 cm forward; mirrored, the same knees point backward.
  EXPECT_NEAR(kneeFlexion(person), 0.05, 1e-12);
  EXPECT_NEAR(kneeFlexion(mirrored(person)), -0.05, 1e-12);
  // One knee forward and one backward: no verdict. A missing foot: none either.
  EXPECT_EQ(kneeFlexion(standingFacingX(0.08, -0.05)), 0.0);
  Skeleton footless = person;
  footless.confidences[kLeftFoot] = 0.0;
  EXPECT_EQ(kneeFlexion(footless), 0.0);
  EXPECT_TRUE(labelledLike(person, person));
  EXPECT_FALSE(labelledLike(mirrored(person), person));
}
