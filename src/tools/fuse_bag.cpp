// fuse_bag: the fusion of a bag, offline and deterministic, as fast as the machine can.
//   rosrun skeleton_fusion fuse_bag --input IN.bag --output OUT.bag [--params FILE]
//        [--methods full,viterbi_only,kalman0] [--sensors xtion1,xtion2] [--world-frame world]
//        [--without-masks all|xtion1,...]
//        [--sync-window S] [--max-wait S] [--max-joint-distance M] [--rig RIG.yaml]
// `--name VALUE` or `--name=VALUE`; --help lists every option with its default (--params: the
// package's config/fusion.yaml, and its method) and bounds. A bad command line exits 2 with one
// line on stderr; a failure of the fusion 1, e.g. a sensor the bag does not have (the message
// lists those it has).
// Writes /fusion/skeletons (the method of --params), /fusion/<method>/skeletons for each of
// --methods, and copies the input's /mocap/skeletons, sensor skeletons, /tf and /tf_static.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "command_line.h"
#include "progress_bar.h"
#include "skeleton_fusion/config/fusion_params_file.h"
#include "skeleton_fusion/ros/bag_fusion.h"

namespace core = skeleton_fusion::core;
namespace tools = skeleton_fusion::tools;

int main(int argc, char** argv) {
  skeleton_fusion::BagFusionOptions options;
  std::string params_file;
  tools::CommandLine command_line(
      "fuse_bag", "--input IN.bag --output OUT.bag [options]",
      "Fuses the sensors' skeletons of a bag, offline and deterministic: /fusion/skeletons (the\n"
      "method of --params), /fusion/<method>/skeletons for each of --methods, and a copy of the\n"
      "truth, the sensors' skeletons, /tf and /tf_static.");
  command_line.required("input", &options.input, "IN.bag",
                        "the bag to fuse (as simulate_rig or a real rig records it)");
  command_line.required("output", &options.output, "OUT.bag", "the bag to write");
  command_line.packageFile("params", &params_file, "config/fusion.yaml",
                           "the fusion's parameters; their method is the main one",
                           [](const std::string& path) {
                             return "method " + core::fusionMethodName(
                                                    skeleton_fusion::loadFusionParamsFile(path).method);
                           });
  command_line.list("methods", &options.extra_methods, "A,B",
                    "more methods, each written to /fusion/<method>/skeletons", "none",
                    core::fusionMethodNames());
  command_line.list("sensors", &options.sensors, "X,Y", "the sensors to fuse, by namespace",
                    "every <name>/skeletons topic of the bag");
  command_line.list("without-masks", &options.sensors_without_masks, "all|X,Y",
                    "sensors whose user masks are ignored (fused from their skeletons alone, "
                    "without the observation term), to measure what the masks bring",
                    "none (a sensor without a user_mask topic is fused so anyway)");
  command_line.text("world-frame", &options.world_frame, "FRAME",
                    "the frame of the fused skeletons");
  command_line.number("sync-window", &options.grouping.sync_window, "S",
                      tools::Bounds::closed(0.0, 1.0, "s"),
                      "captures of one instant lie within this of the first; 0: measured from "
                      "the stamps, the arc of the frame period holding the sensors' phases plus "
                      "4 ms, at most 90 % of the period (free-running sensors have any phase)",
                      "0 (measured)");
  command_line.number("max-wait", &options.grouping.max_wait, "S",
                      tools::Bounds::closed(0.0, 10.0, "s"),
                      "bag time a group waits for missing sensors");
  command_line.number("max-joint-distance", &options.max_joint_distance, "M",
                      tools::Bounds::aboveZero(1000.0, "m"),
                      "a sensor's joint farther than this from it is refused (no depth sensor "
                      "sees that far)");
  command_line.text("rig", &options.rig_file, "RIG.yaml",
                    "the sensors' poses from this rig file (e.g. calibrate_rig's) instead of the bag's "
                    "TF; the output's /tf_static then holds them",
                    "none: the bag's TF");
  if (const auto status = command_line.parse(argc, argv)) return *status;

  try {
    options.params = skeleton_fusion::loadFusionParamsFile(params_file);
    skeleton_fusion::ProgressBar progress("messages");
    const auto start = std::chrono::steady_clock::now();
    const skeleton_fusion::BagFusionSummary summary = skeleton_fusion::fuseBag(
        options, [&progress](long done, long total) { progress.update(done, total); });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr,
                 "fuse_bag: %s: %zu sensors, %ld captures, %ld groups, %ld fused skeletons; "
                 "%ld unpaired messages, %ld captures without transform, %ld refused, "
                 "%ld joints farther than %g m refused, %ld masks of another aspect ratio left "
                 "out, %ld skeletons fused without their mask (user_id not a label, or no "
                 "pixel); %.1f s of bag in %.2f s (%.0fx real time)\n",
                 options.output.c_str(), summary.sensors.size(), summary.captures, summary.groups,
                 summary.fused, summary.unpaired, summary.no_transform, summary.bad_captures,
                 summary.far_joints, options.max_joint_distance, summary.refused_masks,
                 summary.unlabelled_users + summary.users_without_pixels, summary.bag_seconds, seconds, summary.bag_seconds / std::max(1e-9, seconds));
    if (!summary.sensors_without_masks.empty()) {
      std::string names;
      for (const std::string& name : summary.sensors_without_masks) names += (names.empty() ? "" : ", ") + name;
      std::fprintf(stderr, "fuse_bag: without masks (no user_mask topic, or --without-masks), "
                   "fused from their skeletons alone: %s\n", names.c_str());
    }
    if (!summary.first_far_joint.empty()) {
      std::fprintf(stderr, "fuse_bag: first joint refused: %s\n", summary.first_far_joint.c_str());
    }
    if (!summary.first_refused_mask.empty()) {
      std::fprintf(stderr, "fuse_bag: first mask left out: %s\n", summary.first_refused_mask.c_str());
    }
    if (!summary.first_unlabelled_user.empty()) {
      std::fprintf(stderr, "fuse_bag: %ld skeletons with a user_id no mask label can carry, fused "
                   "without a mask; the first: %s\n",
                   summary.unlabelled_users, summary.first_unlabelled_user.c_str());
    }
    if (!summary.first_user_without_pixels.empty()) {
      std::fprintf(stderr, "fuse_bag: %ld skeletons without a pixel in their user mask, fused "
                   "without it; the first: %s\n",
                   summary.users_without_pixels, summary.first_user_without_pixels.c_str());
    }
    std::fprintf(stderr,
                 "fuse_bag: %ld tracks started, %ld ended; %ld sensor skeletons associated, %ld "
                 "ambiguous (one user over two people), %ld unclaimed\n",
                 summary.tracking.started, summary.tracking.ended, summary.tracking.associated,
                 summary.tracking.ambiguous, summary.tracking.rejected);
    if (summary.withheld_joints > 0) {
      std::fprintf(stderr, "fuse_bag: %ld fused joints withheld by the last check\n",
                   summary.withheld_joints);
    }
  } catch (const std::exception& error) {
    std::cerr << "fuse_bag: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
