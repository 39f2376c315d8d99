// rostest: the evaluation node with each of its three ground-truth sources gives the same
// figures. The test is the MoCap bridge: it republishes the simulator's /mocap/skeletons as TF
// frames mocap/<joint> and as PoseStamped topics /vrpn_client_node/<joint>/pose, both in a
// frame "mocap" that the launch file places in the world by a static transform (so the
// MoCap-to-world step is exercised). Three evaluation nodes (ns eval_array, eval_tf,
// eval_pose) score fusion/skeletons; their summaries must agree and be accurate.
//   ~duration (s, 8), ~max_mpjpe (m, 0.10), ~agreement (m, 0.01)
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2_ros/transform_broadcaster.h>

#include <map>
#include <mutex>
#include <regex>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace sf = skeleton_fusion;

namespace {

// The launch file's static transform world -> mocap: translation (1, 2, 0), yaw 90 degrees.
// A point p in world is R^T (p - t) in mocap, with R the yaw.
geometry_msgs::Point inMocapFrame(const geometry_msgs::Point& world) {
  geometry_msgs::Point p;
  const double x = world.x - 1.0, y = world.y - 2.0;
  p.x = y;  // R^T for yaw +90: (x, y) -> (y, -x)
  p.y = -x;
  p.z = world.z;
  return p;
}

// The "mpjpe_mm" of the row named `row` in a JSON report, NaN when absent.
double mpjpeOf(const std::string& json, const std::string& row) {
  const std::regex pattern("\"name\": *\"" + row + "\"[\\s\\S]*?\"mpjpe_mm\": *(null|[0-9.eE+-]+)");
  std::smatch match;
  if (!std::regex_search(json, match, pattern) || match[1] == "null") return std::nan("");
  return std::stod(match[1]);
}

}  // namespace

TEST(EvaluationSources, SkeletonArrayTfAndPoseTruthGiveTheSameFigures) {
  ros::NodeHandle nh, pnh("~");
  double duration = 8.0, max_mpjpe = 0.10, agreement = 0.01;
  pnh.param("duration", duration, duration);
  pnh.param("max_mpjpe", max_mpjpe, max_mpjpe);
  pnh.param("agreement", agreement, agreement);

  tf2_ros::TransformBroadcaster broadcaster;
  std::vector<ros::Publisher> pose_publishers;
  for (int joint = 0; joint < sf::core::kJointCount; ++joint) {
    pose_publishers.push_back(nh.advertise<geometry_msgs::PoseStamped>(
        "/vrpn_client_node/" + sf::core::jointName(joint) + "/pose", 50));
  }
  auto bridge = nh.subscribe<sf::SkeletonArray>("/mocap/skeletons", 100,
      [&](const sf::SkeletonArray::ConstPtr& truth) {
        if (truth->skeletons.empty()) return;
        std::vector<geometry_msgs::TransformStamped> frames;
        for (int joint = 0; joint < sf::core::kJointCount; ++joint) {
          const geometry_msgs::Point p = inMocapFrame(truth->skeletons[0].positions[joint]);
          geometry_msgs::TransformStamped frame;
          frame.header.stamp = truth->header.stamp;
          frame.header.frame_id = "mocap";
          frame.child_frame_id = "mocap/" + sf::core::jointName(joint);
          frame.transform.translation.x = p.x;
          frame.transform.translation.y = p.y;
          frame.transform.translation.z = p.z;
          frame.transform.rotation.w = 1.0;
          frames.push_back(frame);
          geometry_msgs::PoseStamped pose;
          pose.header = frame.header;
          pose.pose.position = p;
          pose.pose.orientation.w = 1.0;
          pose_publishers[joint].publish(pose);
        }
        broadcaster.sendTransform(frames);
      });

  std::mutex mutex;
  std::map<std::string, std::string> summaries;
  std::vector<ros::Subscriber> summary_subscribers;
  for (const std::string ns : {"eval_array", "eval_tf", "eval_pose"}) {
    summary_subscribers.push_back(nh.subscribe<std_msgs::String>("/" + ns + "/evaluation/summary", 5,
        [&, ns](const std_msgs::String::ConstPtr& message) {
          std::lock_guard<std::mutex> lock(mutex);
          summaries[ns] = message->data;
        }));
  }
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::WallDuration(duration).sleep();
  // Summaries come every 2 s (launch file); wait for one after the recording time.
  {
    std::lock_guard<std::mutex> lock(mutex);
    summaries.clear();
  }
  const ros::WallTime start = ros::WallTime::now();
  while (ros::WallTime::now() - start < ros::WallDuration(10.0)) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (summaries.size() == 3) break;
    }
    ros::WallDuration(0.1).sleep();
  }
  spinner.stop();
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(summaries.size(), 3u) << "not every evaluation node published a summary";
  const double array = mpjpeOf(summaries["eval_array"], "fusion") / 1e3;
  const double tf = mpjpeOf(summaries["eval_tf"], "fusion") / 1e3;
  const double pose = mpjpeOf(summaries["eval_pose"], "fusion") / 1e3;
  ROS_INFO("evaluation sources: fusion MPJPE %.1f (array) %.1f (tf) %.1f (pose) mm", 1e3 * array,
           1e3 * tf, 1e3 * pose);
  ASSERT_TRUE(std::isfinite(array) && std::isfinite(tf) && std::isfinite(pose))
      << summaries["eval_array"].substr(0, 300) << "\n" << summaries["eval_tf"].substr(0, 300)
      << "\n" << summaries["eval_pose"].substr(0, 300);
  EXPECT_LT(array, max_mpjpe);
  EXPECT_NEAR(tf, array, agreement);
  EXPECT_NEAR(pose, array, agreement);
  // Every row is there: the three sensors, the oracle, the fusion.
  for (const std::string row : {"xtion1", "xtion2", "xtion3", "best_sensor", "fusion"}) {
    EXPECT_TRUE(std::isfinite(mpjpeOf(summaries["eval_pose"], row))) << row;
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_evaluation_sources");
  return RUN_ALL_TESTS();
}
