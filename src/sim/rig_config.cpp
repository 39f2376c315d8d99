#include "skeleton_fusion/sim/rig_config.h"

#include <yaml-cpp/yaml.h>

#include "skeleton_fusion/config/yaml_checks.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace skeleton_fusion::sim {

namespace {

// m; a sensor farther from the world origin is a typo (a unit, an exponent).
constexpr double kMaxCoordinate = 1000.0;
// pixels; no depth camera has a wider or taller image (an allocation is sized by it).
constexpr int kMaxImageSide = 10000;
// pixels; a focal length above is no lens's at these sizes.
constexpr double kMaxFocalLength = 1e5;
// m; no depth sensor reads farther.
constexpr double kMaxRange = 100.0;

const char* const kSensorKeys[] = {"name", "position", "look_at", "orientation", "intrinsics",
                                   "resolution", "range", "rate", "masks"};

class RigReader {
 public:
  explicit RigReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw RigConfigError(source_ + ": " + where + ": " + what);
  }

  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& where) const {
    if (!map.IsMap() || !map[key]) fail(where, "missing key '" + key + "'");
    return map[key];
  }

  double number(const YAML::Node& node, const std::string& where) const {
    try {
      const double value = node.as<double>();
      if (!std::isfinite(value)) fail(where, "is not a finite number");
      return value;
    } catch (const YAML::Exception&) {
      fail(where, "is not a number (line " + std::to_string(node.Mark().line + 1) + ")");
    }
  }

  // A number within [low, high].
  double bounded(const YAML::Node& node, const std::string& where, double low, double high,
                 const std::string& unit) const {
    const double value = number(node, where);
    if (value < low || value > high) {
      std::ostringstream text;
      text << value << " " << unit << " is outside " << low << ".." << high << " " << unit
           << " (line " << node.Mark().line + 1 << ")";
      fail(where, text.str());
    }
    return value;
  }

  // A whole number of pixels in 1..kMaxImageSide.
  int pixels(const YAML::Node& node, const std::string& where) const {
    const double value = number(node, where);
    if (value != std::floor(value) || value < 1 || value > kMaxImageSide) {
      std::ostringstream text;
      text << value << " must be a whole number of pixels in 1.." << kMaxImageSide << " (line "
           << node.Mark().line + 1 << ")";
      fail(where, text.str());
    }
    return static_cast<int>(value);
  }

  std::string text(const YAML::Node& node, const std::string& where) const {
    if (!node.IsScalar()) {
      fail(where, "must be a string, not " + yamlTypeName(node) + " (line " +
                      std::to_string(node.Mark().line + 1) + ")");
    }
    return node.Scalar();
  }

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& where) const {
    if (!node.IsSequence() || node.size() != 3) fail(where, "must be a list of 3 numbers [x, y, z]");
    return {bounded(node[0], where + "[0]", -kMaxCoordinate, kMaxCoordinate, "m"),
            bounded(node[1], where + "[1]", -kMaxCoordinate, kMaxCoordinate, "m"),
            bounded(node[2], where + "[2]", -kMaxCoordinate, kMaxCoordinate, "m")};
  }

  // [x, y, z, w], normalised when within 1 % of unit length.
  Eigen::Quaterniond quaternion(const YAML::Node& node, const std::string& where) const {
    if (!node.IsSequence() || node.size() != 4) fail(where, "must be a list of 4 numbers [x, y, z, w]");
    Eigen::Quaterniond q(number(node[3], where + "[3]"), number(node[0], where + "[0]"),
                         number(node[1], where + "[1]"), number(node[2], where + "[2]"));
    if (std::abs(q.norm() - 1.0) > 0.01) {
      fail(where, "is not a unit quaternion (norm " + std::to_string(q.norm()) +
                      "; [x, y, z, w] with x^2 + y^2 + z^2 + w^2 = 1)");
    }
    return q.normalized();
  }

  SensorConfig sensor(const YAML::Node& node, int index) const {
    SensorConfig sensor;
    std::string where = "sensors[" + std::to_string(index) + "]";
    if (!node.IsMap()) fail(where, "must be a map of keys");
    sensor.name = text(require(node, "name", where), where + ".name");
    if (sensor.name.empty() || sensor.name.find_first_of("/ ") != std::string::npos) {
      fail(where + ".name", "'" + sensor.name + "' must be a non-empty name without '/' or spaces");
    }
    where = "sensor " + sensor.name;
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      if (std::find(std::begin(kSensorKeys), std::end(kSensorKeys), key) == std::end(kSensorKeys)) {
        fail(where, "unknown key '" + key + "' (line " + std::to_string(entry.first.Mark().line + 1) +
                        "); a sensor's keys: name, position, look_at or orientation, intrinsics, "
                        "resolution, range, rate, masks");
      }
    }
    sensor.position = vector3(require(node, "position", where), where + ".position");
    if (node["look_at"] && node["orientation"]) {
      fail(where, "gives both look_at and orientation: give exactly one of them");
    }
    if (!node["look_at"] && !node["orientation"]) {
      fail(where, "missing key 'look_at' (a world point on the optical axis) or 'orientation' "
                  "([x, y, z, w], the optical frame's quaternion in the world)");
    }
    if (node["look_at"]) {
      sensor.look_at = vector3(node["look_at"], where + ".look_at");
      if ((sensor.look_at - sensor.position).norm() < 1e-6) {
        fail(where + ".look_at", "is the sensor's own position");
      }
    } else {
      sensor.orientation = quaternion(node["orientation"], where + ".orientation");
      sensor.look_at = sensor.position + *sensor.orientation * Eigen::Vector3d::UnitZ();
    }
    const YAML::Node intrinsics = require(node, "intrinsics", where);
    const std::string at = where + ".intrinsics";
    core::CameraIntrinsics native;
    native.fx = bounded(require(intrinsics, "fx", at), at + ".fx", 0.0, kMaxFocalLength, "pixels");
    native.fy = bounded(require(intrinsics, "fy", at), at + ".fy", 0.0, kMaxFocalLength, "pixels");
    native.cx = number(require(intrinsics, "cx", at), at + ".cx");
    native.cy = number(require(intrinsics, "cy", at), at + ".cy");
    native.width = pixels(require(intrinsics, "width", at), at + ".width");
    native.height = pixels(require(intrinsics, "height", at), at + ".height");
    const std::string native_error = native.validationError();
    if (!native_error.empty()) fail(at, native_error);
    sensor.intrinsics = native;
    if (node["resolution"]) {
      const YAML::Node resolution = node["resolution"];
      if (!resolution.IsSequence() || resolution.size() != 2) {
        fail(where + ".resolution", "must be [width, height]");
      }
      const int width = pixels(resolution[0], where + ".resolution[0]");
      const int height = pixels(resolution[1], where + ".resolution[1]");
      if (width <= 0 || height <= 0 || width > native.width || height > native.height) {
        fail(where + ".resolution", std::to_string(width) + "x" + std::to_string(height) +
                                        " must be positive and at most the native " +
                                        std::to_string(native.width) + "x" +
                                        std::to_string(native.height));
      }
      sensor.intrinsics = native.scaledTo(width, height);
    }
    if (node["range"]) {
      const YAML::Node range = node["range"];
      if (!range.IsSequence() || range.size() != 2) fail(where + ".range", "must be [min, max] in m");
      sensor.min_range = number(range[0], where + ".range[0]");
      sensor.max_range = bounded(range[1], where + ".range[1]", 0.0, kMaxRange, "m");
      if (!(sensor.min_range > 0.0 && sensor.max_range > sensor.min_range)) {
        fail(where + ".range", "must satisfy 0 < min < max");
      }
    }
    if (node["rate"]) {
      sensor.rate = number(node["rate"], where + ".rate");
      if (!(sensor.rate > 0.0 && sensor.rate <= 1000.0)) fail(where + ".rate", "must be in (0, 1000] Hz");
    }
    if (node["masks"]) {
      try {
        sensor.masks = node["masks"].as<bool>();
      } catch (const YAML::Exception&) {
        fail(where + ".masks", "must be true or false");
      }
    }
    return sensor;
  }

 private:
  std::string source_;
};

}  // namespace

