// rostest: the fusion nodelet of fusion.launch (in a manager of its own, bond on) survives one
// sensor flooding its topics while the machine's CPUs are busy, and never publishes the absurd
// joints of the flood. `load_processes` busy-looping shell processes run from the start (the
// nodelet is loaded under load too); once the fusion has published, the test republishes one
// capture of the flooded sensor (skeletons, user_mask, camera_info, freshly stamped; the left
// hand at 1e30 m and the head at 1e6 m) at `flood_rate` for `flood_duration` seconds. It
// asserts that the fused output keeps going (at least `min_rate` in every `window` of the
// flood, and after it), that the flooded sensor fuses again within 8 s of the flood's end, that
// no fused joint is farther than `max_joint_distance` from every sensor, that the fusion's
// diagnostics count the flooded sensor's refused joints, that no
// bond of the manager broke (a broken bond publishes active=false on <manager>/bond, and its
// loader exits), that the nodelet is still loaded and its loader still runs. It prints the
// longest gap between two heartbeats of each end of the bond. Private parameters:
//   ~sensor (flooded sensor's namespace, xtion3), ~flood_rate (Hz, 2000), ~flood_duration (s, 30),
//   ~load_processes (busy processes, 4), ~window (s, 5), ~min_rate (Hz, 10),
//   ~max_joint_distance (m, 10), ~manager (/fusion_manager), ~nodelet (/fusion)
#include <bond/Status.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <nodelet/NodeletList.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "skeleton_fusion/SkeletonArray.h"
#include "paced_publishing.h"

extern char** environ;

namespace sf = skeleton_fusion;

namespace {

// `count` shell processes that spin until stopped (killed by their pids, one by one). Each in
// a session of its own, as roslaunch starts nodes and as other users' jobs run: the kernel's
// autogroup scheduling shares the CPUs between sessions first, so busy processes in the test's
// session would only compete with the test.
class CpuLoad {
 public:
  explicit CpuLoad(int count) {
    char shell[] = "/bin/sh", flag[] = "-c", loop[] = "while :; do :; done";
    char* argv[] = {shell, flag, loop, nullptr};
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSID);
    for (int k = 0; k < count; ++k) {
      pid_t pid = 0;
      if (posix_spawn(&pid, "/bin/sh", nullptr, &attributes, argv, environ) == 0) pids_.push_back(pid);
    }
    posix_spawnattr_destroy(&attributes);
  }
  ~CpuLoad() {
    for (pid_t pid : pids_) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
  size_t running() const { return pids_.size(); }

 private:
  std::vector<pid_t> pids_;
};

// One capture of a sensor, as its three topics give it.
struct Capture {
  sf::SkeletonArray::ConstPtr skeletons;
  sensor_msgs::Image::ConstPtr mask;
  sensor_msgs::CameraInfo::ConstPtr info;
};

// The sensor's next capture (its three messages of one stamp), within 10 s.
Capture nextCapture(ros::NodeHandle& nh, const std::string& sensor) {
  std::mutex mutex;
  Capture capture;
  auto skeletons = nh.subscribe<sf::SkeletonArray>(sensor + "/skeletons", 1,
      [&](const sf::SkeletonArray::ConstPtr& m) { std::lock_guard<std::mutex> l(mutex); capture.skeletons = m; });
  auto mask = nh.subscribe<sensor_msgs::Image>(sensor + "/user_mask", 1,
      [&](const sensor_msgs::Image::ConstPtr& m) { std::lock_guard<std::mutex> l(mutex); capture.mask = m; });
  auto info = nh.subscribe<sensor_msgs::CameraInfo>(sensor + "/camera_info", 1,
      [&](const sensor_msgs::CameraInfo::ConstPtr& m) { std::lock_guard<std::mutex> l(mutex); capture.info = m; });
  const ros::WallTime start = ros::WallTime::now();
  while (ros::WallTime::now() - start < ros::WallDuration(10.0)) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (capture.skeletons && capture.mask && capture.info &&
          capture.skeletons->header.stamp == capture.mask->header.stamp &&
          capture.mask->header.stamp == capture.info->header.stamp && !capture.skeletons->skeletons.empty()) {
        return capture;
      }
    }
    ros::WallDuration(0.01).sleep();
  }
  return Capture();
}

// Where the sensors of the fusion (its ~sensors) are in its world frame, from TF.
std::vector<Eigen::Vector3d> sensorPositions(const std::string& nodelet) {
  std::vector<std::string> sensors;
  ros::param::get(nodelet + "/sensors", sensors);
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  std::vector<Eigen::Vector3d> positions;
  for (const std::string& sensor : sensors) {
    const std::string frame = sensor.substr(sensor.rfind('/') + 1) + "_depth_optical_frame";
    const geometry_msgs::TransformStamped transform =
        buffer.lookupTransform("world", frame, ros::Time(0), ros::Duration(10.0));
    positions.emplace_back(transform.transform.translation.x, transform.transform.translation.y,
                           transform.transform.translation.z);
  }
  return positions;
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The value of `key` in the status whose name ends with `suffix`; NaN when there is none.
double diagnosticValue(const diagnostic_msgs::DiagnosticArray& array, const std::string& suffix,
                       const std::string& key) {
  for (const auto& status : array.status) {
    if (!endsWith(status.name, suffix)) continue;
    for (const auto& value : status.values) {
      if (value.key == key) return std::atof(value.value.c_str());
    }
  }
  return NAN;
}

}  // namespace

