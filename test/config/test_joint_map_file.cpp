// Tests of the joint map files (config/joint_map_file.h): the shipped maps, and malformed maps
// refused with the file, line and key named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "skeleton_fusion/config/joint_map_file.h"

using namespace skeleton_fusion;
using namespace skeleton_fusion::core;

namespace {

std::string configFile(const std::string& name) {
  return std::string(SKELETON_FUSION_SOURCE_DIR) + "/config/" + name;
}

// A small valid map: three sources, every joint from one of them.
std::string smallMap() {
  return "source_joints: [P, Q, R]\n"      // line 1
         "confidence: mean\n"              // 2
         "joints:\n"                       // 3
         "  head: [P]\n"                   // 4
         "  neck: [P, Q]\n"                // 5
         "  torso: Q\n"                    // 6
         "  left_shoulder: [R]\n"          // 7
         "  left_elbow: [R]\n"             // 8
         "  left_hand: [R]\n"              // 9
         "  right_shoulder: [R]\n"         // 10
         "  right_elbow: [R]\n"            // 11
         "  right_hand: [R]\n"             // 12
         "  left_hip: []\n"                // 13
         "  left_knee: [R]\n"              // 14
         "  left_foot: [R]\n"              // 15
         "  right_hip: [R]\n"              // 16
         "  right_knee: [R]\n"             // 17
         "  right_foot: [R]\n";            // 18
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The error of parsing `text`, checked for its line, key and cause.
void expectRefused(const std::string& text, int line, const std::string& key,
                   const std::string& cause) {
  try {
    parseJointMap(text, "bad_map.yaml");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const JointMapError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.file(), "bad_map.yaml");
    EXPECT_EQ(error.line(), line) << message;
    EXPECT_EQ(error.key(), key) << message;
    EXPECT_NE(message.find(cause), std::string::npos) << "no '" << cause << "' in: " << message;
    if (line > 0) {
      EXPECT_EQ(message.rfind("bad_map.yaml:" + std::to_string(line) + ": ", 0), 0u) << message;
    }
  }
}

}  // namespace

TEST(JointMapFile, SmallMapResolvesNamesToIndices) {
  const JointMap map = parseJointMap(smallMap(), "small.yaml");
  ASSERT_EQ(map.sourceCount(), 3);
  EXPECT_EQ(map.confidence, JointConfidenceRule::kMean);
  EXPECT_EQ(map.sources[kNeck], (std::vector<int>{0, 1}));
  EXPECT_EQ(map.sources[kTorso], (std::vector<int>{1}));  // a single name without a list
  EXPECT_TRUE(map.sources[kLeftHip].empty());
  // Applied: neck = mean(P, Q).
  const Skeleton skeleton =
      applyJointMap(map, {{0, 0, 0.5}, {1, 0, 0.5}, {0, 2, 0}}, {1.0, 1.0, 1.0});
  EXPECT_TRUE(skeleton.positions[kNeck].isApprox(Eigen::Vector3d(0.5, 0, 0.5)));
  EXPECT_FALSE(skeleton.isValid(kLeftHip));
}

TEST(JointMapFile, KinectV2MapTakesWristsAnklesAndSpineShoulder) {
  const JointMap map = loadJointMap(configFile("joint_map_kinect_v2.yaml"));
  ASSERT_EQ(map.sourceCount(), 25);
  EXPECT_EQ(map.source_joints[0], "SpineBase");
  EXPECT_EQ(map.source_joints[24], "ThumbRight");
  const auto single = [&](int joint) {
    EXPECT_EQ(map.sources[joint].size(), 1u) << jointName(joint);
    return map.source_joints[map.sources[joint].at(0)];
  };
  EXPECT_EQ(single(kHead), "Head");
  EXPECT_EQ(single(kNeck), "SpineShoulder");
  EXPECT_EQ(map.sources[kNeck][0], 20);
  EXPECT_EQ(single(kTorso), "SpineMid");
  EXPECT_EQ(single(kLeftHand), "WristLeft");
  EXPECT_EQ(map.sources[kLeftHand][0], 6);
  EXPECT_EQ(single(kRightHand), "WristRight");
  EXPECT_EQ(single(kLeftHip), "HipLeft");
  EXPECT_EQ(single(kLeftFoot), "AnkleLeft");
  EXPECT_EQ(map.sources[kRightFoot][0], 18);
}

