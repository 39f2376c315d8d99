// A simulation as the tools and the nodelet name it: files, motions or a scene, seed; and the
// one place that loads them into a RigSimulator.
#pragma once

#include <string>
#include <vector>

#include "skeleton_fusion/sim/bvh_loader.h"
#include "skeleton_fusion/sim/rig_simulator.h"

namespace skeleton_fusion::sim {

struct SimulationSpec {
  std::string rig_file;                 // config/rig_*_xtion.yaml
  std::string errors_file;              // config/nite_error_model.yaml
  // One person per motion (builtin:NAME or FILE.bvh), side by side (sim/scene.h,
  // sceneOfMotions), unless a scene file is given.
  std::vector<std::string> motions = {"builtin:demo"};
  std::string scene_file;               // config/scene_*.yaml; empty: the motions
  unsigned seed = 1;
  double duration = 0.0;                // s; 0 = the motion's own. A scene: cut to this
  double rate = 0.0;                    // Hz; above 0 replaces every sensor's rate (20: the paper's)
  bool depth_images = false;
  double phase_spread = 0.010;          // s; each sensor's capture phase is uniform in [0, this)
  // Sensors that publish skeletons only (no user_mask, no camera_info), by name; "all": every
  // sensor. Added to those the rig file gives `masks: false`.
  std::vector<std::string> sensors_without_masks;
  // A BVH motion only: how the file is read (joint map, metres per unit, T-pose skipping,
  // position channels, warnings), and whether its mean torso is moved over the rig's centre.
  BvhLoadOptions bvh;
  bool centre_bvh = true;
};

// Loads the rig, the error model, the scene (or the motions) and each person's motion, and builds
// the simulator. Person p > 0's built-in random_poses draws from seed + p. Throws
// RigConfigError, BvhError, std::runtime_error or std::invalid_argument naming the file, key or
// value at fault (a scene's person: the file and people[p]).
RigSimulator makeSimulator(const SimulationSpec& spec);

}  // namespace skeleton_fusion::sim