TEST(FusionUnderLoad, NodeletSurvivesAFloodedSensorOnABusyMachine) {
  ros::NodeHandle nh, pnh("~");
  std::string sensor = "xtion3", manager = "/fusion_manager", nodelet = "/fusion";
  double flood_rate = 2000.0, flood_duration = 30.0, window = 5.0, min_rate = 10.0;
  double max_joint_distance = 10.0;
  int load_processes = 4;
  pnh.param("sensor", sensor, sensor);
  pnh.param("flood_rate", flood_rate, flood_rate);
  pnh.param("flood_duration", flood_duration, flood_duration);
  pnh.param("load_processes", load_processes, load_processes);
  pnh.param("window", window, window);
  pnh.param("min_rate", min_rate, min_rate);
  pnh.param("max_joint_distance", max_joint_distance, max_joint_distance);
  pnh.param("manager", manager, manager);
  pnh.param("nodelet", nodelet, nodelet);

  // The load from the start: the nodelet is loaded, and its bond formed, on a busy machine too.
  CpuLoad load(load_processes);
  ASSERT_EQ(load.running(), static_cast<size_t>(load_processes));

  std::mutex mutex;
  long fused = 0, implausible = 0, broken_bond_messages = 0, fusion_diagnostics = 0;
  int sensor_level = -1;  // of the flooded sensor's status, -1 before one came
  double refused_joints = NAN;
  std::string broken_bond, implausible_joint;
  std::vector<Eigen::Vector3d> sensors;  // set before the flood
  auto fused_sub = nh.subscribe<sf::SkeletonArray>("fusion/skeletons", 100,
      [&](const sf::SkeletonArray::ConstPtr& array) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!array->skeletons.empty()) ++fused;
        if (sensors.empty()) return;
        for (const sf::Skeleton& skeleton : array->skeletons) {
          for (int joint = 0; joint < sf::Skeleton::JOINT_COUNT; ++joint) {
            if (!(skeleton.confidences[joint] > 0.0f)) continue;
            const Eigen::Vector3d position(skeleton.positions[joint].x, skeleton.positions[joint].y,
                                           skeleton.positions[joint].z);
            double nearest = INFINITY;
            for (const Eigen::Vector3d& at : sensors) nearest = std::min(nearest, (position - at).norm());
            if (nearest <= max_joint_distance) continue;
            ++implausible;
            implausible_joint = "joint " + std::to_string(joint) + " at " + std::to_string(nearest) + " m";
          }
        }
      });
  // A broken bond publishes active=false from the end that broke it; the heartbeats' stamps
  // (the sender's clock when its heartbeat timer fired) show how late each end sent.
  std::map<std::string, ros::Time> last_sent;
  std::map<std::string, double> longest_gap;
  auto bond_sub = nh.subscribe<bond::Status>(manager + "/bond", 100,
      [&](const bond::Status::ConstPtr& status) {
        const std::string sender = status->id + " " + status->instance_id;
        std::lock_guard<std::mutex> lock(mutex);
        if (last_sent.count(sender)) {
          longest_gap[sender] = std::max(longest_gap[sender], (status->header.stamp - last_sent[sender]).toSec());
        }
        last_sent[sender] = status->header.stamp;
        if (status->active) return;
        ++broken_bond_messages;
        broken_bond = sender;
      });
  auto diagnostics_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& array) {
        const double refused = diagnosticValue(*array, ": sensor " + sensor,
                                               "joints refused (farther than max_joint_distance)");
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& status : array->status) {
          if (endsWith(status.name, ": sensor " + sensor)) sensor_level = status.level;
        }
        if (!std::isnan(diagnosticValue(*array, ": fusion", "output rate (Hz)"))) ++fusion_diagnostics;
        if (!std::isnan(refused)) refused_joints = refused;
      });
  ros::AsyncSpinner spinner(2);
  spinner.start();

  auto fusedCount = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return fused;
  };
  const ros::WallTime start = ros::WallTime::now();
  while (fusedCount() == 0 && ros::WallTime::now() - start < ros::WallDuration(30.0)) {
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GT(fusedCount(), 0) << "no fused skeleton within 30 s";
  const Capture capture = nextCapture(nh, sensor);
  ASSERT_TRUE(capture.skeletons) << "no capture of " << sensor << " with a skeleton within 10 s";
  {
    const std::vector<Eigen::Vector3d> positions = sensorPositions(nodelet);
    std::lock_guard<std::mutex> lock(mutex);
    sensors = positions;
  }
  ASSERT_FALSE(sensors.empty());

  // The flood: the same capture again and again, freshly stamped, with two absurd joints.
  sf::SkeletonArray skeletons = *capture.skeletons;
  skeletons.skeletons[0].positions[sf::Skeleton::LEFT_HAND].z = 1e30;
  skeletons.skeletons[0].positions[sf::Skeleton::HEAD].x = 1e6;
  skeletons.skeletons[0].confidences[sf::Skeleton::LEFT_HAND] = 1.0f;
  skeletons.skeletons[0].confidences[sf::Skeleton::HEAD] = 1.0f;
  sensor_msgs::Image mask = *capture.mask;
  sensor_msgs::CameraInfo info = *capture.info;
  ros::Publisher skeletons_pub = nh.advertise<sf::SkeletonArray>(sensor + "/skeletons", 10);
  ros::Publisher mask_pub = nh.advertise<sensor_msgs::Image>(sensor + "/user_mask", 10);
  ros::Publisher info_pub = nh.advertise<sensor_msgs::CameraInfo>(sensor + "/camera_info", 10);
  ros::WallDuration(1.0).sleep();  // the fusion connects to the new publishers
  std::atomic<bool> flooding{true};
  long flooded = 0;
  std::thread flood([&] {
    const ros::WallDuration period(1.0 / flood_rate);
    ros::WallTime next = ros::WallTime::now();
    while (flooding) {
      skeletons.header.stamp = mask.header.stamp = info.header.stamp = ros::Time::now();
      skeletons_pub.publish(skeletons);
      mask_pub.publish(mask);
      info_pub.publish(info);
      ++flooded;
      sf::test::waitForNextTick(&next, period);
    }
  });
  std::vector<double> window_rates;
  const int windows = std::max(1, static_cast<int>(flood_duration / window));
  for (int k = 0; k < windows; ++k) {
    const long before = fusedCount();
    ros::WallDuration(window).sleep();
    window_rates.push_back((fusedCount() - before) / window);
  }
  flooding = false;
  flood.join();
  // The flooded sensor is listened to again, and fuses, once its flood is over.
  const ros::WallTime flood_end = ros::WallTime::now();
  auto sensorLevel = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return sensor_level;
  };
  while (sensorLevel() != diagnostic_msgs::DiagnosticStatus::OK &&
         ros::WallTime::now() - flood_end < ros::WallDuration(8.0)) {
    ros::WallDuration(0.1).sleep();
  }
  const double rejoined_after = (ros::WallTime::now() - flood_end).toSec();
  EXPECT_EQ(sensorLevel(), diagnostic_msgs::DiagnosticStatus::OK)
      << sensor << " does not fuse again within 8 s of the end of its flood";
  const long before = fusedCount();
  ros::WallDuration(2.0).sleep();
  const double after_rate = (fusedCount() - before) / 2.0;

  std::string rates;
  for (double rate : window_rates) rates += " " + std::to_string(static_cast<int>(std::lround(rate)));
  ROS_INFO("under load: %d busy processes; flood of %.0f Hz asked, %.0f Hz sent; fused output "
           "per %.0f s window (Hz):%s; %s fusing again %.1f s after the flood, then %.0f Hz",
           load_processes, flood_rate, flooded / (windows * window), window, rates.c_str(),
           sensor.c_str(), rejoined_after, after_rate);
  for (size_t k = 0; k < window_rates.size(); ++k) {
    EXPECT_GE(window_rates[k], min_rate) << "window " << k + 1 << " of the flood";
  }
  EXPECT_GE(after_rate, min_rate) << "after the flood";
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& entry : longest_gap) {
      ROS_INFO("bond %s: longest gap between two heartbeats %.2f s", entry.first.c_str(), entry.second);
    }
    EXPECT_EQ(broken_bond_messages, 0) << "a bond of " << manager << " broke: " << broken_bond;
    EXPECT_GT(fusion_diagnostics, 0) << "no fusion status in /diagnostics";
    EXPECT_EQ(implausible, 0) << "fused joints farther than " << max_joint_distance
                              << " m from every sensor, e.g. " << implausible_joint;
    EXPECT_GT(refused_joints, 0.0) << "the diagnostics of " << sensor << " count no refused joint";
  }
  nodelet::NodeletList list;
  ASSERT_TRUE(ros::service::call(manager + "/list", list)) << manager << "/list";
  EXPECT_NE(std::find(list.response.nodelets.begin(), list.response.nodelets.end(), nodelet),
            list.response.nodelets.end()) << nodelet << " is no longer loaded in " << manager;
  std::vector<std::string> nodes;
  ASSERT_TRUE(ros::master::getNodes(nodes));
  EXPECT_NE(std::find(nodes.begin(), nodes.end(), nodelet), nodes.end())
      << "the loader of " << nodelet << " has exited";
  spinner.stop();
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_fusion_under_load");
  return RUN_ALL_TESTS();
}
