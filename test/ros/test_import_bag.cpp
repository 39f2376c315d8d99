// Tests of import_skeletons' bags (ros/import_bag.h): topics, frames, /tf_static and appending,
// on a generated file and on the KERAAL Kinect v2 + MoCap recordings of ../shared/data/real/keraal
// (skipped when absent).
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/import_bag.h"
#include "package_data.h"
#include "temp_dir.h"

using namespace skeleton_fusion;
using namespace skeleton_fusion::import;

namespace {

using test::keraalDirectory;

std::string configFile(const std::string& name) { return test::packageConfigFile(name); }

const std::string kOneSourceFormat =
    "columns: {stride: 3}\nrate: 10\n"
    "joint_map:\n"
    "  source_joints: [A]\n"
    "  joints: {head: A, neck: A, torso: A, left_shoulder: A, left_elbow: A, left_hand: A,\n"
    "           right_shoulder: A, right_elbow: A, right_hand: A, left_hip: A, left_knee: A,\n"
    "           left_foot: A, right_hip: A, right_knee: A, right_foot: A}\n";

// What a bag holds, by topic.
struct BagContents {
  std::map<std::string, std::vector<SkeletonArray>> skeletons;
  std::vector<geometry_msgs::TransformStamped> transforms;
  std::map<std::string, bool> latched;
};

BagContents readBag(const std::string& path) {
  BagContents contents;
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  for (const rosbag::MessageInstance& message : rosbag::View(bag)) {
    if (const auto array = message.instantiate<SkeletonArray>()) {
      contents.skeletons[message.getTopic()].push_back(*array);
    } else if (const auto tf = message.instantiate<tf2_msgs::TFMessage>()) {
      for (const auto& transform : tf->transforms) contents.transforms.push_back(transform);
      const auto& header = *message.getConnectionHeader();
      contents.latched[message.getTopic()] = header.count("latching") && header.at("latching") == "1";
    }
  }
  return contents;
}

Eigen::Vector3d pointInWorld(const geometry_msgs::TransformStamped& transform, const Eigen::Vector3d& point) {
  return fromMsg(transform.transform) * point;
}

}  // namespace

TEST(ImportBag, SensorRowsWithTfThenGroundTruthAppended) {
  test::TempDir dir;
  const ImportFormat sensor_format = parseImportFormat(kOneSourceFormat + "output: sensor\n", "s.yaml");
  // Row 2 tracks nothing: a message without a skeleton.
  const Recording camera = parseRecording(sensor_format, "0 0 2\n0 0 0\n0.5 0 2\n", "camera.txt");
  ImportBagOptions options;
  options.output = dir.path("import.bag");
  options.sensor = "cam";
  const ImportBagSummary summary = writeImportBag(camera, sensor_format.output, options);
  EXPECT_EQ(summary.topic, "/cam/skeletons");
  EXPECT_EQ(summary.frame, "cam_depth_optical_frame");
  EXPECT_EQ(summary.messages, 3);
  EXPECT_EQ(summary.skeletons, 2);

  const ImportFormat truth_format = parseImportFormat(kOneSourceFormat + "output: ground_truth\n", "t.yaml");
  const Recording mocap = parseRecording(truth_format, "1 2 3\n1 2 3.5\n", "mocap.txt");
  options.append = true;
  options.truth_frame = "vicon";
  writeImportBag(mocap, truth_format.output, options);
  // The same topic twice is refused.
  EXPECT_THROW(writeImportBag(mocap, truth_format.output, options), std::runtime_error);

  const BagContents contents = readBag(options.output);
  ASSERT_EQ(contents.skeletons.size(), 2u);
  const std::vector<SkeletonArray>& sensor = contents.skeletons.at("/cam/skeletons");
  ASSERT_EQ(sensor.size(), 3u);
  EXPECT_EQ(sensor[0].header.frame_id, "cam_depth_optical_frame");
  EXPECT_DOUBLE_EQ(sensor[0].header.stamp.toSec(), 1.0);
  EXPECT_DOUBLE_EQ(sensor[2].header.stamp.toSec(), 1.2);
  ASSERT_EQ(sensor[0].skeletons.size(), 1u);
  EXPECT_EQ(sensor[0].skeletons[0].user_id, 1);
  EXPECT_TRUE(sensor[1].skeletons.empty());
  const std::vector<SkeletonArray>& truth = contents.skeletons.at("/mocap/skeletons");
  ASSERT_EQ(truth.size(), 2u);
  EXPECT_EQ(truth[0].header.frame_id, "vicon");
  EXPECT_DOUBLE_EQ(truth[1].skeletons[0].positions[core::kHead].z, 3.5);

  // One transform, world -> the optical frame, latched: the default camera at (0, 0, 1 m)
  // looking along world +x, so the optical point (0.5, 0, 2) is 2 m ahead and 0.5 m to its
  // right (world -y).
  ASSERT_EQ(contents.transforms.size(), 1u);
  EXPECT_EQ(contents.transforms[0].header.frame_id, "world");
  EXPECT_EQ(contents.transforms[0].child_frame_id, "cam_depth_optical_frame");
  EXPECT_TRUE(contents.latched.at("/tf_static"));
  const Eigen::Vector3d ahead = pointInWorld(contents.transforms[0], {0.5, 0.0, 2.0});
  EXPECT_LT((ahead - Eigen::Vector3d(2.0, -0.5, 1.0)).norm(), 1e-9) << ahead.transpose();
  const Eigen::Vector3d below = pointInWorld(contents.transforms[0], {0.0, 1.0, 0.0});  // y down
  EXPECT_LT((below - Eigen::Vector3d(0.0, 0.0, 0.0)).norm(), 1e-9) << below.transpose();
}

