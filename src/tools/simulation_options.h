// The simulation's options that simulate_rig and fusion_demo share, into a sim::SimulationSpec:
// the rig, the motion and how a BVH file is read, the seed, the duration, the error model.
#pragma once

#include <algorithm>
#include <iostream>
#include <optional>
#include <string>

#include "command_line.h"
#include "skeleton_fusion/sim/simulation_spec.h"

namespace skeleton_fusion::tools {

// s; longer is refused. A built-in motion is made that long in memory (an hour: about 0.4 GB
// at the peak, measured), and an hour of 3 sensors takes minutes to write.
constexpr double kMaxDuration = 3600.0;
// m per BVH unit: 10 (a file in decametres) is already beyond any file seen.
constexpr double kMaxBvhScale = 10.0;

class SimulationOptions {
 public:
  // Adds the options to `command_line`; they fill *spec (whose values are the defaults).
  SimulationOptions(CommandLine* command_line, sim::SimulationSpec* spec)
      : command_line_(command_line),
        spec_(spec),
        positions_(sim::bvhPositionsName(spec->bvh.positions)) {
    CommandLine& options = *command_line;
    options.packageFile("rig", &spec->rig_file, "config/rig_3_xtion.yaml",
                        "the rig: each sensor's name, pose, intrinsics, resolution, range, rate");
    options.texts("motion", &spec->motions, "builtin:NAME|FILE.bvh",
                  "a person's motion: builtin:walk_circle, turn_in_place, squats, arms, "
                  "bend_to_floor, random_poses, demo, walk_line or visit, or a BVH file; once per person "
                  "(at most 6, side by side 1 m apart along y)");
    options.text("scene", &spec->scene_file, "FILE|NAME",
                 "the people, their motions, places and times: a scene file, or NAME for the "
                 "package's config/scene_NAME.yaml (two_people_crossing, experimenter_walks_in, "
                 "three_people); replaces --motion");
    options.whole("seed", &spec->seed, "N", "seed of the sensors' errors");
    options.list("no-masks", &spec->sensors_without_masks, "all|X,Y",
                 "sensors that publish skeletons only (no user_mask, no camera_info), as a "
                 "Kinect under its own tracker: all, or by name",
                 "those the rig file gives masks: false");
    options.number("duration", &spec->duration, "S", Bounds::aboveZero(kMaxDuration, "s"),
                   "seconds to simulate: a built-in motion is made so long, a BVH clip cut",
                   "the motion's own");
    options.packageFile("errors", &spec->errors_file, "config/nite_error_model.yaml",
                        "the NiTE error model: a file, or a profile's name (default, literature, "
                        "harsh: config/nite_error_model_NAME.yaml)");
    options.text("bvh-map", &spec->bvh.joint_map_file, "FILE",
                 "YAML map from the 15 skeleton joints to the BVH file's joints (as "
                 "config/bvh_map_cmu.yaml)",
                 "the built-in CMU map that fits the file's joint names");
    options.number("bvh-scale", &spec->bvh.unit_scale, "M_PER_UNIT",
                   Bounds::aboveZero(kMaxBvhScale), "metres per BVH unit (0.0254: inches)",
                   numberText(spec->bvh.unit_scale) + " (CMU's)");
    options.choice("bvh-positions", &positions_, "MODE", {"auto", "absolute", "relative"},
                   "position channels below the root: relative adds them to the OFFSET (the BVH "
                   "convention), absolute replaces it; auto: absolute when every joint repeats "
                   "its OFFSET in them in the first frames (else doubled bones)");
    options.flag("no-centre", &spec->centre_bvh,
                 "keep the BVH motion where the file puts it (default: its mean torso moved "
                 "over the rig's centre)",
                 false);
    options.flag("no-tpose-skip", &spec->bvh.skip_tpose,
                 "keep a T-pose first frame of the BVH file (default: dropped)", false);
  }

  // After CommandLine::parse(): the BVH options are for a BVH motion only, and the loader's
  // warnings go to stderr. Empty: go on; otherwise the exit status.
  std::optional<int> check() {
    if (command_line_->given("scene") && command_line_->given("motion")) {
      return command_line_->fail("--scene and --motion both name the people: give one of them");
    }
    if (static_cast<int>(spec_->motions.size()) > sim::kMaxScenePeople) {
      return command_line_->fail("--motion given " + std::to_string(spec_->motions.size()) +
                                 " times; at most " + std::to_string(sim::kMaxScenePeople) + " people");
    }
    const bool any_bvh = command_line_->given("scene") ||
                         std::any_of(spec_->motions.begin(), spec_->motions.end(),
                                     [](const std::string& motion) { return motion.rfind("builtin:", 0) != 0; });
    if (!any_bvh) {
      for (const char* bvh_only : {"bvh-map", "bvh-scale", "bvh-positions", "no-centre",
                                   "no-tpose-skip"}) {
        if (command_line_->given(bvh_only)) {
          return command_line_->fail(std::string("--") + bvh_only + " is for a BVH --motion, not " +
                                     spec_->motions.front());
        }
      }
    }
    if (command_line_->given("scene")) {
      try {
        spec_->scene_file = sceneFile(spec_->scene_file);
      } catch (const std::exception& error) {
        return command_line_->fail(std::string("--scene: ") + error.what());
      }
    }
    if (command_line_->given("errors")) {
      try {
        spec_->errors_file = errorModelFile(spec_->errors_file);
      } catch (const std::exception& error) {
        return command_line_->fail(std::string("--errors: ") + error.what());
      }
    }
    spec_->bvh.positions = sim::parseBvhPositions(positions_);
    spec_->bvh.warn = [tool = command_line_->tool()](const std::string& warning) {
      std::cerr << tool << ": warning: " << warning << "\n";
    };
    return std::nullopt;
  }

 private:
  CommandLine* command_line_;
  sim::SimulationSpec* spec_;
  std::string positions_;
};

}  // namespace skeleton_fusion::tools
