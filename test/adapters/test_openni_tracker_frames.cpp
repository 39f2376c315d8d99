// openni_tracker's TF frame names and the collection of users' joints into skeletons, with the
// package's config/joint_map_openni.yaml.
#include <gtest/gtest.h>

#include "skeleton_fusion/adapters/openni_tracker_frames.h"
#include "skeleton_fusion/config/joint_map_file.h"
#include "package_data.h"

using namespace skeleton_fusion;
using namespace skeleton_fusion::adapters;

namespace {
const std::string kOpenniMap = test::packageConfigFile("joint_map_openni.yaml");
}

TEST(OpenniTrackerFrames, NumberedJointFramesAreParsed) {
  const core::JointMap map = loadJointMap(kOpenniMap);
  const std::vector<std::string>& names = map.source_joints;
  const auto hand = parseTrackerFrame("left_hand_3", "", names);
  ASSERT_TRUE(hand);
  EXPECT_EQ(names[hand->source_joint], "left_hand");
  EXPECT_EQ(hand->user_id, 3);
  const auto foot = parseTrackerFrame("/xtion1/right_foot_12", "xtion1/", names);
  ASSERT_TRUE(foot);
  EXPECT_EQ(names[foot->source_joint], "right_foot");
  EXPECT_EQ(foot->user_id, 12);
  EXPECT_TRUE(parseTrackerFrame("xtion1/head_1", "/xtion1/", names));
}

TEST(OpenniTrackerFrames, OtherFramesAreNotJoints) {
  const std::vector<std::string> names = loadJointMap(kOpenniMap).source_joints;
  EXPECT_FALSE(parseTrackerFrame("xtion2/head_1", "xtion1/", names));  // another sensor
  EXPECT_FALSE(parseTrackerFrame("head", "", names));       // openni_tracker's default user
  EXPECT_FALSE(parseTrackerFrame("head_0", "", names));     // no user 0
  EXPECT_FALSE(parseTrackerFrame("head_65536", "", names));
  EXPECT_FALSE(parseTrackerFrame("head_", "", names));
  EXPECT_FALSE(parseTrackerFrame("left_hand_x", "", names));
  EXPECT_FALSE(parseTrackerFrame("left_toe_1", "", names));
  EXPECT_FALSE(parseTrackerFrame("openni_depth_frame", "", names));
}

TEST(OpenniTrackerFrames, FreshUsersAreSkeletonsAndStaleOnesAreLeftOut) {
  const core::JointMap map = loadJointMap(kOpenniMap);
  TrackerFrameCollector collector(map.sourceCount());
  for (int joint = 0; joint < map.sourceCount(); ++joint) {
    collector.add({joint, 1}, Eigen::Vector3d(2.0, joint / 10.0, 1.0), 10.0);
  }
  collector.add({0, 2}, Eigen::Vector3d(3.0, 0.0, 1.7), 9.0);  // user 2: one head, older

  auto skeletons = collector.skeletons(map, 10.05, 0.5);
  ASSERT_EQ(skeletons.size(), 1u);  // user 2's head is 1.05 s old
  EXPECT_EQ(skeletons[0].user_id, 1);
  EXPECT_DOUBLE_EQ(skeletons[0].newest_stamp, 10.0);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    EXPECT_EQ(skeletons[0].skeleton.confidences[joint], 1.0);
    // The identity map: the frame of joint j is joint j.
    EXPECT_DOUBLE_EQ(skeletons[0].skeleton.positions[joint].y(), joint / 10.0);
  }

  // Only the torso is updated: the other joints go stale one by one.
  const int torso = map.sourceIndex("torso");
  collector.add({torso, 1}, Eigen::Vector3d(2.5, 0.0, 1.0), 10.5);
  collector.add({torso, 1}, Eigen::Vector3d(9.0, 9.0, 9.0), 10.2);  // older: ignored
  skeletons = collector.skeletons(map, 10.9, 0.5);
  ASSERT_EQ(skeletons.size(), 1u);
  EXPECT_DOUBLE_EQ(skeletons[0].newest_stamp, 10.5);
  EXPECT_EQ(skeletons[0].skeleton.confidences[core::kTorso], 1.0);
  EXPECT_DOUBLE_EQ(skeletons[0].skeleton.positions[core::kTorso].x(), 2.5);
  EXPECT_EQ(skeletons[0].skeleton.confidences[core::kHead], 0.0);
  EXPECT_EQ(skeletons[0].skeleton.confidences[core::kLeftHand], 0.0);

  EXPECT_TRUE(collector.skeletons(map, 12.0, 0.5).empty());
  // A user left out is forgotten: an old joint of it does not bring the others back.
  collector.add({0, 1}, Eigen::Vector3d(1.0, 1.0, 1.0), 12.0);
  skeletons = collector.skeletons(map, 12.0, 0.5);
  ASSERT_EQ(skeletons.size(), 1u);
  EXPECT_EQ(skeletons[0].skeleton.validJointCount(), 1);
}
