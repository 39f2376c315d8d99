// The Azure Kinect driver's markers and body index map into skeletons and a user mask, on
// hand-made markers and maps with the package's config/joint_map_azure_kinect.yaml.
#include <gtest/gtest.h>

#include <stdexcept>

#include "skeleton_fusion/adapters/azure_kinect_bodies.h"
#include "skeleton_fusion/config/joint_map_file.h"
#include "package_data.h"

using namespace skeleton_fusion;
using namespace skeleton_fusion::adapters;

namespace {

const std::string kAzureMap = test::packageConfigFile("joint_map_azure_kinect.yaml");
constexpr int kK4abtJoints = 32;
// K4ABT joint indices (k4abt_joint_id_t).
constexpr int kSpineNavel = 1, kSpineChest = 2, kShoulderLeft = 5, kWristLeft = 7,
              kHandLeft = 8, kShoulderRight = 12, kAnkleLeft = 20, kHead = 26;

// Every joint j of the body at (j / 100, body_id / 10, 2): each position tells its joint.
std::vector<BodyMarker> markersOfBody(int body_id) {
  std::vector<BodyMarker> markers;
  for (int joint = 0; joint < kK4abtJoints; ++joint) {
    markers.push_back({body_id * 100 + joint, Eigen::Vector3d(joint / 100.0, body_id / 10.0, 2.0)});
  }
  return markers;
}

}  // namespace

TEST(AzureKinectBodies, MarkersAreGroupedByBodyInTheOrderTheyCome) {
  std::vector<BodyMarker> markers = markersOfBody(7);
  const std::vector<BodyMarker> second = markersOfBody(1);
  markers.insert(markers.end(), second.begin(), second.end());
  std::vector<std::string> problems;
  const std::vector<AzureKinectBody> bodies = bodiesFromMarkers(markers, kK4abtJoints, &problems);
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0].body_id, 7u);
  EXPECT_EQ(bodies[1].body_id, 1u);
  EXPECT_TRUE(problems.empty());
  for (const AzureKinectBody& body : bodies) {
    ASSERT_EQ(body.joints.size(), 32u);
    for (int joint = 0; joint < kK4abtJoints; ++joint) {
      EXPECT_TRUE(body.present[joint]);
      EXPECT_DOUBLE_EQ(body.joints[joint].x(), joint / 100.0);
      EXPECT_DOUBLE_EQ(body.joints[joint].y(), body.body_id / 10.0);
    }
  }
}

TEST(AzureKinectBodies, MarkersOfAJointBeyondTheMapAreRefusedAndNamed) {
  std::vector<BodyMarker> markers = {{140, Eigen::Vector3d(1, 2, 3)},
                                     {-5, Eigen::Vector3d(1, 2, 3)},
                                     {131, Eigen::Vector3d(0.1, 0.2, 0.3)}};
  std::vector<std::string> problems;
  const std::vector<AzureKinectBody> bodies = bodiesFromMarkers(markers, kK4abtJoints, &problems);
  ASSERT_EQ(bodies.size(), 1u);
  EXPECT_EQ(bodies[0].body_id, 1u);
  EXPECT_TRUE(bodies[0].present[31]);
  EXPECT_FALSE(bodies[0].present[0]);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0], "marker id 140: joint 40 is not below the 32 joints of the map");
  EXPECT_EQ(problems[1], "marker id -5: negative");
}

TEST(AzureKinectBodies, UserIdIsTheBodyIdModulo255PlusOne) {
  EXPECT_EQ(userIdOfBody(0), 1);
  EXPECT_EQ(userIdOfBody(1), 2);
  EXPECT_EQ(userIdOfBody(254), 255);
  EXPECT_EQ(userIdOfBody(255), 1);
  EXPECT_EQ(userIdOfBody(300), 46);
}

