// calibrate_rig: every sensor's pose from the skeletons of a bag in which a person walked
// around the rig (no checkerboard, no measured rig), written as a rig file.
//   rosrun skeleton_fusion calibrate_rig --input IN.bag --output RIG.yaml [--report REPORT.json]
//        [--reference SENSOR] [--sensors a,b,...] [--rig INITIAL.yaml] [--sync-window S]
//        [--max-clock-offset S] [--foot-height M] [--world-frame FRAME]
// Reads every <sensor>/skeletons topic (in each sensor's optical frame). The bag's TF is not
// used for the solution; when the bag has the sensors' poses, the table and the report give
// the calibration's error against them, as a check. A bad command line exits 2; a calibration
// that cannot be made (a sensor that saw nobody, one that no pair reaches, ...) exits 1 naming
// the sensor and what to do, writing nothing.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "command_line.h"
#include "skeleton_fusion/calib/calibrated_rig.h"
#include "skeleton_fusion/calib/rig_calibration.h"
#include "skeleton_fusion/eval/json_text.h"
#include "skeleton_fusion/ros/calibration_bag.h"
#include "skeleton_fusion/sim/rig_config.h"

namespace calib = skeleton_fusion::calib;
namespace sim = skeleton_fusion::sim;
namespace tools = skeleton_fusion::tools;
using skeleton_fusion::eval::jsonNumber;
using skeleton_fusion::eval::jsonString;

namespace {

// The poses' errors against the bag's TF: in the world as it is, and relative to the reference
// (free of how either world frame was chosen).
struct TfCheck {
  calib::PoseError world, relative;
};

}  // namespace

