#include <gtest/gtest.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <deque>
#include <map>
#include <set>

#include "skeleton_fusion/ros/bag_fusion.h"
#include "skeleton_fusion/config/fusion_params_file.h"
#include "skeleton_fusion/ros/simulation_bag.h"
#include "truth_error.h"

namespace sf = skeleton_fusion;

namespace {

std::string simulatedBag() {
  static const std::string path = testing::TempDir() + "bag_fusion_input.bag";
  static bool written = false;
  if (!written) {
    sf::SimulationBagOptions options;
    options.simulation.rig_file = SKELETON_FUSION_SOURCE_DIR "/config/rig_3_xtion.yaml";
    options.simulation.errors_file = SKELETON_FUSION_SOURCE_DIR "/config/nite_error_model.yaml";
    options.simulation.motions = {"builtin:walk_circle"};
    options.simulation.duration = 6.0;
    options.output = path;
    sf::writeSimulationBag(options);
    written = true;
  }
  return path;
}

sf::BagFusionOptions fusionOptions(const std::string& output) {
  sf::BagFusionOptions options;
  options.input = simulatedBag();
  options.output = output;
  options.params = sf::loadFusionParamsFile(SKELETON_FUSION_SOURCE_DIR "/config/fusion.yaml");
  options.extra_methods = {"kalman0", "viterbi_only"};
  return options;
}

std::map<std::string, std::vector<sf::SkeletonArray::ConstPtr>> skeletonTopics(const std::string& path) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  std::map<std::string, std::vector<sf::SkeletonArray::ConstPtr>> topics;
  for (const rosbag::MessageInstance& message : rosbag::View(bag)) {
    if (auto skeletons = message.instantiate<sf::SkeletonArray>()) topics[message.getTopic()].push_back(skeletons);
  }
  return topics;
}

}  // namespace

TEST(BagFusion, FusesEveryFrameAndCopiesWhatEvaluationNeeds) {
  const std::string output = testing::TempDir() + "bag_fusion_a.bag";
  const sf::BagFusionSummary summary = sf::fuseBag(fusionOptions(output));
  EXPECT_EQ(summary.sensors, (std::vector<std::string>{"xtion1", "xtion2", "xtion3"}));
  EXPECT_EQ(summary.unpaired, 0);
  EXPECT_EQ(summary.no_transform, 0);
  // 6 s at 30 Hz from 3 sensors, one group per instant.
  EXPECT_GE(summary.captures, 3 * 180);
  EXPECT_NEAR(summary.groups, summary.captures / 3.0, 3.0);
  // Every instant fused but the first start_frames - 1, before the sensors agreed on a track.
  EXPECT_EQ(summary.fused, summary.groups - (sf::core::TrackingParams().start_frames - 1));
  EXPECT_EQ(summary.tracking.started, 1);
  EXPECT_EQ(summary.tracking.ended, 0);

  auto topics = skeletonTopics(output);
  EXPECT_EQ(static_cast<long>(topics["/fusion/skeletons"].size()), summary.groups);
  EXPECT_EQ(topics["/fusion/kalman0/skeletons"].size(), topics["/fusion/skeletons"].size());
  EXPECT_EQ(topics["/fusion/viterbi_only/skeletons"].size(), topics["/fusion/skeletons"].size());
  EXPECT_GT(topics["/mocap/skeletons"].size(), 700u);  // 6 s at 120 Hz
  EXPECT_GT(topics["/xtion2/skeletons"].size(), 170u);
  const std::deque<sf::SkeletonArray::ConstPtr> truth(topics["/mocap/skeletons"].begin(),
                                                      topics["/mocap/skeletons"].end());
  const sf::test::TruthError full_mirror = sf::test::errorAgainstTruth(topics["/fusion/skeletons"], truth);
  const sf::test::TruthError kalman0 = sf::test::errorAgainstTruth(topics["/fusion/kalman0/skeletons"], truth);
  ASSERT_GT(full_mirror.joints, 15 * 150);
  // Measured: full_mirror 60.7 mm, kalman0 110.9 mm on this bag.
  EXPECT_LT(full_mirror.mean, 0.08) << full_mirror.mean;
  EXPECT_LT(full_mirror.mean, kalman0.mean);
  std::printf("bag fusion: full_mirror %.1f mm, kalman0 %.1f mm\n", 1e3 * full_mirror.mean, 1e3 * kalman0.mean);
}

