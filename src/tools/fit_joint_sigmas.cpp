// fit_joint_sigmas: the dynamic model's per-joint speeds (paper eq. 7's sigma_j) fitted on
// ground-truth motions, as the paper fits them on its MoCap recordings, printed as the
// `joint_speed_sigmas` line of a fusion parameter file (config/fusion.yaml's format).
//   rosrun skeleton_fusion fit_joint_sigmas --motions A.bvh,B.bvh,builtin:squats [--rate HZ]
// Every motion is sampled at --rate (Hz, the sensors' rate: sigma_j is an RMS speed per axis,
// measured between frames at that rate) and the fit is pooled over all motions' frame pairs.
// A bad command line exits 2 with one line on stderr; a motion that cannot be loaded 1.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "command_line.h"
#include "skeleton_fusion/core/dynamic_model.h"
#include "skeleton_fusion/sim/motion_source.h"

namespace core = skeleton_fusion::core;
namespace sim = skeleton_fusion::sim;
namespace tools = skeleton_fusion::tools;

int main(int argc, char** argv) {
  std::vector<std::string> motions;
  double rate = 30.0;
  tools::CommandLine command_line(
      "fit_joint_sigmas", "--motions A.bvh,B.bvh,... [--rate HZ]",
      "The dynamic model's per-joint RMS speeds (sigma_j of the paper's eq. 7) fitted on ground-\n"
      "truth motions, pooled over all of them, printed as a fusion parameter file's\n"
      "joint_speed_sigmas line.");
  command_line.list("motions", &motions, "A,B,...",
                    "the ground-truth motions: BVH files (read with the CMU joint map) or "
                    "builtin:NAME",
                    tools::Shown("none: required"));
  command_line.number("rate", &rate, "HZ", tools::Bounds::aboveZero(1000.0, "Hz"),
                      "the rate the motions are sampled at (the sensors')");
  if (const auto status = command_line.parse(argc, argv)) return *status;
  if (motions.empty()) {
    std::cerr << "fit_joint_sigmas: --motions names no motion\n";
    return tools::kUsageError;
  }

  // The motions one after another; each starts again at stamp 0, and fitJointSpeedSigmas
  // skips the pair across a junction (its step is not positive).
  std::vector<core::Skeleton> truth;
  std::vector<double> stamps;
  try {
    for (const std::string& spec : motions) {
      sim::MotionSourceOptions options;
      options.rate = rate;
      const sim::Motion motion = sim::loadMotionSource(spec, options);
      for (size_t frame = 0; frame < motion.frames.size(); ++frame) {
        truth.push_back(motion.frames[frame]);
        stamps.push_back(frame * motion.frame_period);
      }
      std::fprintf(stderr, "%s: %zu frames at %.1f Hz\n", spec.c_str(), motion.frames.size(),
                   1.0 / motion.frame_period);
    }
  } catch (const std::exception& error) {
    std::cerr << "fit_joint_sigmas: " << error.what() << "\n";
    return 1;
  }
  const core::JointSigmas sigmas = core::fitJointSpeedSigmas(truth, stamps);
  std::printf("joint_speed_sigmas: [");
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    if (!std::isfinite(sigmas[joint])) {
      std::cerr << "\nfit_joint_sigmas: joint " << core::jointName(joint)
                << " is never valid in two successive frames\n";
      return 1;
    }
    std::printf("%s%.3f", joint == 0 ? "" : ", ", sigmas[joint]);
  }
  std::printf("]\n");
  return 0;
}
