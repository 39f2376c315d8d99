#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "skeleton_fusion/ros/conversions.h"

namespace sf = skeleton_fusion;

TEST(Conversions, SkeletonRoundTrip) {
  sf::core::Skeleton skeleton;
  for (int joint = 0; joint < sf::core::kJointCount; ++joint) {
    skeleton.positions[joint] = Eigen::Vector3d(joint, -joint, 0.5 * joint);
    skeleton.confidences[joint] = joint / 15.0;
  }
  const sf::Skeleton msg = sf::toMsg(skeleton, 7);
  EXPECT_EQ(msg.user_id, 7);
  EXPECT_DOUBLE_EQ(msg.positions[sf::Skeleton::LEFT_HAND].x, 5.0);
  EXPECT_FLOAT_EQ(msg.confidences[sf::Skeleton::RIGHT_FOOT], 14.0f / 15.0f);
  const sf::core::Skeleton back = sf::fromMsg(msg);
  for (int joint = 0; joint < sf::core::kJointCount; ++joint) {
    EXPECT_EQ(back.positions[joint], skeleton.positions[joint]);
    EXPECT_NEAR(back.confidences[joint], skeleton.confidences[joint], 1e-6);
  }
  // The message constants and the core's joint order agree.
  EXPECT_EQ(sf::Skeleton::RIGHT_SHOULDER, sf::core::kRightShoulder);
  EXPECT_EQ(sf::Skeleton::JOINT_COUNT, sf::core::kJointCount);
}

TEST(Conversions, CameraInfoWithZerosIsRefusedByName) {
  sensor_msgs::CameraInfo info;
  info.header.frame_id = "xtion1_depth_optical_frame";
  info.width = 320;
  info.height = 240;
  info.K = {285.0, 0.0, 159.5, 0.0, 285.0, 119.5, 0.0, 0.0, 1.0};
  const sf::core::CameraIntrinsics intrinsics = sf::intrinsicsFromCameraInfo(info);
  EXPECT_DOUBLE_EQ(intrinsics.fx, 285.0);
  EXPECT_DOUBLE_EQ(intrinsics.cy, 119.5);
  info.K[0] = 0.0;
  try {
    sf::intrinsicsFromCameraInfo(info);
    FAIL() << "fx = 0 was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("fx=0"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("xtion1_depth_optical_frame"), std::string::npos);
  }
}