TEST(BagFusion, SameBagSameOutput) {
  const std::string a = testing::TempDir() + "bag_fusion_same_a.bag";
  const std::string b = testing::TempDir() + "bag_fusion_same_b.bag";
  sf::fuseBag(fusionOptions(a));
  sf::fuseBag(fusionOptions(b));
  auto first = skeletonTopics(a)["/fusion/skeletons"];
  auto second = skeletonTopics(b)["/fusion/skeletons"];
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) {
    ASSERT_EQ(first[i]->header.stamp, second[i]->header.stamp) << i;
    ASSERT_EQ(first[i]->skeletons.size(), second[i]->skeletons.size()) << i;
    if (first[i]->skeletons.empty()) continue;  // before the track started
    ASSERT_EQ(first[i]->skeletons[0].positions, second[i]->skeletons[0].positions) << i;
  }
}

TEST(BagFusion, ParamsFileErrorsNameTheKey) {
  try {
    sf::loadFusionParamsFile("/nonexistent/fusion.yaml");
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/fusion.yaml"), std::string::npos);
  }
  const sf::core::FusionParams params =
      sf::loadFusionParamsFile(SKELETON_FUSION_SOURCE_DIR "/config/fusion.yaml");
  EXPECT_EQ(params.method, sf::core::FusionMethod::kFullMirror);
  EXPECT_DOUBLE_EQ(params.kalman.gate, 2.0);
  EXPECT_DOUBLE_EQ(params.observation.sigma, 0.1);
  EXPECT_EQ(params.lag, 5);
}

TEST(BagFusion, ASensorThatIsNotInTheBagIsRefusedWithTheBagsSensors) {
  // Before, --sensors xtion9 wrote a bag of empty arrays and reported success.
  const std::string output = testing::TempDir() + "bag_fusion_no_such_sensor.bag";
  std::filesystem::remove(output);
  for (const std::vector<std::string>& sensors :
       {std::vector<std::string>{"xtion9"}, std::vector<std::string>{"xtion1", "xtion9"}}) {
    sf::BagFusionOptions options = fusionOptions(output);
    options.sensors = sensors;
    try {
      sf::fuseBag(options);
      ADD_FAILURE() << "no exception for " << sensors.back();
    } catch (const std::invalid_argument& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("no sensor xtion9"), std::string::npos) << message;
      EXPECT_NE(message.find("its sensors: xtion1, xtion2, xtion3"), std::string::npos) << message;
      EXPECT_NE(message.find(options.input), std::string::npos) << message;
    }
    EXPECT_FALSE(std::filesystem::exists(output)) << "written although refused";
  }
  sf::BagFusionOptions twice = fusionOptions(output);
  twice.sensors = {"xtion2", "xtion2"};
  EXPECT_THROW(sf::fuseBag(twice), std::invalid_argument);

  // A sensor the bag has: fused from it alone.
  sf::BagFusionOptions one = fusionOptions(output);
  one.sensors = {"xtion2"};
  one.extra_methods.clear();
  const sf::BagFusionSummary summary = sf::fuseBag(one);
  EXPECT_EQ(summary.sensors, std::vector<std::string>{"xtion2"});
  EXPECT_GE(summary.captures, 180);  // 6 s at 30 Hz
  EXPECT_GT(summary.fused, 0);
}

