#include "skeleton_fusion/calib/calibrated_rig.h"

#include <ctime>

namespace skeleton_fusion::calib {

sim::RigConfig calibratedRig(const CalibrationResult& result, const sim::RigConfig& initial,
                             const std::string& initial_name,
                             const std::map<std::string, core::CameraIntrinsics>& intrinsics,
                             const std::string& world_frame, std::string* kept_from) {
  sim::RigConfig rig;
  rig.world_frame = world_frame;
  for (const SensorCalibration& calibrated : result.sensors) {
    sim::SensorConfig sensor;
    sensor.intrinsics = core::CameraIntrinsics{570.3, 570.3, 319.5, 239.5, 640, 480}.scaledTo(320, 240);
    std::string source = "an Xtion's defaults";
    const auto info = intrinsics.find(calibrated.name);
    if (info != intrinsics.end()) {
      sensor.intrinsics = info->second;
      source = "its camera_info";
    }
    for (const sim::SensorConfig& given : initial.sensors) {
      if (given.name != calibrated.name) continue;
      sensor = given;
      source = initial_name;
    }
    sensor.name = calibrated.name;
    sensor.frame_prefix.clear();
    sensor.position = calibrated.optical_to_world.translation();
    sensor.orientation = Eigen::Quaterniond(calibrated.optical_to_world.linear());
    sensor.look_at = sensor.position + calibrated.optical_to_world.linear().col(2);
    rig.sensors.push_back(sensor);
    if (kept_from) {
      *kept_from += "\n  " + calibrated.name + ": intrinsics, resolution, range, rate and masks from " + source;
    }
  }
  return rig;
}

std::string calibrationComment(const std::string& tool, const std::string& source,
                               const CalibrationResult& result, const std::string& kept_from) {
  const std::time_t now = std::time(nullptr);
  char when[32];
  std::strftime(when, sizeof(when), "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  return "Calibrated by " + tool + " on " + when + " from " + source + " (reference " +
         result.reference + ")." + kept_from + "\nWorld axes: " + result.axes + ".";
}

std::vector<std::string> uncalibratedSensors(const CalibrationResult& result, const sim::RigConfig& initial) {
  std::vector<std::string> missing;
  for (const sim::SensorConfig& given : initial.sensors) {
    bool calibrated = false;
    for (const SensorCalibration& sensor : result.sensors) calibrated = calibrated || sensor.name == given.name;
    if (!calibrated) missing.push_back(given.name);
  }
  return missing;
}

}  // namespace skeleton_fusion::calib
