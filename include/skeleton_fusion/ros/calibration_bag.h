// A bag read for calibrate_rig: each sensor's <sensor>/skeletons as timestamped skeletons in
// its optical frame (the header's stamp and user ids), its camera_info's intrinsics when it has
// one, and, only as a check, the sensors' poses the bag's /tf_static gives.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/calib/sensor_recording.h"
#include "skeleton_fusion/core/pinhole_camera.h"

namespace skeleton_fusion {

struct CalibrationBag {
  std::vector<calib::SensorRecording> recordings;  // in the order of the sensors asked for
  std::map<std::string, std::string> frames;       // sensor -> its skeletons' frame_id
  std::map<std::string, core::CameraIntrinsics> intrinsics;  // from <sensor>/camera_info
  // sensor -> its optical frame in world_frame, from the bag's /tf_static (not every bag has it)
  std::map<std::string, Eigen::Isometry3d> tf_poses;
  double seconds = 0.0;  // the bag's span
};

// One <sensor>/skeletons message as a capture of the calibration: its stamp, each skeleton
// with its user id, in the message's (optical) frame.
calib::Capture calibrationCapture(const SkeletonArray& skeletons);

// `sensors` empty: every sensor of the bag (bagSensors). Throws std::invalid_argument naming
// the bag for a bag without sensors or a sensor it does not have (listing those it has).
CalibrationBag readCalibrationBag(const std::string& path, const std::vector<std::string>& sensors,
                                  const std::string& world_frame = "world");

}  // namespace skeleton_fusion
