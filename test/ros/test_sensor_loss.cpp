// rostest: a sensor lost half-way and back again. The test relays one sensor's three topics
// to the fusion (the others go straight), stops relaying for a while, then relays again. The
// fused output must keep the sensors' full rate in each phase, the sensor must show as silent
// in /diagnostics while it is gone and as fusing once it is back. Private parameters:
//   ~sensor (relayed sensor's namespace, xtion3), ~relay_prefix (relay/), ~phase (s, 4),
//   ~settle (s after each change that is not judged, 1.5), ~min_rate (Hz, 25)
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <atomic>
#include <mutex>
#include <vector>

#include "skeleton_fusion/SkeletonArray.h"

namespace sf = skeleton_fusion;

namespace {

// Subscribes to `from` and republishes every message on `to` while `enabled`.
template <typename Message>
struct Relay {
  ros::Publisher publisher;
  ros::Subscriber subscriber;
  Relay(ros::NodeHandle& nh, const std::string& from, const std::string& to,
        const std::atomic<bool>* enabled) {
    publisher = nh.advertise<Message>(to, 10);
    subscriber = nh.subscribe<Message>(from, 10, [this, enabled](const typename Message::ConstPtr& m) {
      if (*enabled) publisher.publish(m);
    });
  }
};

// The level of the diagnostics status whose name ends with `suffix`, -1 when none came.
int levelOf(const diagnostic_msgs::DiagnosticArray& array, const std::string& suffix) {
  for (const auto& status : array.status) {
    if (status.name.size() >= suffix.size() &&
        status.name.compare(status.name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      return status.level;
    }
  }
  return -1;
}

}  // namespace

TEST(SensorLoss, OutputKeepsItsRateWhileASensorIsGoneAndTheSensorRejoins) {
  ros::NodeHandle nh, pnh("~");
  std::string sensor = "xtion3", prefix = "relay/";
  double phase = 4.0, settle = 1.5, min_rate = 25.0;
  pnh.param("sensor", sensor, sensor);
  pnh.param("relay_prefix", prefix, prefix);
  pnh.param("phase", phase, phase);
  pnh.param("settle", settle, settle);
  pnh.param("min_rate", min_rate, min_rate);

  std::atomic<bool> relaying{true};
  Relay<sf::SkeletonArray> skeletons(nh, sensor + "/skeletons", prefix + sensor + "/skeletons", &relaying);
  Relay<sensor_msgs::Image> masks(nh, sensor + "/user_mask", prefix + sensor + "/user_mask", &relaying);
  Relay<sensor_msgs::CameraInfo> infos(nh, sensor + "/camera_info", prefix + sensor + "/camera_info", &relaying);

  std::mutex mutex;
  long fused = 0;
  int sensor_level = -1;
  auto fused_sub = nh.subscribe<sf::SkeletonArray>("fusion/skeletons", 100,
      [&](const sf::SkeletonArray::ConstPtr&) {
        std::lock_guard<std::mutex> lock(mutex);
        ++fused;
      });
  auto diagnostics_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& array) {
        const int level = levelOf(*array, "sensor " + prefix + sensor);
        if (level < 0) return;
        std::lock_guard<std::mutex> lock(mutex);
        sensor_level = level;
      });
  ros::AsyncSpinner spinner(2);
  spinner.start();

  const ros::WallTime start = ros::WallTime::now();
  while (ros::WallTime::now() - start < ros::WallDuration(30.0)) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (fused > 0 && sensor_level == diagnostic_msgs::DiagnosticStatus::OK) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_GT(fused, 0) << "no fused skeleton within 30 s";
    ASSERT_EQ(sensor_level, diagnostic_msgs::DiagnosticStatus::OK)
        << "the relayed sensor never showed as fusing in /diagnostics";
  }
  // Rate over one phase, after the settling time; and the sensor's diagnostics level at its end.
  auto measure = [&](bool relay, const char* name) {
    relaying = relay;
    ros::WallDuration(settle).sleep();
    long before;
    {
      std::lock_guard<std::mutex> lock(mutex);
      before = fused;
    }
    ros::WallDuration(phase - settle).sleep();
    std::lock_guard<std::mutex> lock(mutex);
    const double rate = (fused - before) / (phase - settle);
    ROS_INFO("sensor loss: %s: %.1f Hz, sensor diagnostics level %d", name, rate, sensor_level);
    EXPECT_GT(rate, min_rate) << name;
    return sensor_level;
  };
  EXPECT_EQ(measure(true, "all sensors"), diagnostic_msgs::DiagnosticStatus::OK);
  EXPECT_EQ(measure(false, "sensor gone"), diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_EQ(measure(true, "sensor back"), diagnostic_msgs::DiagnosticStatus::OK);
  spinner.stop();
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sensor_loss");
  return RUN_ALL_TESTS();
}