TEST(JointMapFile, AzureKinectMapHas32JointsInTheSdkOrder) {
  const JointMap map = loadJointMap(configFile("joint_map_azure_kinect.yaml"));
  ASSERT_EQ(map.sourceCount(), 32);
  EXPECT_EQ(map.sourceIndex("PELVIS"), 0);
  EXPECT_EQ(map.sourceIndex("WRIST_LEFT"), 7);
  EXPECT_EQ(map.sourceIndex("HIP_LEFT"), 18);
  EXPECT_EQ(map.sourceIndex("HEAD"), 26);
  EXPECT_EQ(map.sourceIndex("EAR_RIGHT"), 31);
  EXPECT_EQ(map.sources[kHead], (std::vector<int>{26}));
  EXPECT_EQ(map.sources[kNeck], (std::vector<int>{5, 12}));   // the shoulders' middle
  EXPECT_EQ(map.sources[kTorso], (std::vector<int>{1, 2}));   // navel and chest
  EXPECT_EQ(map.sources[kLeftHand], (std::vector<int>{7}));
  EXPECT_EQ(map.sources[kRightFoot], (std::vector<int>{24}));
}

TEST(JointMapFile, OpenNiMapIsTheIdentity) {
  const JointMap map = loadJointMap(configFile("joint_map_openni.yaml"));
  ASSERT_EQ(map.sourceCount(), kJointCount);
  for (int joint = 0; joint < kJointCount; ++joint) {
    EXPECT_EQ(map.source_joints[joint], jointName(joint));
    EXPECT_EQ(map.sources[joint], (std::vector<int>{joint}));
  }
}

TEST(JointMapFile, MalformedMapsNameFileLineAndKey) {
  const std::string map = smallMap();
  expectRefused(replaced(map, "  left_elbow: [R]", "  left_toe: [R]"), 8, "joints/left_toe",
                "'left_toe' is not one of the 15 skeleton joints");
  expectRefused(map + "  head: [Q]\n", 19, "joints/head", "mapped twice");
  expectRefused(replaced(map, "  right_foot: [R]\n", ""), 0, "joints/right_foot",
                "no entry for skeleton joint 'right_foot'");
  expectRefused(replaced(map, "  neck: [P, Q]", "  neck: [P, S]"), 5, "joints/neck",
                "source joint 'S' (for 'neck') is not in the source_joints (P, Q, R)");
  expectRefused(replaced(map, "[P, Q, R]", "[P, Q, P]"), 1, "source_joints", "'P' is listed twice");
  expectRefused(replaced(map, "  neck: [P, Q]", "  neck: [P, P]"), 5, "joints/neck", "'P' is listed twice");
  // Wrong types.
  expectRefused(replaced(map, "[P, Q, R]", "P"), 1, "source_joints", "must be the list");
  expectRefused(replaced(map, "[P, Q, R]", "[P, [Q], R]"), 1, "source_joints", "must be a name");
  expectRefused(replaced(map, "confidence: mean", "confidence: 3"), 2, "confidence", "'3' is not min or mean");
  expectRefused(replaced(map, "confidence: mean", "confidence: [min]"), 2, "confidence", "not min or mean");
  expectRefused(replaced(map, "  neck: [P, Q]", "  neck: {P: 1}"), 5, "joints/neck", "needs a source joint name");
  expectRefused(replaced(map, "  neck: [P, Q]", "  neck: [P, [Q]]"), 5, "joints/neck", "must be names");
  expectRefused("source_joints: [P]\njoints: [head, neck]\n", 2, "joints", "must map each of the 15");
  // Unknown and missing keys, not a map, not YAML.
  expectRefused(replaced(map, "confidence: mean", "confidance: mean"), 2, "confidance", "unknown key");
  expectRefused("source_joints: [P]\n", 0, "joints", "missing");
  expectRefused(replaced(map, "source_joints: [P, Q, R]\n", ""), 0, "source_joints", "missing");
  expectRefused("- head\n", 1, "", "a joint map is a mapping");
  try {
    parseJointMap("joints: [head\n", "bad_map.yaml");
    ADD_FAILURE();
  } catch (const JointMapError& error) {
    EXPECT_NE(std::string(error.what()).find("not valid YAML"), std::string::npos) << error.what();
  }
  try {
    loadJointMap("/nonexistent/map.yaml");
    ADD_FAILURE();
  } catch (const JointMapError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/map.yaml: cannot open"), std::string::npos)
        << error.what();
  }
}

TEST(JointMapFile, NamesFromTheDataResolveAMapWithoutSourceJoints) {
  YAML::Node node = YAML::Load(replaced(smallMap(), "source_joints: [P, Q, R]\n", ""));
  const JointMapSpec spec = readJointMapSpec(node, "markers.yaml");
  // The data's order, not the map's: R first.
  const JointMap map = resolveJointMap(spec, {"R", "X", "Q", "P"}, "trial.trc");
  EXPECT_EQ(map.sourceCount(), 4);
  EXPECT_EQ(map.sources[kNeck], (std::vector<int>{3, 2}));
  try {
    resolveJointMap(spec, {"R", "Q"}, "trial.trc (its markers)");
    ADD_FAILURE();
  } catch (const JointMapError& error) {
    EXPECT_EQ(error.line(), 3);  // head: [P], the first use of P (line 3 without source_joints)
    EXPECT_NE(std::string(error.what()).find("'P' (for 'head') is not in trial.trc (its markers)"),
              std::string::npos) << error.what();
  }
}
