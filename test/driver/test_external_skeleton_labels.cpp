// External skeletons get the label of the depth mask's user under their joints.
#include <gtest/gtest.h>

#include "skeleton_fusion/driver/external_skeleton_labels.h"

using namespace skeleton_fusion;

namespace {

// 20 x 10 pixels: label 3 on columns 0-9, label 1 on columns 10-19, background on row 0.
std::vector<uint16_t> twoUsers() {
  std::vector<uint16_t> labels(200, 0);
  for (int row = 1; row < 10; ++row) {
    for (int column = 0; column < 20; ++column) labels[row * 20 + column] = column < 10 ? 3 : 1;
  }
  return labels;
}

core::CameraIntrinsics intrinsics() {
  core::CameraIntrinsics k;
  k.fx = k.fy = 10.0;
  k.cx = 9.5;
  k.cy = 4.5;
  k.width = 20;
  k.height = 10;
  return k;
}

// Every joint at depth 2 m, projected onto column `column` and rows 2..(2 + joints - 1) % 8.
core::Skeleton skeletonOnColumn(double column, int joints = core::kJointCount) {
  core::Skeleton skeleton;
  for (int joint = 0; joint < joints; ++joint) {
    const double row = 2 + joint % 8;
    skeleton.positions[joint] = Eigen::Vector3d((column - 9.5) / 10.0 * 2.0, (row - 4.5) / 10.0 * 2.0, 2.0);
    skeleton.confidences[joint] = 1.0;
  }
  return skeleton;
}

}  // namespace

TEST(ExternalSkeletonLabels, EachSkeletonTakesTheLabelUnderItsJoints) {
  const std::vector<uint16_t> ids = driver::maskLabelsOfSkeletons(
      {skeletonOnColumn(14), skeletonOnColumn(3)}, twoUsers(), intrinsics());
  EXPECT_EQ(ids, (std::vector<uint16_t>{1, 3}));
}

TEST(ExternalSkeletonLabels, TooFewJointsOnAUserOrNoneInFrontGiveNoLabel) {
  core::Skeleton behind = skeletonOnColumn(3);
  for (auto& position : behind.positions) position.z() = -2.0;
  core::Skeleton outside = skeletonOnColumn(30);  // beyond the image's right edge
  const std::vector<uint16_t> ids = driver::maskLabelsOfSkeletons(
      {skeletonOnColumn(3, 2), behind, outside}, twoUsers(), intrinsics());
  EXPECT_EQ(ids, (std::vector<uint16_t>{0, 0, 0}));
}

TEST(ExternalSkeletonLabels, ALabelGoesToTheSkeletonWithMostJointsOnIt) {
  // The first has 5 joints on label 3, the second all 15: the second takes it.
  const std::vector<uint16_t> ids = driver::maskLabelsOfSkeletons(
      {skeletonOnColumn(4, 5), skeletonOnColumn(6)}, twoUsers(), intrinsics());
  EXPECT_EQ(ids, (std::vector<uint16_t>{0, 3}));
  // On a tie the first keeps it.
  EXPECT_EQ(driver::maskLabelsOfSkeletons({skeletonOnColumn(4), skeletonOnColumn(6)}, twoUsers(),
                                          intrinsics()),
            (std::vector<uint16_t>{3, 0}));
}