TEST(ImportBag, KeraalKinectAndMocapIntoOneBag) {
  const std::filesystem::path data = keraalDirectory();
  if (!std::filesystem::is_directory(data)) GTEST_SKIP() << "no KERAAL sample at " << data;
  test::TempDir dir;
  const ImportFormat kinect = loadImportFormat(configFile("import_format_kinect_v2_keraal.yaml"));
  const ImportFormat vicon = loadImportFormat(configFile("import_format_vicon_keraal.yaml"));
  RecordingTiming timing;
  timing.duration = 6.5;  // both files span one interval
  const Recording camera = readRecording(kinect, (data / "G3-Kinect-CTK-P1T1-Unknown-C-0.txt").string(), timing);
  const Recording mocap = readRecording(vicon, (data / "G3-Vicon-CTK-P1T1-Unknown-C-0.txt").string(), timing);
  ImportBagOptions options;
  options.output = dir.path("keraal.bag");
  options.sensor = "kinect";
  writeImportBag(camera, kinect.output, options);
  options.append = true;
  writeImportBag(mocap, vicon.output, options);

  const BagContents contents = readBag(options.output);
  const std::vector<SkeletonArray>& sensor = contents.skeletons.at("/kinect/skeletons");
  const std::vector<SkeletonArray>& truth = contents.skeletons.at("/mocap/skeletons");
  EXPECT_EQ(sensor.size(), 197u);  // CTK: 197 Kinect rows, 390 MoCap rows
  EXPECT_EQ(truth.size(), 390u);
  EXPECT_EQ(sensor.front().header.frame_id, "kinect_depth_optical_frame");
  EXPECT_EQ(truth.front().header.frame_id, "mocap");
  // The same interval: first and last stamps equal.
  EXPECT_DOUBLE_EQ(sensor.front().header.stamp.toSec(), truth.front().header.stamp.toSec());
  EXPECT_NEAR(sensor.back().header.stamp.toSec(), 7.5, 1e-6);
  EXPECT_NEAR(truth.back().header.stamp.toSec(), 7.5, 1e-6);
  // The Kinect's head in the world through /tf_static: about 3 m ahead of the camera, near
  // its height (the camera at 1 m; the participant's head is level with the lens).
  ASSERT_EQ(contents.transforms.size(), 1u);
  EXPECT_EQ(contents.transforms[0].child_frame_id, "kinect_depth_optical_frame");
  const auto& head = sensor.front().skeletons.at(0).positions[core::kHead];
  const Eigen::Vector3d world_head = pointInWorld(contents.transforms[0], {head.x, head.y, head.z});
  EXPECT_NEAR(world_head.x(), 2.93, 0.01);
  EXPECT_NEAR(world_head.z(), 1.05, 0.01);
  // The MoCap head 1.2 m up in its own frame, the hips never given (confidence 0).
  const auto& truth_skeleton = truth.front().skeletons.at(0);
  EXPECT_NEAR(truth_skeleton.positions[core::kHead].z, 1.2116, 1e-4);
  EXPECT_EQ(truth_skeleton.confidences[core::kLeftHip], 0.0f);
  EXPECT_EQ(truth_skeleton.confidences[core::kHead], 1.0f);
}
