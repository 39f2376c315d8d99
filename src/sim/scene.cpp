#include "skeleton_fusion/sim/scene.h"
#include "skeleton_fusion/config/yaml_checks.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

#include "skeleton_fusion/sim/procedural_motion.h"

namespace skeleton_fusion::sim {

namespace {

constexpr double kMaxPlacement = 20.0;       // m from the world origin: far beyond any rig
constexpr double kMaxSceneTime = 3600.0;     // s, as simulate_rig's --duration
constexpr double kMotionsSpacing = 1.0;      // m between people made from --motion

class SceneReader {
 public:
  SceneReader(std::string source, std::string folder)
      : source_(std::move(source)), folder_(std::move(folder)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw std::runtime_error(source_ + ": " + where + ": " + what);
  }

  // A finite number within [low, high].
  double number(const YAML::Node& node, const std::string& where, double low, double high) const {
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(where, "'" + node.as<std::string>("") + "' is not a number (line " +
                      std::to_string(node.Mark().line + 1) + ")");
    }
    if (!std::isfinite(value)) fail(where, "is not a finite number");
    if (value < low || value > high) {
      std::ostringstream text;
      text << value << " is outside " << low << ".." << high;
      fail(where, text.str());
    }
    return value;
  }

  ScenePerson person(const YAML::Node& node, int index) const {
    const std::string where = "people[" + std::to_string(index) + "]";
    if (!node.IsMap()) fail(where, "must be a map of keys (motion, offset, x, y, heading, start, stop)");
    ScenePerson person;
    bool has_motion = false;
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      const std::string at = where + "." + key;
      const YAML::Node& value = entry.second;
      if (key == "motion") {
        person.motion = value.as<std::string>("");
        has_motion = true;
      } else if (key == "duration") {
        person.motion_duration = number(value, at, 0.0, kMaxSceneTime);
      } else if (key == "offset") {
        person.offset = number(value, at, 0.0, kMaxSceneTime);
      } else if (key == "x") {
        person.x = number(value, at, -kMaxPlacement, kMaxPlacement);
      } else if (key == "y") {
        person.y = number(value, at, -kMaxPlacement, kMaxPlacement);
      } else if (key == "heading") {
        person.heading = number(value, at, -360.0, 360.0);
      } else if (key == "start") {
        person.start = number(value, at, 0.0, kMaxSceneTime);
      } else if (key == "stop") {
        person.stop = number(value, at, 0.0, kMaxSceneTime);
      } else {
        fail(where, "unknown key '" + key + "' (line " + std::to_string(entry.first.Mark().line + 1) +
                        "; known: motion, duration, offset, x, y, heading, start, stop)");
      }
    }
    if (!has_motion || person.motion.empty()) fail(where, "missing key 'motion'");
    const std::string builtin = "builtin:";
    if (person.motion.rfind(builtin, 0) == 0) {
      const std::string name = person.motion.substr(builtin.size());
      const std::vector<std::string>& known = proceduralMotionNames();
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        std::string names;
        for (const std::string& motion : known) names += (names.empty() ? "" : ", ") + motion;
        fail(where + ".motion", "unknown built-in motion '" + name + "' (known: " + names + ")");
      }
    } else if (!folder_.empty() && person.motion.front() != '/') {
      person.motion = folder_ + "/" + person.motion;
    }
    if (!(person.stop > person.start)) {
      std::ostringstream text;
      text << person.stop << " s is not after start = " << person.start << " s";
      fail(where + ".stop", text.str());
    }
    return person;
  }

 private:
  std::string source_, folder_;
};

}  // namespace

Scene parseScene(const std::string& yaml_text, const std::string& source, const std::string& folder) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw std::runtime_error(source + ": not valid YAML: " + error.what());
  }
  const SceneReader reader(source, folder);
  if (!root.IsMap()) reader.fail("the file", "must be a map with the key 'people'");
  if (const auto duplicate = findDuplicateKey(root)) reader.fail("line " + std::to_string(duplicate->line), describe(*duplicate));
  Scene scene;
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (key != "name" && key != "people") {
      reader.fail("line " + std::to_string(entry.first.Mark().line + 1),
                  "unknown key '" + key + "' (known: name, people)");
    }
  }
  scene.name = root["name"] ? root["name"].as<std::string>("") : "";
  if (scene.name.empty()) {
    const size_t slash = source.find_last_of('/');
    scene.name = source.substr(slash == std::string::npos ? 0 : slash + 1);
    const size_t dot = scene.name.rfind('.');
    if (dot != std::string::npos && dot > 0) scene.name.resize(dot);
  }
  const YAML::Node people = root["people"];
  if (!people || !people.IsSequence() || people.size() == 0) {
    reader.fail("people", "must be a list of 1 to " + std::to_string(kMaxScenePeople) + " people");
  }
  if (static_cast<int>(people.size()) > kMaxScenePeople) {
    reader.fail("people", std::to_string(people.size()) + " people; at most " +
                              std::to_string(kMaxScenePeople));
  }
  for (size_t p = 0; p < people.size(); ++p) {
    scene.people.push_back(reader.person(people[p], static_cast<int>(p)));
  }
  return scene;
}

Scene loadScene(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot be read");
  std::stringstream text;
  text << file.rdbuf();
  const size_t slash = path.find_last_of('/');
  return parseScene(text.str(), path, slash == std::string::npos ? "." : path.substr(0, slash));
}

Scene sceneOfMotions(const std::vector<std::string>& motions, double duration) {
  if (motions.empty() || static_cast<int>(motions.size()) > kMaxScenePeople) {
    throw std::invalid_argument(std::to_string(motions.size()) + " motions: give 1 to " +
                                std::to_string(kMaxScenePeople));
  }
  Scene scene;
  for (size_t p = 0; p < motions.size(); ++p) {
    scene.name += (p == 0 ? "" : "+") + motions[p].substr(motions[p].rfind(':') + 1);
    ScenePerson person;
    person.motion = motions[p];
    person.motion_duration = duration;
    // Side by side, centred on the rig: 0 for one person; -0.5, 0.5 for two; -1, 0, 1 ...
    person.y = kMotionsSpacing * (static_cast<double>(p) - 0.5 * (motions.size() - 1));
    scene.people.push_back(person);
  }
  return scene;
}

PlacedMotion::PlacedMotion(const ScenePerson& person, Motion motion)
    : motion_(std::move(motion)), offset_(person.offset), start_(person.start) {
  if (motion_.frames.empty() || person.offset >= motion_.duration()) {
    std::ostringstream text;
    text << "offset " << person.offset << " s is not within motion '" << motion_.name << "' ("
         << motion_.duration() << " s)";
    throw std::invalid_argument(text.str());
  }
  stop_ = std::min(person.stop, start_ + motion_.duration() - offset_);
  moved_ = person.x != 0.0 || person.y != 0.0 || person.heading != 0.0;
  rotation_ = Eigen::AngleAxisd(person.heading * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  shift_ = Eigen::Vector3d(person.x, person.y, 0.0);
}

core::Skeleton PlacedMotion::skeletonAt(double t) const {
  core::Skeleton skeleton = sim::skeletonAt(motion_, offset_ + std::clamp(t, start_, stop_) - start_);
  if (!moved_) return skeleton;
  for (Eigen::Vector3d& position : skeleton.positions) position = rotation_ * position + shift_;
  return skeleton;
}

}  // namespace skeleton_fusion::sim