namespace {

// The simulated bag with garbage in it: xtion3's left hand at 1e30 m and head at 1e6 m in
// captures 60..89, and from capture 120 to 149 only xtion3 sees the person (xtion1 and xtion2
// give empty skeleton arrays), its joints as absurd from 135 on, so that it regains the person
// first after a loss (when, before, its 1e30 m hand was published); xtion2's masks 100x240
// against its 320x240 camera_info in captures 30..39. Returns how many absurd joints it wrote.
long writeBagWithGarbage(const std::string& path) {
  rosbag::Bag input(simulatedBag(), rosbag::bagmode::Read);
  rosbag::Bag output(path, rosbag::bagmode::Write);
  std::map<std::string, long> captures;  // skeleton arrays seen per topic
  long absurd = 0;
  for (const rosbag::MessageInstance& message : rosbag::View(input)) {
    const std::string& topic = message.getTopic();
    if (auto skeletons = message.instantiate<sf::SkeletonArray>()) {
      const long k = captures[topic]++;
      sf::SkeletonArray changed = *skeletons;
      const bool lost = k >= 120 && k < 150;
      if ((topic == "/xtion1/skeletons" || topic == "/xtion2/skeletons") && lost) changed.skeletons.clear();
      if (topic == "/xtion3/skeletons" && ((k >= 60 && k < 90) || (k >= 135 && k < 150)) &&
          !changed.skeletons.empty()) {
        changed.skeletons[0].positions[sf::Skeleton::LEFT_HAND].z = 1e30;
        changed.skeletons[0].positions[sf::Skeleton::HEAD].x = 1e6;
        absurd += (changed.skeletons[0].confidences[sf::Skeleton::LEFT_HAND] > 0.0f) +
                  (changed.skeletons[0].confidences[sf::Skeleton::HEAD] > 0.0f);
      }
      output.write(topic, message.getTime(), changed);
    } else if (auto image = message.instantiate<sensor_msgs::Image>()) {
      const long k = captures["/xtion2/skeletons"];  // its skeletons come first in each capture
      sensor_msgs::Image changed = *image;
      if (topic == "/xtion2/user_mask" && k >= 30 && k < 40) {
        changed.width = 100;
        changed.step = 100;
        changed.data.resize(100 * changed.height);
      }
      output.write(topic, message.getTime(), changed);
    } else if (auto info = message.instantiate<sensor_msgs::CameraInfo>()) {
      output.write(topic, message.getTime(), *info);
    } else if (auto tf = message.instantiate<tf2_msgs::TFMessage>()) {
      output.write(topic, message.getTime(), *tf, sf::latchedTfStaticHeader());
    }
  }
  return absurd;
}

// The sensors' positions in the world, from the bag's /tf_static.
std::vector<Eigen::Vector3d> sensorPositions(const std::string& path) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  std::vector<Eigen::Vector3d> positions;
  for (const rosbag::MessageInstance& message : rosbag::View(bag, rosbag::TopicQuery("/tf_static"))) {
    const tf2_msgs::TFMessage::ConstPtr tf = message.instantiate<tf2_msgs::TFMessage>();
    for (const auto& transform : tf->transforms) {
      if (transform.child_frame_id.find("depth_optical_frame") == std::string::npos) continue;
      positions.emplace_back(transform.transform.translation.x, transform.transform.translation.y,
                             transform.transform.translation.z);
    }
  }
  return positions;
}

}  // namespace

