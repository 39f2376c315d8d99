// A scene: who is in the simulated rig, doing what, where and when. Each person plays a motion
// (builtin:NAME or a BVH file), from an offset into it, turned about the world's vertical axis
// and moved, between a start and a stop time (absent before and after). config/scene_*.yaml are
// scene files; `--motion` given several times makes a scene of one person per motion.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"
#include "skeleton_fusion/sim/motion.h"

namespace skeleton_fusion::sim {

// A rig of depth sensors a few metres across has room for a handful of people; 6 is also the
// number of bodies the Kinect v2 tracks at once.
constexpr int kMaxScenePeople = 6;

struct ScenePerson {
  std::string motion = "builtin:demo";  // builtin:NAME or FILE.bvh (relative: to the scene file)
  double motion_duration = 0.0;         // s; 0: the motion's own; as --duration: longer makes a
                                        // built-in so long, shorter is the motion's beginning
  double offset = 0.0;                  // s into the motion at the person's start
  double x = 0.0, y = 0.0;              // m, where the motion's origin goes in the world frame
  double heading = 0.0;                 // degrees, the motion turned about the vertical axis
                                        // through its origin (counter-clockwise seen from above)
  double start = 0.0;                   // s of scene time the person enters
  double stop = std::numeric_limits<double>::infinity();  // s they leave; infinity: when their
                                                          // motion ends
};

struct Scene {
  std::string name;                 // for messages and the bag's summary
  std::vector<ScenePerson> people;  // 1 to kMaxScenePeople
};

// A scene file's keys: `name` (optional) and `people`, a list of maps with the keys of
// ScenePerson (motion, duration, offset, x, y, heading, start, stop; only motion is required).
// Throws std::runtime_error naming the file, the person and the key: an unknown key, a value
// that is not a finite number, no people or more than kMaxScenePeople, a negative start or
// offset, a stop not after the start, an unknown built-in motion. A relative BVH path is taken
// relative to the file's folder.
Scene loadScene(const std::string& path);
Scene parseScene(const std::string& yaml_text, const std::string& source,
                 const std::string& folder = "");

// One person per motion, all present throughout, each made `duration` long (0: its own), spread
// 1 m apart along y around the rig's centre (one person: at the motion's own place).
Scene sceneOfMotions(const std::vector<std::string>& motions, double duration);

// A scene's person with their motion loaded: where they are at each instant of scene time.
class PlacedMotion {
 public:
  // Throws std::invalid_argument when the offset is not within the motion.
  PlacedMotion(const ScenePerson& person, Motion motion);

  // Within [start, stop], up to 1 ns of rounding (a capture on the scene's end is in it).
  bool presentAt(double t) const { return t >= start_ - 1e-9 && t <= stop_ + 1e-9; }
  // The placed skeleton at scene time t (clamped to the person's span).
  core::Skeleton skeletonAt(double t) const;
  double start() const { return start_; }
  double stop() const { return stop_; }  // finite: a given stop, or when the motion ends
  const Motion& motion() const { return motion_; }

 private:
  Motion motion_;
  double offset_, start_, stop_;
  bool moved_;  // false: the motion as it is (no turn, no shift)
  Eigen::Matrix3d rotation_;
  Eigen::Vector3d shift_;
};

}  // namespace skeleton_fusion::sim
