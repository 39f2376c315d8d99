// rostest: one misbehaving sensor never degrades the others (issue 15). The test relays one
// sensor's three topics (skeletons, user_mask, camera_info) to the fusion under another name
// (the other sensors go straight) and corrupts them case by case, each for `fault` seconds,
// then relays them healthy for `healthy` seconds:
//   back    stamps running backwards from half a second before the case began
//   zero    stamp 0
//   behind  the clock 2 s behind
//   ahead   the clock 2 s ahead
//   future  stamps 1000 s in the future
//   flood   the sensor's latest capture republished at `flood_rate` Hz, freshly stamped, on
//           top of its own captures
// The stamp of a capture is changed alike on its three messages, so they still pair. For each
// case it asserts that the fusion lives, that the fused output rate during and after the case
// stays within [min_rate_ratio, max_rate_ratio] of the baseline measured before the first case
// (the rate of fused instants: messages stamped less than instant_gap after the last instant
// counted are of that instant, for on a machine so busy that one sensor's capture comes after its group has gone out
// partial, the healthy rig gives two messages of one instant now and then; the messages' rate
// is printed too), that the relayed sensor's captures are fused no more often than that,
// that no fused value is NaN or infinite, that the sensor's /diagnostics status shows ERROR
// with the case's reason during it, and that the sensor is back to OK (fused) within
// max_recovery seconds of the case's end. Latencies are printed, not judged (a timed
// assertion on this shared machine is noise, STYLE.md): the fusion's own p99 (its diagnostics:
// publish minus the group's last arrival, over its last 512 frames) at the end of each case,
// and the fused messages' as the test receives them (receipt minus stamp, which holds the
// simulator's, the relay's and the flooding test's own delays).
// It prints a table per case. Private parameters:
//   ~sensor (xtion3), ~relay_prefix (relay/), ~cases (list, or names separated by commas; all
//   six; "none" is a control, relayed healthy), ~baseline (s, 4),
//   ~fault (s, 4), ~healthy (s, 3), ~flood_rate (Hz, 2000), ~min_rate_ratio (0.9),
//   ~max_rate_ratio (1.1), ~instant_gap (s, 0.02), ~max_recovery (s, 2),
//   ~nodelet (/fusion),
//   ~check (true; false: only print the table, e.g. against an older build of the fusion)
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "skeleton_fusion/SkeletonArray.h"
#include "paced_publishing.h"

namespace sf = skeleton_fusion;

namespace {

enum class Fault { kNone, kBack, kZero, kBehind, kAhead, kFuture, kFlood };

struct Case {
  std::string name;
  Fault fault;
  std::string reason;  // a part of the sensor's ERROR status during the case
};

const std::vector<Case>& allCases() {
  static const std::vector<Case> cases = {
      {"back", Fault::kBack, "stamps went back by"},
      {"zero", Fault::kZero, "stamp 0"},
      {"behind", Fault::kBehind, "clock 2.0 s behind the rig"},
      {"ahead", Fault::kAhead, "clock 2.0 s ahead of the rig"},
      {"future", Fault::kFuture, "clock 1000 s ahead of the rig"},
      {"flood", Fault::kFlood, ""},  // "thinned: ..." or "flooding: ..."
  };
  return cases;
}

// Relays one sensor's captures, changing their stamps as the current fault says.
class FaultyRelay {
 public:
  FaultyRelay(ros::NodeHandle& nh, const std::string& sensor, const std::string& prefix) {
    skeletons_pub_ = nh.advertise<sf::SkeletonArray>(prefix + sensor + "/skeletons", 20);
    mask_pub_ = nh.advertise<sensor_msgs::Image>(prefix + sensor + "/user_mask", 20);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>(prefix + sensor + "/camera_info", 20);
    skeletons_sub_ = nh.subscribe<sf::SkeletonArray>(sensor + "/skeletons", 20,
        [this](const sf::SkeletonArray::ConstPtr& m) { relay(*m, skeletons_pub_, &last_skeletons_); });
    mask_sub_ = nh.subscribe<sensor_msgs::Image>(sensor + "/user_mask", 20,
        [this](const sensor_msgs::Image::ConstPtr& m) { relay(*m, mask_pub_, &last_mask_); });
    info_sub_ = nh.subscribe<sensor_msgs::CameraInfo>(sensor + "/camera_info", 20,
        [this](const sensor_msgs::CameraInfo::ConstPtr& m) { relay(*m, info_pub_, &last_info_); });
  }
  ~FaultyRelay() { stopFlood(); }

  void setFault(Fault fault, double rate) {
    stopFlood();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      fault_ = fault;
      since_ = ros::Time::now();
    }
    if (fault == Fault::kFlood) {
      flooding_ = true;
      flood_ = std::thread([this, rate] { flood(rate); });
    }
  }
  long flooded() const { return flooded_; }

