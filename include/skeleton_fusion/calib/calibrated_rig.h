// The rig file a calibration gives (calibrate_rig, calibration_node): each calibrated sensor's
// pose, the rest of each sensor (intrinsics, resolution, range, rate, masks) from an initial rig
// file when it has the sensor, else from the sensor's camera_info, else an Xtion's.
#pragma once

#include <map>
#include <string>

#include "skeleton_fusion/calib/rig_calibration.h"
#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/sim/rig_config.h"

namespace skeleton_fusion::calib {

// `initial_name` names the initial rig in *kept_from, which gets one line per sensor saying
// where its non-pose keys came from (for the rig file's header comment).
sim::RigConfig calibratedRig(const CalibrationResult& result, const sim::RigConfig& initial,
                             const std::string& initial_name,
                             const std::map<std::string, core::CameraIntrinsics>& intrinsics,
                             const std::string& world_frame, std::string* kept_from);

// The rig file's header comment: "Calibrated by <tool> on <UTC time> from <source> (reference
// R).", then kept_from's lines (calibratedRig) and how the world axes were chosen.
std::string calibrationComment(const std::string& tool, const std::string& source,
                               const CalibrationResult& result, const std::string& kept_from);

// The names of `initial`'s sensors that the calibration does not have.
std::vector<std::string> uncalibratedSensors(const CalibrationResult& result, const sim::RigConfig& initial);

}  // namespace skeleton_fusion::calib