TEST(BagFusion, AbsurdJointsAndMasksOfAnotherAspectRatioAreRefusedNamingTheSensor) {
  const std::string garbage = testing::TempDir() + "bag_fusion_garbage.bag";
  const long absurd = writeBagWithGarbage(garbage);
  ASSERT_GT(absurd, 60);
  const std::vector<Eigen::Vector3d> sensors = sensorPositions(garbage);
  ASSERT_EQ(sensors.size(), 3u);
  sf::BagFusionOptions options = fusionOptions(testing::TempDir() + "bag_fusion_garbage_fused.bag");
  options.input = garbage;
  const sf::BagFusionSummary summary = sf::fuseBag(options);
  EXPECT_EQ(summary.far_joints, absurd);
  EXPECT_EQ(summary.first_far_joint.rfind("xtion3 at ", 0), 0u) << summary.first_far_joint;
  EXPECT_NE(summary.first_far_joint.find("head at 1e+06 m"), std::string::npos) << summary.first_far_joint;
  EXPECT_EQ(summary.refused_masks, 10);
  EXPECT_EQ(summary.first_refused_mask.rfind("xtion2 at ", 0), 0u) << summary.first_refused_mask;
  EXPECT_NE(summary.first_refused_mask.find("100x240"), std::string::npos) << summary.first_refused_mask;
  EXPECT_EQ(summary.bad_captures, 0);
  EXPECT_EQ(summary.withheld_joints, 0);  // refused at the input: the last check had nothing to do

  // No fused joint of any method farther than 10 m from every sensor.
  long joints = 0;
  for (const auto& topic : skeletonTopics(options.output)) {
    if (topic.first.rfind("/fusion/", 0) != 0) continue;
    for (const auto& array : topic.second) {
      for (const auto& skeleton : array->skeletons) {
        for (int joint = 0; joint < sf::core::kJointCount; ++joint) {
          if (!(skeleton.confidences[joint] > 0.0f)) continue;
          const Eigen::Vector3d position(skeleton.positions[joint].x, skeleton.positions[joint].y,
                                         skeleton.positions[joint].z);
          double nearest = INFINITY;
          for (const Eigen::Vector3d& sensor : sensors) nearest = std::min(nearest, (position - sensor).norm());
          ASSERT_LE(nearest, 10.0) << topic.first << " at " << array->header.stamp << ", joint " << joint;
          ++joints;
        }
      }
    }
  }
  EXPECT_GT(joints, 3 * 15 * 150);
}

TEST(BagFusion, AMixedRigFusesItsSensorsWithoutMasksFromTheirSkeletonsAlone) {
  // The same walk with xtion2 publishing skeletons only (no user_mask, no camera_info): it is
  // never waited on for a mask, and every instant is fused as with the full rig.
  const std::string mixed_input = testing::TempDir() + "bag_fusion_mixed_input.bag";
  sf::SimulationBagOptions simulation;
  simulation.simulation.rig_file = SKELETON_FUSION_SOURCE_DIR "/config/rig_3_xtion.yaml";
  simulation.simulation.errors_file = SKELETON_FUSION_SOURCE_DIR "/config/nite_error_model.yaml";
  simulation.simulation.motions = {"builtin:walk_circle"};
  simulation.simulation.duration = 6.0;
  simulation.simulation.sensors_without_masks = {"xtion2"};
  simulation.output = mixed_input;
  sf::writeSimulationBag(simulation);
  const auto input_topics = skeletonTopics(mixed_input);
  {
    rosbag::Bag bag(mixed_input, rosbag::bagmode::Read);
    rosbag::View view(bag);
    std::set<std::string> topics;
    for (const rosbag::ConnectionInfo* connection : view.getConnections()) topics.insert(connection->topic);
    EXPECT_EQ(topics.count("/xtion2/user_mask") + topics.count("/xtion2/camera_info"), 0u);
    EXPECT_EQ(topics.count("/xtion1/user_mask"), 1u);
  }

  sf::BagFusionOptions options = fusionOptions(testing::TempDir() + "bag_fusion_mixed.bag");
  options.input = mixed_input;
  const sf::BagFusionSummary mixed = sf::fuseBag(options);
  const sf::BagFusionSummary full = sf::fuseBag(fusionOptions(testing::TempDir() + "bag_fusion_full.bag"));
  EXPECT_EQ(mixed.sensors_without_masks, (std::vector<std::string>{"xtion2"}));
  EXPECT_TRUE(full.sensors_without_masks.empty());
  EXPECT_EQ(mixed.unpaired, 0);
  EXPECT_EQ(mixed.captures, full.captures);
  EXPECT_EQ(mixed.groups, full.groups);
  EXPECT_EQ(mixed.fused, full.fused);
  EXPECT_EQ(mixed.unlabelled_users + mixed.users_without_pixels, 0);  // no mask expected: nothing to report

  // Every mask ignored: the fusion runs on the skeletons, the Kalman filter and the dynamic
  // model alone; still fused at every instant, and still better than the Kalman filter alone.
  options.output = testing::TempDir() + "bag_fusion_no_masks.bag";
  options.input = simulatedBag();
  options.sensors_without_masks = {"all"};
  const sf::BagFusionSummary none = sf::fuseBag(options);
  EXPECT_EQ(none.sensors_without_masks, (std::vector<std::string>{"xtion1", "xtion2", "xtion3"}));
  EXPECT_EQ(none.fused, full.fused);

  auto truth_of = [](const std::string& path) {
    auto topics = skeletonTopics(path);
    return std::deque<sf::SkeletonArray::ConstPtr>(topics["/mocap/skeletons"].begin(),
                                                  topics["/mocap/skeletons"].end());
  };
  auto error_of = [&](const std::string& path, const std::string& topic) {
    return sf::test::errorAgainstTruth(skeletonTopics(path)[topic], truth_of(path));
  };
  const auto full_error = error_of(testing::TempDir() + "bag_fusion_full.bag", "/fusion/skeletons");
  const auto mixed_error = error_of(testing::TempDir() + "bag_fusion_mixed.bag", "/fusion/skeletons");
  const auto none_error = error_of(options.output, "/fusion/skeletons");
  const auto kalman0_error = error_of(options.output, "/fusion/kalman0/skeletons");
  std::printf("masks on every sensor %.1f mm, xtion2 without %.1f mm, none %.1f mm (kalman0 %.1f mm)\n",
              1e3 * full_error.mean, 1e3 * mixed_error.mean, 1e3 * none_error.mean,
              1e3 * kalman0_error.mean);
  ASSERT_GT(none_error.joints, 15 * 150);
  EXPECT_LT(mixed_error.mean, 0.08) << mixed_error.mean;
  EXPECT_LT(none_error.mean, kalman0_error.mean);

  options.sensors_without_masks = {"xtion9"};
  EXPECT_THROW(sf::fuseBag(options), std::invalid_argument);
}