 private:
  ros::Time stampFor(const ros::Time& stamp) {
    switch (fault_) {
      case Fault::kBack: return ros::Time(std::max(1e-3, since_.toSec() - 0.5 - (stamp - since_).toSec()));
      case Fault::kZero: return ros::Time(0);
      case Fault::kBehind: return stamp - ros::Duration(2.0);
      case Fault::kAhead: return stamp + ros::Duration(2.0);
      case Fault::kFuture: return stamp + ros::Duration(1000.0);
      default: return stamp;
    }
  }

  template <typename Message>
  void relay(const Message& message, ros::Publisher& publisher, Message* last) {
    Message copy = message;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      *last = message;
      copy.header.stamp = stampFor(message.header.stamp);
    }
    publisher.publish(copy);
  }

  void flood(double rate) {
    sf::SkeletonArray skeletons;
    sensor_msgs::Image mask;
    sensor_msgs::CameraInfo info;
    const ros::WallDuration period(1.0 / rate);
    ros::WallTime next = ros::WallTime::now();
    while (flooding_) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        skeletons = last_skeletons_;
        mask = last_mask_;
        info = last_info_;
      }
      skeletons.header.stamp = mask.header.stamp = info.header.stamp = ros::Time::now();
      skeletons_pub_.publish(skeletons);
      mask_pub_.publish(mask);
      info_pub_.publish(info);
      ++flooded_;
      sf::test::waitForNextTick(&next, period);
    }
  }

  void stopFlood() {
    flooding_ = false;
    if (flood_.joinable()) flood_.join();
  }

  std::mutex mutex_;
  Fault fault_ = Fault::kNone;
  ros::Time since_;
  sf::SkeletonArray last_skeletons_;
  sensor_msgs::Image last_mask_;
  sensor_msgs::CameraInfo last_info_;
  ros::Publisher skeletons_pub_, mask_pub_, info_pub_;
  ros::Subscriber skeletons_sub_, mask_sub_, info_sub_;
  std::atomic<bool> flooding_{false};
  std::atomic<long> flooded_{0};
  std::thread flood_;
};

struct Fused {
  double received;  // wall clock
  double stamp;
  double latency;   // s, receipt (ROS time) minus stamp
};

