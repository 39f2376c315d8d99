#include <gtest/gtest.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <map>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/ros/simulation_bag.h"
#include "skeleton_fusion/ros/simulation_messages.h"
#include "skeleton_fusion/sim/simulation_spec.h"

namespace sf = skeleton_fusion;
namespace sim = skeleton_fusion::sim;

namespace {

sf::SimulationBagOptions options(unsigned seed, const std::string& output) {
  sf::SimulationBagOptions result;
  result.simulation.rig_file = SKELETON_FUSION_SOURCE_DIR "/config/rig_3_xtion.yaml";
  result.simulation.errors_file = SKELETON_FUSION_SOURCE_DIR "/config/nite_error_model.yaml";
  result.simulation.motions = {"builtin:squats"};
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

// --depth: 16UC1 millimetres (as openni2_camera and the Xtion driver publish), each image with
// a depth/camera_info of its stamp and resolution; the pixels are the simulator's metres,
// rounded to the millimetre, 0 where nothing was hit.
TEST(SimulationBag, DepthIsMillimetresInSixteenBitsWithItsCameraInfo) {
  const std::string path = testing::TempDir() + "simulation_depth.bag";
  sf::SimulationBagOptions with_depth = options(5, path);
  with_depth.simulation.duration = 0.5;
  with_depth.simulation.depth_images = true;
  sf::writeSimulationBag(with_depth);

  std::map<std::pair<std::string, ros::Time>, sensor_msgs::Image::ConstPtr> depths;
  std::map<std::string, std::vector<ros::Time>> stamps;
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  for (const rosbag::MessageInstance& message : rosbag::View(bag)) {
    const std::string& topic = message.getTopic();
    if (topic.find("/depth/") == std::string::npos) continue;
    if (auto image = message.instantiate<sensor_msgs::Image>()) {
      EXPECT_EQ(topic.substr(7), "/depth/image_raw");
      stamps[topic].push_back(image->header.stamp);
      depths[{topic.substr(0, 7), image->header.stamp}] = image;
      EXPECT_EQ(image->header.frame_id, topic.substr(1, 6) + "_depth_optical_frame");
      EXPECT_EQ(image->encoding, "16UC1");
      EXPECT_EQ(image->is_bigendian, 0);
      ASSERT_EQ(image->width, 320u);
      ASSERT_EQ(image->height, 240u);
      ASSERT_EQ(image->step, 640u);
      ASSERT_EQ(image->data.size(), 640u * 240u);
    } else if (auto info = message.instantiate<sensor_msgs::CameraInfo>()) {
      EXPECT_EQ(topic.substr(7), "/depth/camera_info");
      stamps[topic].push_back(info->header.stamp);
      EXPECT_EQ(info->header.frame_id, topic.substr(1, 6) + "_depth_optical_frame");
      EXPECT_EQ(info->width, 320u);
      EXPECT_EQ(info->height, 240u);
      EXPECT_NEAR(info->K[0], 285.15, 1e-9);  // rig_3_xtion's, at 320x240
    }
  }
  for (const std::string sensor : {"/xtion1", "/xtion2", "/xtion3"}) {
    EXPECT_GE(stamps[sensor + "/depth/image_raw"].size(), 15u) << sensor;
    EXPECT_EQ(stamps[sensor + "/depth/image_raw"], stamps[sensor + "/depth/camera_info"]) << sensor;
  }

  // The same simulation, in metres, against the bag's millimetres.
  sim::RigSimulator simulator = sim::makeSimulator(with_depth.simulation);
  sim::SensorCapture capture;
  long compared = 0, hits = 0;
  while (simulator.next(&capture)) {
    const std::string sensor = "/" + simulator.rig().sensors[capture.sensor].name;
    const auto found = depths.find({sensor, sf::simulationTime(capture.stamp)});
    ASSERT_NE(found, depths.end()) << sensor << " at " << capture.stamp;
    const std::vector<uint8_t>& data = found->second->data;
    ASSERT_EQ(capture.depth.depth.size() * 2, data.size());
    for (size_t i = 0; i < capture.depth.depth.size(); ++i) {
      const int millimetres = data[2 * i] | data[2 * i + 1] << 8;
      const float metres = capture.depth.depth[i];
      ASSERT_EQ(millimetres, metres > 0.0f ? std::lround(1000.0 * metres) : 0)
          << sensor << " pixel " << i << ": " << metres << " m";
      hits += millimetres > 0 ? 1 : 0;
    }
    ++compared;
  }
  EXPECT_EQ(compared, static_cast<long>(depths.size()));
  EXPECT_GT(hits, compared * 1000) << "the body covers over 1000 pixels per image";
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
