#include <gtest/gtest.h>

#include "skeleton_fusion/core/labelling_cues.h"
#include "synthetic_scene.h"

using namespace skeleton_fusion::core;

namespace {

// A sensor `distance` m from the torso, `angle` degrees round from the skeleton's facing
// (0: in front, 180: behind), at torso height.
Eigen::Vector3d sensorAt(const Skeleton& skeleton, double angle, double distance = 3.0) {
  const Eigen::Vector3d facing = facingDirection(skeleton);
  const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(facing);
  const double radians = angle * M_PI / 180.0;
  return skeleton.positions[kTorso] +
         distance * (std::cos(radians) * facing + std::sin(radians) * left);
}

// Both knees pushed `forward` m along the facing (negative: backward).
Skeleton withKneesBent(const Skeleton& skeleton, double forward) {
  Skeleton bent = skeleton;
  const Eigen::Vector3d facing = facingDirection(skeleton);
  bent.positions[kLeftKnee] += forward * facing;
  bent.positions[kRightKnee] += forward * facing;
  return bent;
}

LabellingCueParams backViewsOnly() {
  LabellingCueParams params;
  params.knee_flexion = 0.0;
  params.trunk_lean = 0.0;
  return params;
}

// The neck, head, shoulders, elbows and hands moved `forward` m along the facing: a trunk bent
// forward (negative: leaning back).
Skeleton withTrunkBent(const Skeleton& skeleton, double forward) {
  Skeleton bent = skeleton;
  const Eigen::Vector3d shift = forward * facingDirection(skeleton);
  for (int joint : {kHead, kNeck, kLeftShoulder, kRightShoulder, kLeftElbow, kRightElbow,
                    kLeftHand, kRightHand}) {
    bent.positions[joint] += shift;
  }
  return bent;
}

}  // namespace

TEST(LabellingCues, ABackViewIsAReferenceAndAFrontOrSideViewIsNot) {
  const Skeleton person = walkingSkeleton(0.0);
  LabellingCues cues(backViewsOnly());
  // 150 degrees round is beyond the 120-degree back-view angle; 100 and 0 are not.
  cues.findReferences({&person, &person, &person},
                      {sensorAt(person, 150.0), sensorAt(person, 100.0), sensorAt(person, 0.0)});
  ASSERT_EQ(cues.references().size(), 1u);
  EXPECT_TRUE(labelledLike(cues.references()[0], person));
  EXPECT_EQ(cues.counts().back_views, 1);
  LabellingCueParams off = backViewsOnly();
  off.back_view_angle = 180.0;
  LabellingCues no_cue(off);
  no_cue.findReferences({&person}, {sensorAt(person, 170.0)});
  EXPECT_TRUE(no_cue.references().empty());
}

TEST(LabellingCues, KneesBentForwardKeepTheLabellingAndBackwardMirrorIt) {
  const Skeleton person = walkingSkeleton(0.0);
  const Skeleton bent = withKneesBent(person, 0.10);
  ASSERT_GT(kneeFlexion(bent), 0.04);
  // Mirrored, the skeleton faces the other way: its knees bend backward.
  const Skeleton bent_backward = mirrored(bent);
  ASSERT_LT(kneeFlexion(bent_backward), -0.04);
  LabellingCues cues;  // knee_flexion 0.04 m, side-on within 60 degrees of square
  cues.findReferences({&bent, &bent_backward, &bent},
                      {sensorAt(bent, 20.0), sensorAt(bent_backward, -20.0), sensorAt(bent, 80.0)});
  ASSERT_EQ(cues.references().size(), 2u);  // the third is seen side-on
  EXPECT_TRUE(labelledLike(cues.references()[0], bent));
  EXPECT_FALSE(labelledLike(cues.references()[1], bent_backward));
  EXPECT_TRUE(labelledLike(cues.references()[1], bent));
  EXPECT_EQ(cues.counts().bent_knee_views, 2);
}