namespace {

// The simulated bag with xtion2's user masks changed in every capture: `relabel` 0 clears
// every pixel (a user map that lost the person), else the person's pixels carry that label
// instead of the skeleton's user_id. Returns how many of xtion2's skeletons are left without
// a pixel of their user_id.
long writeBagWithoutXtion2Pixels(const std::string& path, uint8_t relabel) {
  rosbag::Bag input(simulatedBag(), rosbag::bagmode::Read);
  rosbag::Bag output(path, rosbag::bagmode::Write);
  long skeletons = 0;
  for (const rosbag::MessageInstance& message : rosbag::View(input)) {
    const std::string& topic = message.getTopic();
    if (auto image = message.instantiate<sensor_msgs::Image>()) {
      sensor_msgs::Image changed = *image;
      if (topic == "/xtion2/user_mask") {
        for (uint8_t& label : changed.data) label = label != 0 ? relabel : 0;
      }
      output.write(topic, message.getTime(), changed);
    } else if (auto array = message.instantiate<sf::SkeletonArray>()) {
      if (topic == "/xtion2/skeletons") {
        for (const auto& skeleton : array->skeletons) skeletons += skeleton.user_id != relabel;
      }
      output.write(topic, message.getTime(), *array);
    } else if (auto info = message.instantiate<sensor_msgs::CameraInfo>()) {
      output.write(topic, message.getTime(), *info);
    } else if (auto tf = message.instantiate<tf2_msgs::TFMessage>()) {
      output.write(topic, message.getTime(), *tf, sf::latchedTfStaticHeader());
    }
  }
  return skeletons;
}

}  // namespace

