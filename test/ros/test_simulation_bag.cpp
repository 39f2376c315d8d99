#include <gtest/gtest.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include <map>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/ros/simulation_bag.h"

namespace sf = skeleton_fusion;

namespace {

sf::SimulationBagOptions options(unsigned seed, const std::string& output) {
  sf::SimulationBagOptions result;
  result.simulation.rig_file = SKELETON_FUSION_SOURCE_DIR "/config/rig_3_xtion.yaml";
  result.simulation.errors_file = SKELETON_FUSION_SOURCE_DIR "/config/nite_error_model.yaml";
  result.simulation.motion = "builtin:squats";
  result.simulation.duration = 2.0;
  result.simulation.seed = seed;
  result.output = output;
  return result;
}

// Every message of a bag as (topic, time, serialised bytes).
std::vector<std::tuple<std::string, ros::Time, std::vector<uint8_t>>> contents(const std::string& path) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  std::vector<std::tuple<std::string, ros::Time, std::vector<uint8_t>>> result;
  for (const rosbag::MessageInstance& message : rosbag::View(bag)) {
    std::vector<uint8_t> bytes(message.size());
    ros::serialization::OStream stream(bytes.data(), bytes.size());
    message.write(stream);
    result.emplace_back(message.getTopic(), message.getTime(), bytes);
  }
  return result;
}

}  // namespace

TEST(SimulationBag, HoldsEveryTopicWithOneStampPerCapture) {
  const std::string path = testing::TempDir() + "simulation_a.bag";
  const sf::SimulationBagSummary summary = sf::writeSimulationBag(options(3, path));
  EXPECT_EQ(summary.sensors, 3);
  EXPECT_NEAR(summary.duration, 2.0, 1e-9);
  EXPECT_EQ(summary.mocap_frames, 241);  // 2 s at 120 Hz, both ends

  rosbag::Bag bag(path, rosbag::bagmode::Read);
  std::map<std::string, int> counts;
  std::map<std::string, std::vector<ros::Time>> stamps;
  for (const rosbag::MessageInstance& message : rosbag::View(bag)) {
    ++counts[message.getTopic()];
    if (auto skeletons = message.instantiate<sf::SkeletonArray>()) {
      stamps[message.getTopic()].push_back(skeletons->header.stamp);
      if (message.getTopic() == "/mocap/skeletons") {
        EXPECT_EQ(skeletons->header.frame_id, "world");
        ASSERT_EQ(skeletons->skeletons.size(), 1u);
      } else {
        EXPECT_EQ(skeletons->header.frame_id,
                  message.getTopic().substr(1, 6) + "_depth_optical_frame");
      }
    } else if (auto image = message.instantiate<sensor_msgs::Image>()) {
      stamps[message.getTopic()].push_back(image->header.stamp);
      EXPECT_EQ(image->encoding, "mono8");
      EXPECT_EQ(image->width, 320u);
      EXPECT_EQ(image->data.size(), 320u * 240u);
    } else if (auto info = message.instantiate<sensor_msgs::CameraInfo>()) {
      stamps[message.getTopic()].push_back(info->header.stamp);
      EXPECT_NEAR(info->K[0], 285.15, 1e-9);
    } else if (auto tf = message.instantiate<tf2_msgs::TFMessage>()) {
      ASSERT_EQ(tf->transforms.size(), 3u);
      EXPECT_EQ(tf->transforms[2].child_frame_id, "xtion3_depth_optical_frame");
    }
  }
  EXPECT_EQ(counts["/tf_static"], 1);
  EXPECT_EQ(counts["/mocap/skeletons"], 241);
  for (const std::string sensor : {"/xtion1", "/xtion2", "/xtion3"}) {
    EXPECT_GE(counts[sensor + "/skeletons"], 60) << sensor;  // 2 s at 30 Hz
    EXPECT_LE(counts[sensor + "/skeletons"], 61) << sensor;
    EXPECT_EQ(stamps[sensor + "/skeletons"], stamps[sensor + "/user_mask"]) << sensor;
    EXPECT_EQ(stamps[sensor + "/skeletons"], stamps[sensor + "/camera_info"]) << sensor;
  }
  EXPECT_EQ(summary.captures, counts["/xtion1/skeletons"] + counts["/xtion2/skeletons"] +
                                  counts["/xtion3/skeletons"]);
}

TEST(SimulationBag, SameSeedSameBagOtherSeedOther) {
  const std::string a = testing::TempDir() + "simulation_seed_a.bag";
  const std::string b = testing::TempDir() + "simulation_seed_b.bag";
  const std::string c = testing::TempDir() + "simulation_seed_c.bag";
  sf::writeSimulationBag(options(7, a));
  sf::writeSimulationBag(options(7, b));
  sf::writeSimulationBag(options(8, c));
  const auto first = contents(a);
  EXPECT_GT(first.size(), 700u);
  EXPECT_TRUE(first == contents(b));
  EXPECT_FALSE(first == contents(c));
}

TEST(SimulationBag, BadRigFileIsNamed) {
  sf::SimulationBagOptions bad = options(1, testing::TempDir() + "never.bag");
  bad.simulation.rig_file = "/nonexistent/rig.yaml";
  try {
    sf::writeSimulationBag(bad);
    FAIL() << "a missing rig file was accepted";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/rig.yaml"), std::string::npos);
  }
}