TEST(LabellingCues, ATrunkBentForwardKeepsTheLabellingAndBentBackMirrorsIt) {
  const Skeleton person = walkingSkeleton(0.0);
  const Skeleton bent = withTrunkBent(person, 0.35);
  // By hand: the neck 0.35 m further along the facing, the hips unmoved; mirrored, the facing
  // turns round and so does the lean.
  EXPECT_NEAR(trunkLean(bent) - trunkLean(person), 0.35, 1e-9);
  const Skeleton bent_back = mirrored(bent);
  EXPECT_NEAR(trunkLean(bent_back), -trunkLean(bent), 1e-9);
  ASSERT_LT(std::abs(trunkLean(person)), 0.1) << "the walker is upright";

  LabellingCueParams trunk_only;
  trunk_only.knee_flexion = 0.0;  // trunk_lean 0.25 m
  LabellingCues cues(trunk_only);
  cues.findReferences({&bent, &bent_back, &person, &bent},
                      {sensorAt(bent, 20.0), sensorAt(bent_back, -20.0), sensorAt(person, 0.0),
                       sensorAt(bent, 80.0)});
  ASSERT_EQ(cues.references().size(), 2u);  // the upright one says nothing, the fourth is side-on
  EXPECT_TRUE(labelledLike(cues.references()[0], bent));
  EXPECT_TRUE(labelledLike(cues.references()[1], bent)) << "the one bent back is mirrored";
  EXPECT_EQ(cues.counts().bent_trunk_views, 2);

  // Knees bent backward under a trunk bent forward: the cues disagree, neither is taken; both
  // forward: one reference.
  LabellingCues both;  // knee_flexion 0.04 m, trunk_lean 0.25 m
  const Skeleton disagreeing = withKneesBent(bent, -0.25);
  ASSERT_LT(kneeFlexion(disagreeing), -0.04);
  both.findReferences({&disagreeing}, {sensorAt(disagreeing, 10.0)});
  EXPECT_TRUE(both.references().empty());
  const Skeleton agreeing = withKneesBent(bent, 0.15);
  both.findReferences({&agreeing}, {sensorAt(agreeing, 10.0)});
  ASSERT_EQ(both.references().size(), 1u);
  EXPECT_TRUE(labelledLike(both.references()[0], agreeing));

  LabellingCueParams off = trunk_only;
  off.trunk_lean = 0.0;
  LabellingCues no_cue(off);
  no_cue.findReferences({&bent_back}, {sensorAt(bent_back, 0.0)});
  EXPECT_TRUE(no_cue.references().empty());
}

TEST(LabellingCues, VotesDecayAndMirrorALabellingOnTheFifthFrameOfOneBackView) {
  const Skeleton person = walkingSkeleton(0.0);
  LabellingCues cues(backViewsOnly());
  const Skeleton swapped = mirrored(person);
  // One vote a frame, decayed by 0.8: 1, 1.8, 2.44, 2.952, 3.3616 > 3.
  for (int frame = 1; frame <= 5; ++frame) {
    cues.findReferences({&person}, {sensorAt(person, 180.0)});
    EXPECT_EQ(cues.contradicts(swapped), frame == 5) << "frame " << frame;
  }
  EXPECT_EQ(cues.counts().relabellings, 1);
  // Votes in favour cancel votes against: agreeing frames never mirror.
  for (int frame = 0; frame < 20; ++frame) {
    cues.findReferences({&person}, {sensorAt(person, 180.0)});
    EXPECT_FALSE(cues.contradicts(person));
  }
}

TEST(LabellingCues, AHypothesisPaysPerReferenceItIsLabelledAgainst) {
  const Skeleton person = walkingSkeleton(0.0);
  LabellingCueParams params = backViewsOnly();
  params.labelling_cost = 7.0;
  LabellingCues cues(params);
  cues.findReferences({&person, &person}, {sensorAt(person, 160.0), sensorAt(person, -160.0)});
  ASSERT_EQ(cues.references().size(), 2u);
  EXPECT_DOUBLE_EQ(cues.cost(person), 0.0);
  EXPECT_DOUBLE_EQ(cues.cost(mirrored(person)), 14.0);
}

TEST(LabellingCues, OneSensorsKneeBiasIsOutvotedWhenKneesAreJudgedOnTheConsensus) {
  // Straight legs seen from the front by three sensors; the third places its knees 0.10 m
  // behind the hip-foot line (a constant NiTE bias, not a bent knee).
  Skeleton straight = walkingSkeleton(0.0);
  for (int leg : {0, 1}) {
    const int hip = leg == 0 ? kLeftHip : kRightHip;
    const int knee = leg == 0 ? kLeftKnee : kRightKnee;
    const int foot = leg == 0 ? kLeftFoot : kRightFoot;
    straight.positions[knee] = 0.5 * (straight.positions[hip] + straight.positions[foot]);
  }
  ASSERT_NEAR(kneeFlexion(straight), 0.0, 1e-9);
  const Skeleton biased = withKneesBent(straight, -0.10);
  ASSERT_LT(kneeFlexion(biased), -0.04);
  const std::vector<const Skeleton*> skeletons = {&straight, &straight, &biased};
  const std::vector<Eigen::Vector3d> positions = {sensorAt(straight, 0.0), sensorAt(straight, 30.0),
                                                  sensorAt(straight, -30.0)};
  LabellingCueParams params;
  params.knees_of_consensus = 0.0;
  LabellingCues each(params);
  each.findReferences(skeletons, positions, &straight);
  ASSERT_EQ(each.references().size(), 1u);  // the biased view says "mirrored"
  EXPECT_FALSE(labelledLike(each.references()[0], biased));
  LabellingCues consensus;  // knees_of_consensus 1: the mean's knees are 0.033 m back, within 0.04
  consensus.findReferences(skeletons, positions, &straight);
  EXPECT_TRUE(consensus.references().empty());
  // Without a labelling to follow there is no consensus yet: each view is judged.
  consensus.findReferences(skeletons, positions, nullptr);
  EXPECT_EQ(consensus.references().size(), 1u);
}