TEST(BagFusion, SkeletonsWithoutPixelsInTheirMaskAreCountedAndFusedAsWithoutTheMask) {
  // xtion2's masks emptied (or its person's pixels under label 7): each of its skeletons is
  // counted, the first named, and fused without that mask: as accurate as with xtion2's masks
  // ignored altogether (--without-masks xtion2), never scored against an empty outline.
  const std::string emptied_input = testing::TempDir() + "bag_fusion_emptied_input.bag";
  const std::string relabelled_input = testing::TempDir() + "bag_fusion_relabelled_input.bag";
  const long emptied_skeletons = writeBagWithoutXtion2Pixels(emptied_input, 0);
  const long relabelled_skeletons = writeBagWithoutXtion2Pixels(relabelled_input, 7);
  ASSERT_GT(emptied_skeletons, 150);
  EXPECT_EQ(relabelled_skeletons, emptied_skeletons);

  sf::BagFusionOptions options = fusionOptions(testing::TempDir() + "bag_fusion_emptied.bag");
  options.input = emptied_input;
  const sf::BagFusionSummary emptied = sf::fuseBag(options);
  EXPECT_EQ(emptied.users_without_pixels, emptied_skeletons);
  EXPECT_EQ(emptied.unlabelled_users, 0);
  EXPECT_EQ(emptied.first_user_without_pixels.rfind("xtion2 at ", 0), 0u) << emptied.first_user_without_pixels;
  EXPECT_NE(emptied.first_user_without_pixels.find(
                "user_id 1 has no pixel in the user mask (labels with pixels: none): fused without its mask"),
            std::string::npos)
      << emptied.first_user_without_pixels;

  options.output = testing::TempDir() + "bag_fusion_relabelled.bag";
  options.input = relabelled_input;
  const sf::BagFusionSummary relabelled = sf::fuseBag(options);
  EXPECT_EQ(relabelled.users_without_pixels, relabelled_skeletons);
  EXPECT_NE(relabelled.first_user_without_pixels.find("(labels with pixels: 7)"), std::string::npos)
      << relabelled.first_user_without_pixels;
  EXPECT_EQ(relabelled.tracking.started, 1);  // label 7's pixels start no track of their own

  options.output = testing::TempDir() + "bag_fusion_xtion2_maskless.bag";
  options.input = simulatedBag();
  options.sensors_without_masks = {"xtion2"};
  const sf::BagFusionSummary maskless = sf::fuseBag(options);
  EXPECT_EQ(maskless.users_without_pixels, 0);
  options.output = testing::TempDir() + "bag_fusion_every_mask.bag";
  options.sensors_without_masks.clear();
  const sf::BagFusionSummary full = sf::fuseBag(options);
  EXPECT_EQ(full.users_without_pixels, 0);
  EXPECT_EQ(emptied.fused, full.fused);
  EXPECT_EQ(maskless.fused, full.fused);

  auto error_of = [](const std::string& path) {
    auto topics = skeletonTopics(path);
    const std::deque<sf::SkeletonArray::ConstPtr> truth(topics["/mocap/skeletons"].begin(),
                                                        topics["/mocap/skeletons"].end());
    return sf::test::errorAgainstTruth(topics["/fusion/skeletons"], truth);
  };
  const auto emptied_error = error_of(testing::TempDir() + "bag_fusion_emptied.bag");
  const auto relabelled_error = error_of(testing::TempDir() + "bag_fusion_relabelled.bag");
  const auto maskless_error = error_of(testing::TempDir() + "bag_fusion_xtion2_maskless.bag");
  const auto full_error = error_of(testing::TempDir() + "bag_fusion_every_mask.bag");
  std::printf("xtion2's masks emptied %.2f mm, relabelled %.2f mm, ignored %.2f mm; every mask %.2f mm\n",
              1e3 * emptied_error.mean, 1e3 * relabelled_error.mean, 1e3 * maskless_error.mean,
              1e3 * full_error.mean);
  // Measured: 29.56 mm emptied, relabelled and ignored alike (the same fusion), 26.57 mm with
  // every mask; within 0.5 mm of the mask-less figure, and the masks still help.
  ASSERT_GT(emptied_error.joints, 15 * 150);
  EXPECT_LE(emptied_error.mean, maskless_error.mean + 0.0005);
  EXPECT_LE(relabelled_error.mean, maskless_error.mean + 0.0005);
  EXPECT_LT(full_error.mean, emptied_error.mean);
}
