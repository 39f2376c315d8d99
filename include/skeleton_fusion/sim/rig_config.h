// The simulated (or real) rig: the depth sensors, where they stand and what they see.
// Loaded from YAML (config/rig_*_xtion.yaml); every key is checked and a bad one is named.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "skeleton_fusion/core/pinhole_camera.h"

namespace skeleton_fusion::sim {

struct SensorConfig {
  std::string name;                    // e.g. xtion1: topics <name>/..., frame <name>_depth_optical_frame
  Eigen::Vector3d position;            // m, in the world frame
  Eigen::Vector3d look_at;             // m, a world point on the optical axis (unused with orientation)
  // The optical frame's orientation in the world (a calibrated rig, calibrate_rig), instead of
  // look_at: then camera() takes it as it is, any roll included.
  std::optional<Eigen::Quaterniond> orientation;
  core::CameraIntrinsics intrinsics;   // at the published resolution
  double min_range = 0.8;              // m, depth the sensor measures
  double max_range = 3.5;              // m
  double rate = 30.0;                  // Hz
  bool masks = true;                   // false: skeletons only (a Kinect under its own tracker)
  std::string frame_prefix;            // of its frame, for several rigs on one TF tree (e.g. rigA/)

  // The sensor as a pinhole camera (world -> optical frame): from orientation when given, else
  // looking at look_at with image "up" towards world +z.
  core::PinholeCamera camera() const;
  // The optical frame in the world (camera().worldToCamera() inverted).
  Eigen::Isometry3d opticalToWorld() const;
  std::string opticalFrame() const { return frame_prefix + name + "_depth_optical_frame"; }
};

struct RigConfig {
  std::string world_frame = "world";
  std::vector<SensorConfig> sensors;
};

// Every frame of the rig (its world and the sensors' optical frames) under `prefix`, e.g.
// "rigA/": two rigs then share one TF tree without a clash. A leading slash is dropped.
void prefixFrames(const std::string& prefix, RigConfig* rig);

// An error in a rig file: names the file and the offending key.
class RigConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a rig file. Each sensor needs name, position, exactly one of look_at (a world point on
// the optical axis) and orientation ([x, y, z, w], the optical frame's quaternion in the world,
// normalised when within 1 % of unit length), and intrinsics (fx, fy, cx, cy, width, height, at
// the native resolution); `resolution: [w, h]` rescales them to the
// published resolution; range, rate and masks (true: it publishes user masks) are optional. Throws RigConfigError naming the file,
// the sensor and the key for a missing key, a wrong type, or an impossible value.
RigConfig loadRigConfig(const std::string& path);
// The same from YAML text; `source` names it in errors.
RigConfig parseRigConfig(const std::string& yaml_text, const std::string& source);

// A rig file of `rig` that parseRigConfig reads back to the same sensors: every sensor with
// position and orientation (its optical frame in the world, whether it was given by look_at or
// orientation), intrinsics at its published resolution, range, rate and masks; every key
// commented. `header` (lines, each written as a comment) says where the poses came from.
std::string rigConfigText(const RigConfig& rig, const std::string& header);

}  // namespace skeleton_fusion::sim