core::PinholeCamera SensorConfig::camera() const {
  if (!orientation) return core::PinholeCamera::lookingAt(intrinsics, position, look_at);
  Eigen::Isometry3d optical_to_world = Eigen::Isometry3d::Identity();
  optical_to_world.linear() = orientation->normalized().toRotationMatrix();
  optical_to_world.translation() = position;
  return core::PinholeCamera(intrinsics, optical_to_world.inverse());
}

Eigen::Isometry3d SensorConfig::opticalToWorld() const { return camera().worldToCamera().inverse(); }

std::string rigConfigText(const RigConfig& rig, const std::string& header) {
  std::ostringstream text;
  text.precision(9);
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) text << "# " << line << "\n";
  text << "# Keys per sensor:\n"
          "#   name         topics <name>/skeletons, <name>/user_mask, <name>/camera_info; TF frame\n"
          "#                <name>_depth_optical_frame\n"
          "#   position     [x, y, z] m, the optical frame's origin in the world frame (z up, floor at 0)\n"
          "#   orientation  [x, y, z, w] the optical frame's (x right, y down, z forward) quaternion\n"
          "#                in the world; a rig file may give look_at: [x, y, z] instead\n"
          "#   intrinsics   fx, fy, cx, cy (pixels) at width x height\n"
          "#   resolution   [w, h] published resolution (here the intrinsics' own)\n"
          "#   range        [min, max] m of valid depth\n"
          "#   rate         Hz\n"
          "#   masks        true: it publishes user_mask and camera_info; false: skeletons only\n";
  text << "world_frame: " << rig.world_frame << "\n";
  text << "sensors:\n";
  for (const SensorConfig& sensor : rig.sensors) {
    const Eigen::Isometry3d pose = sensor.opticalToWorld();
    const Eigen::Quaterniond q(pose.linear());
    const core::CameraIntrinsics& k = sensor.intrinsics;
    text << "  - name: " << sensor.name << "\n";
    text << "    position: [" << pose.translation().x() << ", " << pose.translation().y() << ", "
         << pose.translation().z() << "]\n";
    text << "    orientation: [" << q.x() << ", " << q.y() << ", " << q.z() << ", " << q.w() << "]\n";
    text << "    intrinsics: {fx: " << k.fx << ", fy: " << k.fy << ", cx: " << k.cx << ", cy: " << k.cy
         << ", width: " << k.width << ", height: " << k.height << "}\n";
    text << "    resolution: [" << k.width << ", " << k.height << "]\n";
    text << "    range: [" << sensor.min_range << ", " << sensor.max_range << "]\n";
    text << "    rate: " << sensor.rate << "\n";
    text << "    masks: " << (sensor.masks ? "true" : "false") << "\n";
  }
  return text.str();
}

