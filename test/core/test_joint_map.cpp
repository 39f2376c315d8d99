// Tests of applying a joint map (core/joint_map.h): averages and confidences worked by hand.
#include <gtest/gtest.h>

#include "skeleton_fusion/core/joint_map.h"

using namespace skeleton_fusion::core;

namespace {

// Four source joints A B C D; head = A, neck = mean(B, C), torso = mean(A, B, C, D), every
// other joint = D, right_foot never given.
JointMap fourJointMap(JointConfidenceRule rule) {
  JointMap map;
  map.source_joints = {"A", "B", "C", "D"};
  map.confidence = rule;
  for (int joint = 0; joint < kJointCount; ++joint) map.sources[joint] = {3};
  map.sources[kHead] = {0};
  map.sources[kNeck] = {1, 2};
  map.sources[kTorso] = {0, 1, 2, 3};
  map.sources[kRightFoot] = {};
  return map;
}

const std::vector<Eigen::Vector3d> kPositions = {
    {1.0, 2.0, 3.0}, {0.0, 0.0, 1.0}, {2.0, 0.0, 0.0}, {-1.0, 4.0, 2.0}};

}  // namespace

TEST(JointMap, AveragesTheSourcesOfEachJoint) {
  const Skeleton skeleton = applyJointMap(fourJointMap(JointConfidenceRule::kMin), kPositions,
                                          {1.0, 0.5, 0.8, 1.0});
  EXPECT_TRUE(skeleton.positions[kHead].isApprox(Eigen::Vector3d(1.0, 2.0, 3.0)));
  EXPECT_DOUBLE_EQ(skeleton.confidences[kHead], 1.0);
  // neck = ((0,0,1) + (2,0,0)) / 2; min(0.5, 0.8)
  EXPECT_TRUE(skeleton.positions[kNeck].isApprox(Eigen::Vector3d(1.0, 0.0, 0.5)));
  EXPECT_DOUBLE_EQ(skeleton.confidences[kNeck], 0.5);
  // torso = (1+0+2-1, 2+0+0+4, 3+1+0+2) / 4 = (0.5, 1.5, 1.5)
  EXPECT_TRUE(skeleton.positions[kTorso].isApprox(Eigen::Vector3d(0.5, 1.5, 1.5)));
  EXPECT_DOUBLE_EQ(skeleton.confidences[kTorso], 0.5);
  EXPECT_TRUE(skeleton.positions[kLeftKnee].isApprox(Eigen::Vector3d(-1.0, 4.0, 2.0)));
  // A joint without sources is never given.
  EXPECT_EQ(skeleton.confidences[kRightFoot], 0.0);
  EXPECT_FALSE(skeleton.isValid(kRightFoot));
}

TEST(JointMap, MinRuleLeavesOutAJointWithAMissingSource) {
  // C missing (confidence 0): neck and torso lose it.
  const Skeleton skeleton = applyJointMap(fourJointMap(JointConfidenceRule::kMin), kPositions,
                                          {1.0, 1.0, 0.0, 1.0});
  EXPECT_FALSE(skeleton.isValid(kNeck));
  EXPECT_TRUE(skeleton.positions[kNeck].isZero());  // as Skeleton() leaves it
  EXPECT_FALSE(skeleton.isValid(kTorso));
  EXPECT_TRUE(skeleton.isValid(kHead));
}

TEST(JointMap, MeanRuleAveragesTheValidSourcesAndScalesTheConfidence) {
  // C missing: neck = B alone at confidence (1 + 0) / 2; torso = mean(A, B, D) at 3/4.
  const Skeleton skeleton = applyJointMap(fourJointMap(JointConfidenceRule::kMean), kPositions,
                                          {1.0, 1.0, 0.0, 1.0});
  EXPECT_TRUE(skeleton.positions[kNeck].isApprox(Eigen::Vector3d(0.0, 0.0, 1.0)));
  EXPECT_DOUBLE_EQ(skeleton.confidences[kNeck], 0.5);
  // (1+0-1, 2+0+4, 3+1+2) / 3 = (0, 2, 2)
  EXPECT_TRUE(skeleton.positions[kTorso].isApprox(Eigen::Vector3d(0.0, 2.0, 2.0)));
  EXPECT_DOUBLE_EQ(skeleton.confidences[kTorso], 0.75);
}

TEST(JointMap, NonFiniteSourcesAreNotValidAndConfidencesAreClamped) {
  std::vector<Eigen::Vector3d> positions = kPositions;
  positions[1] = Eigen::Vector3d(std::nan(""), 0.0, 0.0);
  const Skeleton skeleton = applyJointMap(fourJointMap(JointConfidenceRule::kMean), positions,
                                          {2.0, 1.0, 1.0, 1.0});
  EXPECT_DOUBLE_EQ(skeleton.confidences[kHead], 1.0);  // 2 counts as 1
  EXPECT_TRUE(skeleton.positions[kNeck].isApprox(Eigen::Vector3d(2.0, 0.0, 0.0)));  // C alone
  EXPECT_DOUBLE_EQ(skeleton.confidences[kNeck], 0.5);
  EXPECT_TRUE(skeleton.positions[kNeck].allFinite());
}

TEST(JointMap, EveryConfidenceOneWithoutConfidences) {
  const Skeleton skeleton = applyJointMap(fourJointMap(JointConfidenceRule::kMin), kPositions);
  EXPECT_EQ(skeleton.validJointCount(), kJointCount - 1);  // all but right_foot
}

TEST(JointMap, WrongSizesAreRefusedNamingThem) {
  try {
    applyJointMap(fourJointMap(JointConfidenceRule::kMin), kPositions, {1.0, 1.0});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("2 confidences for a joint map of 4"), std::string::npos)
        << error.what();
  }
}

TEST(JointMap, SourceIndexByName) {
  const JointMap map = fourJointMap(JointConfidenceRule::kMin);
  EXPECT_EQ(map.sourceIndex("C"), 2);
  EXPECT_EQ(map.sourceIndex("E"), -1);
  EXPECT_EQ(jointConfidenceRuleName(JointConfidenceRule::kMean), "mean");
}