TEST(AzureKinectBodies, SkeletonComesThroughThePackagesJointMap) {
  const core::JointMap map = loadJointMap(kAzureMap);
  ASSERT_EQ(map.sourceCount(), kK4abtJoints);
  AzureKinectBody body = bodiesFromMarkers(markersOfBody(3), kK4abtJoints).front();
  body.joints[kShoulderLeft] = Eigen::Vector3d(0.2, -0.4, 2.0);
  body.joints[kShoulderRight] = Eigen::Vector3d(-0.2, -0.4, 2.2);
  body.joints[kSpineNavel] = Eigen::Vector3d(0.0, 0.1, 2.1);
  body.joints[kSpineChest] = Eigen::Vector3d(0.0, -0.2, 2.1);
  const core::Skeleton skeleton = skeletonOfBody(body, map, 0.75);
  // neck = mean of the shoulders, torso = mean of navel and chest, hand = wrist, foot = ankle.
  EXPECT_TRUE(skeleton.positions[core::kNeck].isApprox(Eigen::Vector3d(0.0, -0.4, 2.1)));
  EXPECT_TRUE(skeleton.positions[core::kTorso].isApprox(Eigen::Vector3d(0.0, -0.05, 2.1)));
  EXPECT_DOUBLE_EQ(skeleton.positions[core::kLeftHand].x(), kWristLeft / 100.0);
  EXPECT_NE(skeleton.positions[core::kLeftHand].x(), kHandLeft / 100.0);
  EXPECT_DOUBLE_EQ(skeleton.positions[core::kLeftFoot].x(), kAnkleLeft / 100.0);
  EXPECT_DOUBLE_EQ(skeleton.positions[core::kHead].x(), kHead / 100.0);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    EXPECT_DOUBLE_EQ(skeleton.confidences[joint], 0.75) << core::jointName(joint);
  }

  // A missing right shoulder leaves the neck (min of its sources) and the right shoulder out.
  body.present[kShoulderRight] = false;
  const core::Skeleton partial = skeletonOfBody(body, map, 1.0);
  EXPECT_EQ(partial.confidences[core::kNeck], 0.0);
  EXPECT_EQ(partial.confidences[core::kRightShoulder], 0.0);
  EXPECT_EQ(partial.confidences[core::kLeftShoulder], 1.0);
}

TEST(AzureKinectBodies, DriverMapOfBodyIdsBecomesLabels) {
  // 3 x 2 pixels in rows of 4 bytes (the 4th is padding, never read).
  const std::vector<uint8_t> map = {255, 0, 1, 99,  //
                                    2, 255, 7, 99};
  const std::vector<AzureKinectBody> bodies =
      bodiesFromMarkers({{100, Eigen::Vector3d::Zero()}, {700, Eigen::Vector3d::Zero()}}, 32);
  const UserMask mask =
      userMaskFromBodyIndexMap(map.data(), 3, 2, 4, BodyIndexMapValues::kBodyId, bodies);
  EXPECT_EQ(mask.labels, (std::vector<uint8_t>{0, 1, 2, 3, 0, 8}));
  EXPECT_EQ(mask.unknown_pixels, 2);  // values 0 and 2: no body 0 or 2 in the frame
  EXPECT_EQ(mask.labels[2], userIdOfBody(1));
  EXPECT_EQ(mask.labels[5], userIdOfBody(7));
}

TEST(AzureKinectBodies, RawIndexMapBecomesTheLabelsOfTheBodiesAtThoseIndices) {
  const std::vector<uint8_t> map = {255, 0, 1,  //
                                    2, 255, 1};
  const std::vector<AzureKinectBody> bodies =
      bodiesFromMarkers({{700, Eigen::Vector3d::Zero()}, {300, Eigen::Vector3d::Zero()}}, 32);
  const UserMask mask =
      userMaskFromBodyIndexMap(map.data(), 3, 2, 3, BodyIndexMapValues::kBodyIndex, bodies);
  const auto seven = static_cast<uint8_t>(userIdOfBody(7));
  const auto three = static_cast<uint8_t>(userIdOfBody(3));
  EXPECT_EQ(mask.labels, (std::vector<uint8_t>{0, seven, three,  //
                                               0, 0, three}));
  EXPECT_EQ(mask.unknown_pixels, 1);  // index 2: the frame has two bodies
}

TEST(AzureKinectBodies, IndexMapValueNames) {
  EXPECT_EQ(bodyIndexMapValuesFromName("id"), BodyIndexMapValues::kBodyId);
  EXPECT_EQ(bodyIndexMapValuesFromName("index"), BodyIndexMapValues::kBodyIndex);
  try {
    bodyIndexMapValuesFromName("ids");
    FAIL() << "\"ids\" was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("\"ids\""), std::string::npos) << error.what();
  }
}