struct Status {
  double received;
  int level;
  std::string message;
  double fused;  // its "captures fused" counter
};

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const double rank = p / 100.0 * (values.size() - 1);
  const size_t low = static_cast<size_t>(std::floor(rank));
  const size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (rank - low) * (values[high] - values[low]);
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool finite(const sf::SkeletonArray& array) {
  for (const sf::Skeleton& skeleton : array.skeletons) {
    for (int joint = 0; joint < sf::Skeleton::JOINT_COUNT; ++joint) {
      const auto& p = skeleton.positions[joint];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
          !std::isfinite(skeleton.confidences[joint])) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

TEST(FaultIsolation, OneSensorsFaultsCostTheOthersNothing) {
  ros::NodeHandle nh, pnh("~");
  std::string sensor = "xtion3", prefix = "relay/", nodelet = "/fusion";
  double baseline = 4.0, fault = 4.0, healthy = 3.0, flood_rate = 2000.0;
  double min_ratio = 0.9, max_ratio = 1.1, max_recovery = 2.0, instant_gap = 0.02;
  bool check = true;
  std::vector<std::string> case_names;
  pnh.param("sensor", sensor, sensor);
  pnh.param("relay_prefix", prefix, prefix);
  pnh.param("baseline", baseline, baseline);
  pnh.param("fault", fault, fault);
  pnh.param("healthy", healthy, healthy);
  pnh.param("flood_rate", flood_rate, flood_rate);
  pnh.param("min_rate_ratio", min_ratio, min_ratio);
  pnh.param("max_rate_ratio", max_ratio, max_ratio);
  pnh.param("max_recovery", max_recovery, max_recovery);
  pnh.param("instant_gap", instant_gap, instant_gap);
  pnh.param("nodelet", nodelet, nodelet);
  pnh.param("check", check, check);
  if (!pnh.getParam("cases", case_names)) {  // a list, or names separated by commas
    std::string names;
    pnh.getParam("cases", names);
    for (size_t from = 0; from < names.size();) {
      const size_t comma = std::min(names.find(',', from), names.size());
      if (comma > from) case_names.push_back(names.substr(from, comma - from));
      from = comma + 1;
    }
  }
  std::vector<Case> cases;
  if (case_names.empty()) cases = allCases();
  for (const std::string& name : case_names) {
    if (name == "none") cases.push_back({"none", Fault::kNone, ""});  // a control: relayed healthy
    for (const Case& c : allCases()) {
      if (c.name == name) cases.push_back(c);
    }
  }
  ASSERT_FALSE(cases.empty()) << "~cases names none of back, zero, behind, ahead, future, flood, none";

  FaultyRelay relay(nh, sensor, prefix);
  std::mutex mutex;
  std::vector<Fused> fused;
  long non_finite = 0;
  std::vector<Status> statuses;  // of the relayed sensor
  double fusion_latency_p99 = NAN;  // ms, the fusion's own, latest
  auto fused_sub = nh.subscribe<sf::SkeletonArray>("fusion/skeletons", 200,
      [&](const sf::SkeletonArray::ConstPtr& array) {
        const double latency = (ros::Time::now() - array->header.stamp).toSec();
        std::lock_guard<std::mutex> lock(mutex);
        if (!finite(*array)) ++non_finite;
        if (!array->skeletons.empty()) {
          fused.push_back({ros::WallTime::now().toSec(), array->header.stamp.toSec(), latency});
        }
      });
  auto diagnostics_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 50,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& array) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& status : array->status) {
          if (endsWith(status.name, "sensor " + prefix + sensor)) {
            double fused_captures = NAN;
            for (const auto& value : status.values) {
              if (value.key == "captures fused") fused_captures = std::atof(value.value.c_str());
            }
            statuses.push_back({ros::WallTime::now().toSec(), status.level, status.message, fused_captures});
          }
          if (endsWith(status.name, ": fusion")) {
            for (const auto& value : status.values) {
              if (value.key == "latency p99 (ms)") fusion_latency_p99 = std::atof(value.value.c_str());
            }
          }
        }
      });
  ros::AsyncSpinner spinner(3);
  spinner.start();

  auto sensorOk = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return !fused.empty() && !statuses.empty() && statuses.back().level == diagnostic_msgs::DiagnosticStatus::OK;
  };
  const ros::WallTime start = ros::WallTime::now();
  while (!sensorOk() && ros::WallTime::now() - start < ros::WallDuration(40.0)) ros::WallDuration(0.05).sleep();
  ASSERT_TRUE(sensorOk()) << "no fused output with the relayed sensor OK in /diagnostics within 40 s";
  ros::WallDuration(1.0).sleep();

  // Rate of fused instants and of messages (Hz), latency p99 (ms) of the fused output, and the
  // rate the relayed sensor's captures were fused at, between two wall times.
  auto measure = [&](double from, double to, double* instants, double* messages, double* p99,
                     double* sensor_fused) {
    std::lock_guard<std::mutex> lock(mutex);
    std::vector<double> latencies, stamps;
    for (const Fused& f : fused) {
      if (f.received < from || f.received >= to) continue;
      latencies.push_back(f.latency);
      stamps.push_back(f.stamp);
    }
    std::sort(stamps.begin(), stamps.end());
    long distinct = 0;
    double counted = -INFINITY;  // the stamp of the instant last counted
    for (double stamp : stamps) {
      if (stamp - counted < instant_gap) continue;
      ++distinct;
      counted = stamp;
    }
    *instants = distinct / (to - from);
    *messages = latencies.size() / (to - from);
    *p99 = 1e3 * percentile(latencies, 99.0);
    const Status* first = nullptr;
    const Status* last = nullptr;
    for (const Status& status : statuses) {
      if (status.received < from || status.received > to || std::isnan(status.fused)) continue;
      if (first == nullptr) first = &status;
      last = &status;
    }
    *sensor_fused = first != nullptr && last->received > first->received
                        ? (last->fused - first->fused) / (last->received - first->received)
                        : NAN;
  };
  auto now = [] { return ros::WallTime::now().toSec(); };
  const double baseline_start = now();
  ros::WallDuration(baseline).sleep();
  double baseline_rate = 0.0, baseline_messages = 0.0, baseline_p99 = 0.0, baseline_sensor = 0.0;
  measure(baseline_start, now(), &baseline_rate, &baseline_messages, &baseline_p99, &baseline_sensor);
  ASSERT_GT(baseline_rate, 5.0) << "the healthy rig's fused output";
  double baseline_fusion_p99 = NAN;
  {
    std::lock_guard<std::mutex> lock(mutex);
    baseline_fusion_p99 = fusion_latency_p99;
  }

  struct Row {
    std::string name;
    double during, after, during_messages, after_messages, sensor_during, sensor_after;
    double p99, fusion_p99, recovery;
    bool reason_seen;
    std::string message;
  };
  std::vector<Row> rows;
  for (const Case& c : cases) {
    const double fault_start = now();
    relay.setFault(c.fault, flood_rate);
    ros::WallDuration(fault).sleep();
    const double fault_end = now();
    relay.setFault(Fault::kNone, flood_rate);
    Row row{c.name, 0, 0, 0, 0, NAN, NAN, 0, NAN, NAN, false, ""};
    measure(fault_start, fault_end, &row.during, &row.during_messages, &row.p99, &row.sensor_during);
    {
      std::lock_guard<std::mutex> lock(mutex);
      row.fusion_p99 = fusion_latency_p99;
      for (const Status& status : statuses) {
        if (status.received < fault_start + 0.2 || status.received > fault_end + 0.2) continue;
        const bool matches = c.reason.empty()
                                 ? status.message.find("thinned") != std::string::npos ||
                                       status.message.find("flooding") != std::string::npos
                                 : status.message.find(c.reason) != std::string::npos;
        if (status.level == diagnostic_msgs::DiagnosticStatus::ERROR && matches) row.reason_seen = true;
        if (row.message.empty() || status.level == diagnostic_msgs::DiagnosticStatus::ERROR) row.message = status.message;
      }
    }
    // Back to OK: the first OK status after the case's end.
    while (now() - fault_end < healthy) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (std::isnan(row.recovery) && !statuses.empty() && statuses.back().received > fault_end &&
            statuses.back().level == diagnostic_msgs::DiagnosticStatus::OK) {
          row.recovery = statuses.back().received - fault_end;
        }
      }
      ros::WallDuration(0.02).sleep();
    }
    double after_p99 = 0.0;
    measure(fault_end, now(), &row.after, &row.after_messages, &after_p99, &row.sensor_after);
    rows.push_back(row);
  }

  char line[512];
  std::snprintf(line, sizeof(line), "\nfault isolation: baseline %.1f Hz of fused instants (%.1f Hz of messages; "
                "%s fused at %.1f Hz), latency p99 %.1f ms (the fusion's %.1f ms)\n",
                baseline_rate, baseline_messages, sensor.c_str(), baseline_sensor, baseline_p99,
                baseline_fusion_p99);
  std::string table = line;
  std::snprintf(line, sizeof(line), "%-7s | %-15s | %-15s | %-9s | %-9s | %-11s | %-8s | %-8s | %s\n",
                "case", "during Hz (%)", "after Hz (%)", "msgs Hz", "sensor Hz", "latency p99",
                "fusion", "recovery", "diagnostics during the case");
  table += line;
  for (const Row& row : rows) {
    std::snprintf(line, sizeof(line), "%-7s | %5.1f (%5.1f %%) | %5.1f (%5.1f %%) | %4.0f %4.0f | %4.0f %4.0f | %8.1f ms | %5.1f ms | %6.2f s | %s%s\n",
                  row.name.c_str(), row.during, 100.0 * row.during / baseline_rate, row.after,
                  100.0 * row.after / baseline_rate, row.during_messages, row.after_messages,
                  row.sensor_during, row.sensor_after, row.p99, row.fusion_p99, row.recovery,
                  row.reason_seen ? "" : "(reason not seen) ", row.message.c_str());
    table += line;
  }
  table += "(msgs Hz: fused messages during, after; sensor Hz: the relayed sensor's captures fused "
           "per second during, after; latency p99: receipt minus stamp of the fused messages; "
           "fusion: its own latency p99 over its last 512 frames)\n";
  std::snprintf(line, sizeof(line), "flood: %ld captures republished; non-finite fused messages: %ld\n",
                relay.flooded(), non_finite);
  table += line;
  ROS_INFO("%s", table.c_str());
  std::printf("%s", table.c_str());

  std::vector<std::string> nodes;
  ASSERT_TRUE(ros::master::getNodes(nodes));
  const bool alive = std::find(nodes.begin(), nodes.end(), nodelet) != nodes.end();
  if (!check) return;
  EXPECT_TRUE(alive) << nodelet << " has gone";
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_EQ(non_finite, 0) << "fused messages with a NaN or infinite value";
  }
  for (const Row& row : rows) {
    EXPECT_GE(row.during, min_ratio * baseline_rate) << row.name << ": rate during the fault";
    EXPECT_LE(row.during, max_ratio * baseline_rate) << row.name << ": rate during the fault";
    EXPECT_GE(row.after, min_ratio * baseline_rate) << row.name << ": rate after the fault";
    EXPECT_LE(row.after, max_ratio * baseline_rate) << row.name << ": rate after the fault";
    EXPECT_LE(row.sensor_during, max_ratio * baseline_rate) << row.name << ": " << sensor << " fused too often";
    if (row.name == "none") continue;
    EXPECT_TRUE(row.reason_seen) << row.name << ": no ERROR with the reason in /diagnostics; last: " << row.message;
    EXPECT_LT(row.recovery, max_recovery) << row.name << ": recovery (NaN: not OK again within " << healthy << " s)";
  }
  spinner.stop();
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_fault_isolation");
  return RUN_ALL_TESTS();
}
