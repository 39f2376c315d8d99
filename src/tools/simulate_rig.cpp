// simulate_rig: writes the bag a real multi-Xtion rig would record, as fast as it can.
//   rosrun skeleton_fusion simulate_rig --output OUT.bag [--rig FILE] [--motion builtin:NAME|FILE.bvh]
//        [--seed N] [--duration S] [--errors FILE] [--depth] [--rate HZ] [--phase-spread S] [--mocap-rate HZ]
//        [--no-compression] [--bvh-map FILE] [--bvh-scale M_PER_UNIT]
//        [--bvh-positions auto|absolute|relative] [--no-centre] [--no-tpose-skip]
// `--name VALUE` or `--name=VALUE`; --help lists every option with its default and bounds
// (--duration <= 3600 s, --rate <= 120 Hz, --mocap-rate <= 1000 Hz). A bad command line exits 2
// with one line on stderr, a failure of the simulation 1.
// Topics: <sensor>/skeletons, <sensor>/user_mask, <sensor>/camera_info (one stamp per capture),
// <sensor>/depth/image_raw (16UC1 mm) and <sensor>/depth/camera_info with --depth,
// /mocap/skeletons (ground truth), /tf_static.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "command_line.h"
#include "progress_bar.h"
#include "simulation_options.h"
#include "skeleton_fusion/ros/simulation_bag.h"

namespace tools = skeleton_fusion::tools;

namespace {

// Hz; a real sensor's rate is 30 Hz at most (the Xtion's 60 Hz modes are QVGA depth only).
constexpr double kMaxSensorRate = 120.0;
// Hz; MoCap systems record at 100-480 Hz. Beyond, the bag grows by GBs for nothing.
constexpr double kMaxMocapRate = 1000.0;

}  // namespace

int main(int argc, char** argv) {
  skeleton_fusion::SimulationBagOptions options;
  tools::CommandLine command_line(
      "simulate_rig", "--output OUT.bag [options]",
      "Writes the bag a real multi-Xtion rig would record, from the simulator, as fast as it can:\n"
      "<sensor>/skeletons, <sensor>/user_mask, <sensor>/camera_info, with --depth\n"
      "<sensor>/depth/image_raw (16UC1, mm) and depth/camera_info, /mocap/skeletons (the ground\n"
      "truth) and /tf_static.");
  command_line.required("output", &options.output, "OUT.bag", "the bag to write");
  tools::SimulationOptions simulation(&command_line, &options.simulation);
  command_line.flag("depth", &options.simulation.depth_images,
                    "also write <sensor>/depth/image_raw (16UC1, mm; 0 = no reading) and depth/camera_info");
  command_line.number("rate", &options.simulation.rate, "HZ",
                      tools::Bounds::aboveZero(kMaxSensorRate, "Hz"),
                      "every sensor's rate (20: the paper's)", "each sensor's in the rig file");
  command_line.number("phase-spread", &options.simulation.phase_spread, "S",
                      tools::Bounds::closed(0.0, 1.0, "s"),
                      "each sensor's capture phase is uniform in [0, S): free-running sensors "
                      "have any phase of the frame period (1/30 s at 30 Hz); 0: all in step",
                      "0.01");
  command_line.number("mocap-rate", &options.mocap_rate, "HZ",
                      tools::Bounds::aboveZero(kMaxMocapRate, "Hz"), "rate of /mocap/skeletons");
  command_line.flag("no-compression", &options.compress,
                    "write uncompressed chunks (default: LZ4)", false);
  if (const auto status = command_line.parse(argc, argv)) return *status;
  if (const auto status = simulation.check()) return *status;

  try {
    const auto start = std::chrono::steady_clock::now();
    skeleton_fusion::ProgressBar progress("captures");
    const skeleton_fusion::SimulationBagSummary summary = skeleton_fusion::writeSimulationBag(
        options, [&progress](long done, long total) { progress.update(done, total); });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "simulate_rig: %s: %.1f s of '%s' seen by %d sensors, %ld captures, "
                 "%ld MoCap frames, written in %.2f s\n", options.output.c_str(), summary.duration,
                 summary.motion_name.c_str(), summary.sensors, summary.captures,
                 summary.mocap_frames, seconds);
  } catch (const std::exception& error) {
    std::cerr << "simulate_rig: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
