// rostest: calibrate.launch on the simulated rig writes a rig file whose poses, relative to the
// reference sensor (free of the choice of world frame), are those of the true rig, and shows
// one frustum per sensor, and estimates of them while it collects. Private parameters: ~output (the rig file the node writes), ~truth
// (the simulated rig).
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <filesystem>

#include "skeleton_fusion/calib/rig_calibration.h"
#include "skeleton_fusion/sim/rig_config.h"

namespace sf = skeleton_fusion;

TEST(CalibrateLive, TheRigFileWrittenLiveHoldsTheTruePoses) {
  ros::NodeHandle nh, pnh("~");
  std::string output, truth_path;
  ASSERT_TRUE(pnh.getParam("output", output));
  ASSERT_TRUE(pnh.getParam("truth", truth_path));
  // The estimates while collecting (namespace frustum_estimates), then the final frustums.
  const auto markersOf = [](const visualization_msgs::MarkerArray& array, const std::string& ns) {
    size_t count = 0;
    for (const auto& marker : array.markers) count += marker.ns == ns ? 1 : 0;
    return count;
  };
  visualization_msgs::MarkerArray::ConstPtr frustums;
  size_t estimates = 0, estimate_markers = 0;
  auto subscriber = nh.subscribe<visualization_msgs::MarkerArray>(
      "calibration/frustums", 10, [&](const visualization_msgs::MarkerArray::ConstPtr& m) {
        if (markersOf(*m, "frustums") > 0) frustums = m;
        if (markersOf(*m, "frustum_estimates") > 0) {
          ++estimates;
          estimate_markers = markersOf(*m, "frustum_estimates");
        }
      });
  // 12 s of collection from the first person seen, then seconds of calibration.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(90.0);
  while (ros::ok() && !frustums && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.1).sleep();
  }
  ASSERT_TRUE(frustums) << "no frustums within 90 s: no calibration";
  ASSERT_TRUE(std::filesystem::exists(output));
  const sf::sim::RigConfig calibrated = sf::sim::loadRigConfig(output);
  const sf::sim::RigConfig truth = sf::sim::loadRigConfig(truth_path);
  ASSERT_EQ(calibrated.sensors.size(), truth.sensors.size());
  EXPECT_EQ(markersOf(*frustums, "frustums"), truth.sensors.size());
  // 12 s with an estimate every 4 s: at 4 and 8 s at least one is shown before the end.
  std::printf("%zu estimates shown while collecting\n", estimates);
  EXPECT_GE(estimates, 1u);
  EXPECT_EQ(estimate_markers, truth.sensors.size());
  auto pose = [](const sf::sim::SensorConfig& sensor) { return sensor.camera().worldToCamera().inverse(); };
  const Eigen::Isometry3d reference_calibrated = pose(calibrated.sensors[0]);
  const Eigen::Isometry3d reference_truth = pose(truth.sensors[0]);
  for (size_t k = 1; k < truth.sensors.size(); ++k) {
    ASSERT_EQ(calibrated.sensors[k].name, truth.sensors[k].name);
    const sf::calib::PoseError error = sf::calib::poseError(
        reference_calibrated.inverse() * pose(calibrated.sensors[k]), reference_truth.inverse() * pose(truth.sensors[k]));
    std::printf("%s relative to %s: %.2f cm, %.2f deg\n", truth.sensors[k].name.c_str(),
                truth.sensors[0].name.c_str(), 100.0 * error.position, error.angle);
    EXPECT_LT(error.position, 0.04) << truth.sensors[k].name;
    EXPECT_LT(error.angle, 1.5) << truth.sensors[k].name;
    // The rest of the sensor is kept from the rig given (~rig).
    EXPECT_EQ(calibrated.sensors[k].intrinsics.width, truth.sensors[k].intrinsics.width);
  }
  std::filesystem::remove(output);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_calibrate_live");
  return RUN_ALL_TESTS();
}