int main(int argc, char** argv) {
  std::string input, output, report, reference, initial_rig, world_frame = "world";
  std::vector<std::string> sensors;
  calib::CalibrationParams params;
  tools::CommandLine command_line(
      "calibrate_rig", "--input IN.bag --output RIG.yaml [options]",
      "Finds every sensor's pose from the skeletons of a bag in which a person walked around the\n"
      "rig, and writes it as a rig file (orientation and position per sensor). The bag's TF is\n"
      "not used, only compared with when it has the sensors' poses.");
  command_line.required("input", &input, "IN.bag", "the bag (every <sensor>/skeletons topic)");
  command_line.required("output", &output, "RIG.yaml", "the rig file to write");
  command_line.text("report", &report, "REPORT.json", "also write the report as JSON");
  command_line.text("reference", &reference, "SENSOR",
                    "the sensor the clock offsets refer to and the world's x axis points at",
                    "the first sensor");
  command_line.list("sensors", &sensors, "X,Y", "the sensors to calibrate, by namespace",
                    "every <name>/skeletons topic of the bag");
  command_line.text("rig", &initial_rig, "INITIAL.yaml",
                    "a rig file whose sensors' intrinsics, resolution, range, rate and masks are kept "
                    "(its poses are not used)",
                    "none: the bag's camera_info, else an Xtion's");
  command_line.number("sync-window", &params.pairwise.pairing.sync_window, "S",
                      tools::Bounds::aboveZero(1.0, "s"),
                      "two sensors' captures this near are taken as one instant when they cannot be "
                      "interpolated",
                      "1/60");
  command_line.number("max-clock-offset", &params.pairwise.max_clock_offset, "S",
                      tools::Bounds::closed(0.0, 2.0, "s"),
                      "each sensor's clock offset to the others is searched within +-this");
  command_line.number("foot-height", &params.world.foot_height, "M", tools::Bounds::closed(0.0, 0.3, "m"),
                      "the foot joint's height above the floor when standing (NiTE's: the ankle)");
  command_line.text("world-frame", &world_frame, "FRAME", "the rig file's world frame (and the bag's TF one)");
  if (const auto status = command_line.parse(argc, argv)) return *status;

  try {
    sim::RigConfig initial;
    if (!initial_rig.empty()) initial = sim::loadRigConfig(initial_rig);
    const skeleton_fusion::CalibrationBag bag = skeleton_fusion::readCalibrationBag(input, sensors, world_frame);
    params.reference = reference;
    const calib::CalibrationResult result = calib::calibrateRig(bag.recordings, params);

    // The rig file: poses calibrated, the rest from --rig, the bag or an Xtion.
    std::string kept_from;
    const sim::RigConfig rig = calib::calibratedRig(result, initial, initial_rig, bag.intrinsics, world_frame, &kept_from);
    for (const std::string& name : calib::uncalibratedSensors(result, initial)) {
      std::cerr << "calibrate_rig: sensor " << name << " of " << initial_rig
                << " is not in the calibration (not in the bag or not in --sensors): left out of " << output << "\n";
    }
    const std::string source = input + ", " + std::to_string(std::lround(bag.seconds)) + " s";
    std::ofstream rig_file(output);
    if (!rig_file) throw std::runtime_error(output + ": cannot be written");
    rig_file << sim::rigConfigText(rig, calib::calibrationComment("calibrate_rig", source, result, kept_from));
    rig_file.close();

    // The check against the bag's TF, when it has every sensor's pose.
    std::map<std::string, TfCheck> checks;
    const auto reference_tf = bag.tf_poses.find(result.reference);
    const calib::SensorCalibration* reference_sensor = nullptr;
    for (const auto& sensor : result.sensors) {
      if (sensor.name == result.reference) reference_sensor = &sensor;
    }
    for (const auto& sensor : result.sensors) {
      const auto tf = bag.tf_poses.find(sensor.name);
      if (tf == bag.tf_poses.end() || reference_tf == bag.tf_poses.end()) continue;
      TfCheck check;
      check.world = calib::poseError(sensor.optical_to_world, tf->second);
      check.relative = calib::poseError(reference_sensor->optical_to_world.inverse() * sensor.optical_to_world,
                                        reference_tf->second.inverse() * tf->second);
      checks[sensor.name] = check;
    }

    // The table.
    std::printf("calibrate_rig: %s -> %s, reference %s\n", input.c_str(), output.c_str(), result.reference.c_str());
    std::printf("%-10s %8s %8s %8s %9s %9s %9s %9s %8s %8s %7s %9s", "sensor", "x_m", "y_m", "z_m", "qx", "qy",
                "qz", "qw", "med_mm", "p95_mm", "pairs", "clock_ms");
    if (!checks.empty()) std::printf(" %8s %8s %9s %9s", "tf_cm", "tf_deg", "rel_cm", "rel_deg");
    std::printf("\n");
    for (const auto& sensor : result.sensors) {
      const Eigen::Vector3d t = sensor.optical_to_world.translation();
      const Eigen::Quaterniond q(sensor.optical_to_world.linear());
      std::printf("%-10s %8.3f %8.3f %8.3f %9.5f %9.5f %9.5f %9.5f %8.1f %8.1f %7ld %9.1f", sensor.name.c_str(),
                  t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w(), sensor.residual_median * 1e3,
                  sensor.residual_p95 * 1e3, sensor.pairs, sensor.clock_offset * 1e3);
      const auto check = checks.find(sensor.name);
      if (check != checks.end()) {
        std::printf(" %8.2f %8.2f %9.2f %9.2f", check->second.world.position * 100.0, check->second.world.angle,
                    check->second.relative.position * 100.0, check->second.relative.angle);
      }
      std::printf("\n");
    }
    if (!checks.empty()) {
      std::printf("tf_*: against the bag's TF as it is; rel_*: relative to the reference (free of the choice of "
                  "world frame)\n");
    }
    std::printf("pairs: ");
    for (const auto& pair : result.pairs) {
      std::printf("%s-%s %s; ", pair.a.c_str(), pair.b.c_str(),
                  pair.ok ? (std::to_string(pair.frames) + " views").c_str() : "unused");
    }
    std::printf("\nworld axes: %s\n", result.axes.c_str());
    for (const std::string& warning : result.warnings) std::fprintf(stderr, "calibrate_rig: warning: %s\n", warning.c_str());

    if (!report.empty()) {
      std::ofstream json(report);
      if (!json) throw std::runtime_error(report + ": cannot be written");
      json << "{\"reference\": " << jsonString(result.reference) << ",\n \"input\": " << jsonString(input)
           << ",\n \"axes\": " << jsonString(result.axes) << ",\n \"sensors\": [";
      for (size_t k = 0; k < result.sensors.size(); ++k) {
        const auto& sensor = result.sensors[k];
        const Eigen::Vector3d t = sensor.optical_to_world.translation();
        const Eigen::Quaterniond q(sensor.optical_to_world.linear());
        json << (k ? ",\n  " : "\n  ") << "{\"name\": " << jsonString(sensor.name) << ", \"translation_m\": ["
             << jsonNumber(t.x()) << ", " << jsonNumber(t.y()) << ", " << jsonNumber(t.z())
             << "], \"rotation_xyzw\": [" << jsonNumber(q.x()) << ", " << jsonNumber(q.y()) << ", "
             << jsonNumber(q.z()) << ", " << jsonNumber(q.w()) << "], \"residual_median_mm\": "
             << jsonNumber(sensor.residual_median * 1e3) << ", \"residual_p95_mm\": "
             << jsonNumber(sensor.residual_p95 * 1e3) << ", \"pairs\": " << sensor.pairs
             << ", \"clock_offset_s\": " << jsonNumber(sensor.clock_offset)
             << ", \"correspondences\": " << sensor.correspondences << ", \"reached_from\": "
             << jsonString(sensor.reached_from);
        const auto check = checks.find(sensor.name);
        if (check != checks.end()) {
          json << ", \"tf_check\": {\"position_error_m\": " << jsonNumber(check->second.world.position)
               << ", \"angle_error_deg\": " << jsonNumber(check->second.world.angle)
               << ", \"relative_position_error_m\": " << jsonNumber(check->second.relative.position)
               << ", \"relative_angle_error_deg\": " << jsonNumber(check->second.relative.angle) << "}";
        }
        json << "}";
      }
      json << "],\n \"pairs\": [";
      for (size_t k = 0; k < result.pairs.size(); ++k) {
        const auto& pair = result.pairs[k];
        json << (k ? ",\n  " : "\n  ") << "{\"a\": " << jsonString(pair.a) << ", \"b\": " << jsonString(pair.b)
             << ", \"used\": " << (pair.ok ? "true" : "false") << ", \"views\": " << pair.frames
             << ", \"frames_seen\": " << pair.frames_seen << ", \"mirrored\": " << pair.mirrored
             << ", \"clock_offset_s\": " << jsonNumber(pair.clock_offset)
             << ", \"median_mm\": " << jsonNumber(pair.median * 1e3)
             << ", \"refined_median_mm\": " << jsonNumber(pair.refined_median * 1e3)
             << ", \"problem\": " << jsonString(pair.problem) << "}";
      }
      json << "],\n \"warnings\": [";
      for (size_t k = 0; k < result.warnings.size(); ++k) json << (k ? ", " : "") << jsonString(result.warnings[k]);
      json << "],\n \"refinement_rms_m\": [" << jsonNumber(result.rms_before) << ", " << jsonNumber(result.rms_after)
           << "]}\n";
    }
  } catch (const std::exception& error) {
    std::cerr << "calibrate_rig: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