namespace {

// The 3x2 label image of the tests below, rows padded to 4 bytes.
sensor_msgs::Image labelImage() {
  sensor_msgs::Image image;
  image.header.frame_id = "xtion2_depth_optical_frame";
  image.encoding = "mono8";
  image.width = 3;
  image.height = 2;
  image.step = 4;
  image.data = {0, 2, 2, 9, 1, 2, 0, 2};  // the last byte of each row is padding
  return image;
}

// The message of the std::invalid_argument that masksFromLabelImage throws ("" if none).
std::string refusal(const sensor_msgs::Image& image) {
  try {
    sf::masksFromLabelImage(image);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST(Conversions, LabelImageBecomesEachUsersMask) {
  const sf::core::BinaryMask mask = sf::masksFromLabelImage(labelImage()).at(2);
  ASSERT_EQ(mask.width, 3);
  ASSERT_EQ(mask.height, 2);
  EXPECT_EQ(mask.area(), 3);  // the padding's 2 is not a pixel
  EXPECT_EQ(mask.pixels, (std::vector<uint8_t>{0, 1, 1, 0, 1, 0}));
  EXPECT_EQ(sf::masksFromLabelImage(labelImage()).at(1).pixels,
            (std::vector<uint8_t>{0, 0, 0, 1, 0, 0}));
  sensor_msgs::Image typed = labelImage();
  typed.encoding = "8UC1";
  EXPECT_EQ(sf::masksFromLabelImage(typed).at(2).area(), 3);
  sensor_msgs::Image longer = labelImage();
  longer.data.push_back(2);  // more bytes than step x height: the rows are read, the rest ignored
  EXPECT_EQ(sf::masksFromLabelImage(longer).at(2).area(), 3);
}

TEST(Conversions, LabelImageRefusalsNameTheFrameAndTheValue) {
  struct Case {
    const char* what;
    void (*spoil)(sensor_msgs::Image&);
    std::vector<std::string> named;
  };
  const Case cases[] = {
      {"encoding", [](sensor_msgs::Image& image) { image.encoding = "rgb8"; }, {"'rgb8'", "mono8"}},
      {"encoding 16UC1", [](sensor_msgs::Image& image) { image.encoding = "16UC1"; }, {"'16UC1'"}},
      {"no width", [](sensor_msgs::Image& image) { image.width = 0; }, {"0x2", "no pixels"}},
      {"no height", [](sensor_msgs::Image& image) { image.height = 0; }, {"3x0", "no pixels"}},
      {"step", [](sensor_msgs::Image& image) { image.step = 2; }, {"3x2", "step 2", "at least 3"}},
      {"short data", [](sensor_msgs::Image& image) { image.data.resize(7); },
       {"3x2", "step 4", "holds 7 bytes", "needs 8"}},
      {"no data", [](sensor_msgs::Image& image) { image.data.clear(); }, {"holds 0 bytes"}},
  };
  for (const Case& test_case : cases) {
    SCOPED_TRACE(test_case.what);
    sensor_msgs::Image image = labelImage();
    test_case.spoil(image);
    const std::string message = refusal(image);
    ASSERT_FALSE(message.empty()) << "accepted";
    EXPECT_NE(message.find("xtion2_depth_optical_frame"), std::string::npos) << message;
    for (const std::string& value : test_case.named) {
      EXPECT_NE(message.find(value), std::string::npos) << message << " lacks " << value;
    }
  }
}

TEST(Conversions, RgbImageBecomesAPackedRgb8Message) {
  // A 2x3 view into a wider image: its rows are not contiguous.
  cv::Mat wide(2, 5, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 5; ++x) wide.at<cv::Vec3b>(y, x) = cv::Vec3b(10 * y + x, 100 + x, 200 + y);
  }
  const cv::Mat view = wide(cv::Rect(1, 0, 3, 2));
  ASSERT_FALSE(view.isContinuous());
  std_msgs::Header header;
  header.frame_id = "world";
  header.stamp = ros::Time(12.5);
  const sensor_msgs::Image image = sf::rgbImageToMsg(view, header);
  EXPECT_EQ(image.header.frame_id, "world");
  EXPECT_EQ(image.header.stamp, ros::Time(12.5));
  EXPECT_EQ(image.encoding, "rgb8");
  EXPECT_EQ(image.width, 3u);
  EXPECT_EQ(image.height, 2u);
  EXPECT_EQ(image.step, 9u);
  EXPECT_EQ(image.is_bigendian, 0);
  EXPECT_EQ(image.data, (std::vector<uint8_t>{1, 101, 200, 2, 102, 200, 3, 103, 200,  //
                                              11, 101, 201, 12, 102, 201, 13, 103, 201}));
  try {
    sf::rgbImageToMsg(cv::Mat(2, 3, CV_8UC1, cv::Scalar(0)), header);
    FAIL() << "a one-channel image was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("CV_8UC3"), std::string::npos) << error.what();
  }
}

TEST(Conversions, TransformMessageBecomesAnIsometry) {
  geometry_msgs::Transform msg;
  msg.translation.x = 1.0;
  msg.rotation.z = std::sin(M_PI / 4);
  msg.rotation.w = std::cos(M_PI / 4);  // 90 degrees about z
  const Eigen::Isometry3d transform = sf::fromMsg(msg);
  EXPECT_NEAR((transform * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 1, 0)).norm(), 0.0, 1e-12);
}

namespace {

// One capture of a 320x240 camera: a skeleton 2 m in front (user 1) and a user map of
// `mask_width` x `mask_height` full of that user.
struct Capture {
  sf::SkeletonArray skeletons;
  sensor_msgs::Image mask;
  sensor_msgs::CameraInfo info;
};

Capture capture(uint32_t mask_width, uint32_t mask_height) {
  Capture c;
  c.info.header.frame_id = "xtion3_depth_optical_frame";
  c.info.width = 320;
  c.info.height = 240;
  c.info.K = {285.0, 0.0, 159.5, 0.0, 285.0, 119.5, 0.0, 0.0, 1.0};
  c.mask.header.frame_id = "xtion3_depth_optical_frame";
  c.mask.encoding = "mono8";
  c.mask.width = mask_width;
  c.mask.height = mask_height;
  c.mask.step = mask_width;
  c.mask.data.assign(static_cast<size_t>(mask_width) * mask_height, 1);
  sf::Skeleton person;
  person.user_id = 1;
  for (int joint = 0; joint < sf::core::kJointCount; ++joint) {
    person.positions[joint].x = 0.05 * joint;
    person.positions[joint].z = 2.0;
    person.confidences[joint] = 1.0f;
  }
  c.skeletons.skeletons.push_back(person);
  return c;
}

}  // namespace

TEST(Conversions, MaskOfAnotherAspectRatioIsLeftOutAndTheCameraKeepsItsSize) {
  Capture c = capture(100, 240);
  sf::CaptureProblems problems;
  const sf::core::SensorFrame input = sf::sensorFrameFromMessages(
      c.skeletons, &c.mask, &c.info, Eigen::Isometry3d::Identity(), 10.0, &problems);
  ASSERT_EQ(input.users.size(), 1u);
  EXPECT_TRUE(input.users[0].mask.empty());
  EXPECT_TRUE(input.users[0].has_skeleton);
  EXPECT_TRUE(problems.users_without_pixels.empty());  // no mask to look in
  EXPECT_EQ(input.camera.intrinsics().width, 320);
  EXPECT_EQ(input.camera.intrinsics().height, 240);
  EXPECT_DOUBLE_EQ(input.camera.intrinsics().fx, 285.0);
  EXPECT_NE(problems.refused_mask.find("100x240"), std::string::npos) << problems.refused_mask;
  EXPECT_NE(problems.refused_mask.find("320x240"), std::string::npos) << problems.refused_mask;
  EXPECT_NE(problems.refused_mask.find("xtion3_depth_optical_frame"), std::string::npos);

  // Scaled alike in both directions: used, the camera scaled to it (fx 285 / 2).
  c = capture(160, 120);
  const sf::core::SensorFrame half = sf::sensorFrameFromMessages(
      c.skeletons, &c.mask, &c.info, Eigen::Isometry3d::Identity(), 10.0, &problems);
  EXPECT_TRUE(problems.refused_mask.empty()) << problems.refused_mask;
  ASSERT_EQ(half.users.size(), 1u);
  EXPECT_EQ(half.users[0].mask.width, 160);
  EXPECT_EQ(half.users[0].mask.area(), 160 * 120);
  EXPECT_DOUBLE_EQ(half.camera.intrinsics().fx, 142.5);
  // Within a pixel of it (640x480 -> 213x160): used.
  EXPECT_TRUE(sf::maskCameraMismatch(213, 160, 640, 480).empty());
  EXPECT_FALSE(sf::maskCameraMismatch(213, 150, 640, 480).empty());
}

TEST(Conversions, JointsFarFromTheSensorAreRemovedAndListed) {
  Capture c = capture(320, 240);
  c.skeletons.skeletons[0].positions[sf::Skeleton::LEFT_HAND].z = 1e30;
  c.skeletons.skeletons[0].positions[sf::Skeleton::HEAD].x = 1e6;
  Eigen::Isometry3d to_world = Eigen::Isometry3d::Identity();
  to_world.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
  sf::CaptureProblems problems;
  const sf::core::SensorFrame frame =
      sf::sensorFrameFromMessages(c.skeletons, &c.mask, &c.info, to_world, 10.0, &problems);
  ASSERT_EQ(frame.users.size(), 1u);
  const sf::core::SensorUser& input = frame.users[0];
  ASSERT_EQ(problems.far_joints.size(), 2u);
  EXPECT_EQ(problems.far_joints[0].joint, sf::core::kHead);
  EXPECT_NEAR(problems.far_joints[0].distance, std::hypot(1e6, 2.0), 1e-6);
  EXPECT_EQ(problems.far_joints[1].joint, sf::core::kLeftHand);
  EXPECT_NEAR(problems.far_joints[1].distance / 1e30, 1.0, 1e-12);
  EXPECT_FALSE(input.skeleton.isValid(sf::core::kHead));
  EXPECT_FALSE(input.skeleton.isValid(sf::core::kLeftHand));
  EXPECT_EQ(input.skeleton.validJointCount(), sf::core::kJointCount - 2);
  // The others moved to the world frame: the torso 2 m ahead of the sensor at (1, 2, 3).
  EXPECT_NEAR((input.skeleton.positions[sf::core::kTorso] - Eigen::Vector3d(1.1, 2.0, 5.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(input.user_id, 1);
}

TEST(Conversions, EveryUserOfACaptureHasItsOwnPixels) {
  // A 4x2 label map: users 1 and 2 tracked, user 3 segmented without a skeleton, and skeletons
  // of user 4 (no pixel), user 300 (beyond 8 bits) and a second user 1 (a repeat, dropped).
  Capture c = capture(4, 2);
  c.info.width = 4;
  c.info.height = 2;
  c.info.K = {4.0, 0.0, 1.5, 0.0, 4.0, 0.5, 0.0, 0.0, 1.0};
  c.mask.data = {1, 1, 2, 0,
                 3, 2, 2, 0};
  sf::Skeleton other = c.skeletons.skeletons[0];
  for (uint16_t id : {2, 4, 300, 1}) {
    other.user_id = id;
    c.skeletons.skeletons.push_back(other);
  }
  sf::CaptureProblems problems;
  const sf::core::SensorFrame frame = sf::sensorFrameFromMessages(
      c.skeletons, &c.mask, &c.info, Eigen::Isometry3d::Identity(), 10.0, &problems);
  ASSERT_EQ(frame.users.size(), 5u);  // 1, 2, 4, 300 with skeletons, then 3 from the map
  const int ids[] = {1, 2, 4, 300, 3};
  const int areas[] = {2, 3, 0, 0, 1};
  for (int u = 0; u < 5; ++u) {
    EXPECT_EQ(frame.users[u].user_id, ids[u]);
    EXPECT_EQ(frame.users[u].has_skeleton, u < 4);
    EXPECT_EQ(frame.users[u].mask.empty() ? 0 : frame.users[u].mask.area(), areas[u]) << "user " << ids[u];
  }
  EXPECT_EQ(frame.users[1].mask.at(2, 0), 1);
  EXPECT_EQ(frame.users[1].mask.at(1, 1), 1);
  EXPECT_EQ(frame.users[1].mask.at(0, 0), 0);
  EXPECT_EQ(problems.unlabelled_users, (std::vector<int>{300}));
  EXPECT_EQ(problems.repeated_users, (std::vector<int>{1}));
  EXPECT_EQ(problems.users_without_pixels, (std::vector<int>{4}));
  EXPECT_EQ(problems.labels_with_pixels, (std::vector<int>{1, 2, 3}));
  // Each message names the value and the bound, or the labels the mask does have.
  const std::string unlabelled = sf::describeUnlabelledUsers(problems);
  EXPECT_EQ(unlabelled, "user_id 300 is above 255, the largest label of a mono8 user mask (user "
                        "labels 1..255): refused as a mask label, fused without a mask");
  const std::string without_pixels = sf::describeUsersWithoutPixels(problems);
  EXPECT_EQ(without_pixels, "user_id 4 has no pixel in the user mask (labels with pixels: 1, 2, 3): "
                            "fused without its mask (no observation term from this sensor)");

  // user_id 0 is the background; a mask of zeros has no labels at all.
  c.mask.data.assign(8, 0);
  c.skeletons.skeletons.resize(1);
  other.user_id = 0;
  c.skeletons.skeletons.push_back(other);
  sf::sensorFrameFromMessages(c.skeletons, &c.mask, &c.info, Eigen::Isometry3d::Identity(), 10.0, &problems);
  EXPECT_EQ(problems.unlabelled_users, (std::vector<int>{0}));
  EXPECT_EQ(problems.users_without_pixels, (std::vector<int>{1}));
  EXPECT_NE(sf::describeUnlabelledUsers(problems).find("user_id 0 is the background label of the user mask (user labels 1..255)"),
            std::string::npos) << sf::describeUnlabelledUsers(problems);
  EXPECT_NE(sf::describeUsersWithoutPixels(problems).find("user_id 1 has no pixel in the user mask (labels with pixels: none)"),
            std::string::npos) << sf::describeUsersWithoutPixels(problems);
}

TEST(Conversions, ASensorWithoutMasksGivesItsSkeletonsAndItsPoseOnly) {
  // Skeletons alone (a Kinect under its own tracker): user ids 0 and 300 are no problem, as no
  // label has to carry them; the camera has the pose but no intrinsics.
  Capture c = capture(320, 240);
  sf::Skeleton other = c.skeletons.skeletons[0];
  for (uint16_t id : {0, 300}) {
    other.user_id = id;
    c.skeletons.skeletons.push_back(other);
  }
  Eigen::Isometry3d to_world = Eigen::Isometry3d::Identity();
  to_world.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
  sf::CaptureProblems problems;
  const sf::core::SensorFrame frame =
      sf::sensorFrameFromMessages(c.skeletons, nullptr, nullptr, to_world, 10.0, &problems);
  ASSERT_EQ(frame.users.size(), 3u);
  for (const sf::core::SensorUser& user : frame.users) {
    EXPECT_TRUE(user.has_skeleton);
    EXPECT_TRUE(user.mask.empty());
  }
  EXPECT_TRUE(problems.unlabelled_users.empty() && problems.users_without_pixels.empty());
  EXPECT_TRUE(problems.refused_mask.empty());
  EXPECT_EQ(frame.camera.intrinsics().width, 0);
  EXPECT_NEAR((frame.camera.position() - Eigen::Vector3d(1.0, 2.0, 3.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((frame.users[2].skeleton.positions[sf::core::kTorso] - Eigen::Vector3d(1.1, 2.0, 5.0)).norm(), 0.0, 1e-12);

  // With its camera_info: the intrinsics at the camera's own size.
  const sf::core::SensorFrame with_info =
      sf::sensorFrameFromMessages(c.skeletons, nullptr, &c.info, to_world, 10.0, &problems);
  EXPECT_EQ(with_info.camera.intrinsics().width, 320);
  EXPECT_DOUBLE_EQ(with_info.camera.intrinsics().fx, 285.0);
  EXPECT_TRUE(with_info.users[0].mask.empty());

  // A mask without its camera_info cannot be placed: refused, naming the frame.
  try {
    sf::sensorFrameFromMessages(c.skeletons, &c.mask, nullptr, to_world, 10.0, &problems);
    ADD_FAILURE() << "a mask without camera_info was taken";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("xtion3_depth_optical_frame"), std::string::npos) << error.what();
  }
}
