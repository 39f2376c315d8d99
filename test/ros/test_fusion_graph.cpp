// rostest: the fusion nodelet fed by the simulated rig publishes fused skeletons at the
// sensors' rate, close to the ground truth, with TF frames per joint. Private parameters:
//   ~duration (s, 6), ~min_rate (Hz, 25), ~max_rate (Hz, 0: none; fused messages per second at
//   most, e.g. the rig's rate: no instant split in two), ~max_mpjpe (m), ~track_frame (fused/torso_1),
//   ~people (1: every message holds exactly that many tracks once all are tracked, each with
//   its TF frames, and no track id changes)
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <deque>
#include <mutex>
#include <set>

#include "skeleton_fusion/SkeletonArray.h"
#include "truth_error.h"

namespace sf = skeleton_fusion;

TEST(FusionGraph, FusedSkeletonsFollowTheGroundTruthAtTheSensorRate) {
  ros::NodeHandle nh, pnh("~");
  double duration = 6.0, min_rate = 25.0, max_rate = 0.0, max_mpjpe = 0.1;
  std::string track_frame = "fused/torso_1";
  pnh.param("duration", duration, duration);
  pnh.param("min_rate", min_rate, min_rate);
  pnh.param("max_rate", max_rate, max_rate);
  pnh.param("max_mpjpe", max_mpjpe, max_mpjpe);
  pnh.param("track_frame", track_frame, track_frame);
  int people = 1;
  pnh.param("people", people, people);

  std::mutex mutex;
  std::vector<sf::SkeletonArray::ConstPtr> fused;
  std::deque<sf::SkeletonArray::ConstPtr> truth;
  auto fused_sub = nh.subscribe<sf::SkeletonArray>("fusion/skeletons", 100,
      [&](const sf::SkeletonArray::ConstPtr& message) {
        std::lock_guard<std::mutex> lock(mutex);
        fused.push_back(message);
      });
  auto truth_sub = nh.subscribe<sf::SkeletonArray>("/mocap/skeletons", 1000,
      [&](const sf::SkeletonArray::ConstPtr& message) {
        std::lock_guard<std::mutex> lock(mutex);
        truth.push_back(message);
      });
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  // Wait for the first fused skeleton (the graph starts up), then record for `duration`.
  const ros::WallTime start = ros::WallTime::now();
  while (ros::WallTime::now() - start < ros::WallDuration(30.0)) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!fused.empty()) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_FALSE(fused.empty()) << "no fused skeleton within 30 s";
    fused.clear();
  }
  // Several people: wait until every one has a track (their tracks start a few frames apart).
  while (people > 1 && ros::WallTime::now() - start < ros::WallDuration(30.0)) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!fused.empty() && static_cast<int>(fused.back()->skeletons.size()) == people) break;
      fused.clear();
    }
    ros::WallDuration(0.05).sleep();
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    fused.clear();
  }
  ros::WallDuration(duration).sleep();
  spinner.stop();

  std::lock_guard<std::mutex> lock(mutex);
  const double rate = fused.size() / duration;
  EXPECT_GT(rate, min_rate) << fused.size() << " fused skeletons in " << duration << " s";
  if (max_rate > 0.0) {
    EXPECT_LE(rate, max_rate) << fused.size() << " fused skeletons in " << duration
                              << " s: instants split into partial groups";
  }
  std::set<int> track_ids;
  for (const auto& message : fused) {
    ASSERT_EQ(message->header.frame_id, "world");
    ASSERT_EQ(message->skeletons.size(), static_cast<size_t>(people));
    for (const auto& skeleton : message->skeletons) track_ids.insert(skeleton.user_id);
  }
  EXPECT_EQ(track_ids.size(), static_cast<size_t>(people)) << "track ids changed while recording";
  // Error of each fused skeleton against the truth interpolated at its stamp.
  const sf::test::TruthError error = sf::test::errorAgainstTruth(fused, truth);
  const int count = error.joints;
  ASSERT_GT(count, 15 * 0.5 * fused.size()) << "too few fused skeletons matched to the truth";
  const double mpjpe = error.mean;
  EXPECT_LT(mpjpe, max_mpjpe) << "MPJPE " << mpjpe << " m";
  ROS_INFO("fusion graph: %.1f Hz, MPJPE %.1f mm over %d joints", rate, 1e3 * mpjpe, count);
  if (people == 1) {
    EXPECT_TRUE(buffer.canTransform("world", track_frame, ros::Time(0)))
        << "no TF frame " << track_frame;
  }
  for (int id : track_ids) {
    const std::string frame = "fused/torso_" + std::to_string(id);
    EXPECT_TRUE(buffer.canTransform("world", frame, ros::Time(0))) << "no TF frame " << frame;
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_fusion_graph");
  return RUN_ALL_TESTS();
}