RigConfig parseRigConfig(const std::string& yaml_text, const std::string& source) {
  const RigReader reader(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw RigConfigError(source + ": not valid YAML: " + error.what());
  }
  RigConfig rig;
  if (root.IsNull()) reader.fail("rig", "the file is empty; a rig file lists its sensors (see config/rig_3_xtion.yaml)");
  if (!root.IsMap()) reader.fail("rig", "must be a map with world_frame and sensors, not " + yamlTypeName(root));
  if (const auto duplicate = findDuplicateKey(root)) reader.fail("line " + std::to_string(duplicate->line), describe(*duplicate));
  for (const auto& entry : root) {
    const std::string key = entry.first.Scalar();
    if (key != "world_frame" && key != "sensors") {
      reader.fail("line " + std::to_string(entry.first.Mark().line + 1),
                  "unknown key '" + key + "'; a rig file has world_frame and sensors");
    }
  }
  if (root["world_frame"]) rig.world_frame = reader.text(root["world_frame"], "world_frame");
  const YAML::Node sensors = reader.require(root, "sensors", "rig");
  if (!sensors.IsSequence() || sensors.size() == 0) {
    reader.fail("sensors", "must be a non-empty list of sensors, not " + yamlTypeName(sensors));
  }
  std::set<std::string> names;
  for (size_t i = 0; i < sensors.size(); ++i) {
    rig.sensors.push_back(reader.sensor(sensors[i], static_cast<int>(i)));
    if (!names.insert(rig.sensors.back().name).second) {
      reader.fail("sensor " + rig.sensors.back().name, "the name is used twice");
    }
  }
  return rig;
}

RigConfig loadRigConfig(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw RigConfigError(path + ": cannot be read");
  std::stringstream text;
  text << file.rdbuf();
  return parseRigConfig(text.str(), path);
}

void prefixFrames(const std::string& prefix, RigConfig* rig) {
  std::string clean = prefix;
  while (!clean.empty() && clean.front() == '/') clean.erase(0, 1);
  rig->world_frame = clean + rig->world_frame;
  for (SensorConfig& sensor : rig->sensors) sensor.frame_prefix = clean;
}

}  // namespace skeleton_fusion::sim
