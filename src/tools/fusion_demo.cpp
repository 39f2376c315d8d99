// fusion_demo: the package's whole job on the simulated rig, without ROS: a built-in motion (or
// a BVH file) watched by the sensors of a rig file that err like NiTE, fused by every method
// on the same frames, and compared with the truth as in the paper's Figure 4.
//   fusion_demo [--rig FILE] [--motion builtin:NAME|FILE.bvh] [--seed N] [--duration S]
//               [--errors FILE] [--bvh-map FILE] [--bvh-scale M_PER_UNIT]
//               [--bvh-positions auto|absolute|relative] [--no-centre] [--no-tpose-skip]
//               [--params FILE] [--mu X] [--sigma X] [--sigma-scale X] [--noise-floor M]
//               [--sensor-jitter M] [--gate G] [--kalman-predicted 0|1]
// `--name VALUE` or `--name=VALUE`; --help lists every option with its default and bounds
// (--duration <= 3600 s; the fusion's flags replace the --params file's values). A bad command
// line exits 2 with one line on stderr, a failure 1.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "command_line.h"
#include "simulation_options.h"
#include "skeleton_fusion/config/fusion_params_file.h"
#include "skeleton_fusion/core/fusion_engine.h"
#include "skeleton_fusion/eval/accuracy_metrics.h"
#include "skeleton_fusion/ros/package_files.h"
#include "skeleton_fusion/sim/simulation_spec.h"

namespace core = skeleton_fusion::core;
namespace sim = skeleton_fusion::sim;
namespace tools = skeleton_fusion::tools;

namespace {

// A fusion parameter that a flag replaces after the --params file is read.
struct FusionFlag {
  const char* name;
  const char* value_name;
  tools::Bounds bounds;
  const char* help;
  double& (*field)(core::FusionParams&);
  double value = 0.0;
};

std::vector<FusionFlag> fusionFlags() {
  using tools::Bounds;
  using P = core::FusionParams;
  return {
      {"mu", "X", Bounds::closed(0, 1), "the observation model's expected normalised XOR (eq. 6)",
       [](P& p) -> double& { return p.observation.mu; }},
      {"sigma", "X", Bounds::aboveZero(10), "the observation model's spread (eq. 6)",
       [](P& p) -> double& { return p.observation.sigma; }},
      {"sigma-scale", "X", Bounds::aboveZero(100), "scale of the dynamic model's joint speeds (eq. 7)",
       [](P& p) -> double& { return p.sigma_scale; }},
      {"noise-floor", "M", Bounds::closed(0, 1, "m"), "least noise of any hypothesis",
       [](P& p) -> double& { return p.dynamic_noise_floor; }},
      {"sensor-jitter", "M", Bounds::closed(0, 1, "m"), "a sensor's per-axis joint noise at 2 m",
       [](P& p) -> double& { return p.sensor_jitter_at_2m; }},
      {"gate", "G", Bounds::aboveZero(100), "the Kalman filters' Mahalanobis gate",
       [](P& p) -> double& { return p.kalman.gate; }},
  };
}

// "the --params file's (0.1 in the package's config/fusion.yaml)", read when --help asks.
tools::Shown packageValue(std::function<std::string(core::FusionParams)> value) {
  return std::function<std::string()>([value] {
    std::string shown = "the --params file's";
    try {
      const core::FusionParams params = skeleton_fusion::loadFusionParamsFile(
          skeleton_fusion::packageFile("config/fusion.yaml"));
      shown += " (" + value(params) + " in the package's config/fusion.yaml)";
    } catch (const std::exception&) {
    }
    return shown;
  });
}

void printRow(const std::string& name, const skeleton_fusion::eval::AccuracyAccumulator& stats,
              double microseconds) {
  const skeleton_fusion::eval::AccuracyFigures figures = stats.summary().overall;
  std::printf("%-16s", name.c_str());
  for (double within : figures.within) std::printf(" %7.1f%%", 100.0 * within);
  std::printf(" %9.1f", 1000.0 * figures.mpjpe);
  if (microseconds >= 0.0) std::printf(" %10.0f", microseconds);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  sim::SimulationSpec spec;
  std::string params_file;
  std::vector<FusionFlag> fusion_flags = fusionFlags();
  std::string kalman_predicted;
  tools::CommandLine command_line(
      "fusion_demo", "[options]",
      "The package's whole job on the simulated rig, without ROS: a motion watched by the rig's\n"
      "sensors that err like NiTE, fused by every method on the same frames, and compared with\n"
      "the truth as in the paper's Figure 4.");
  tools::SimulationOptions simulation(&command_line, &spec);
  command_line.packageFile("params", &params_file, "config/fusion.yaml",
                           "the fusion's parameters, read before the flags below");
  for (FusionFlag& flag : fusion_flags) {
    command_line.number(flag.name, &flag.value, flag.value_name, flag.bounds, flag.help,
                        packageValue([&flag](core::FusionParams params) {
                          return tools::numberText(flag.field(params));
                        }));
  }
  command_line.choice("kalman-predicted", &kalman_predicted, "0|1", {"0", "1"},
                      "1: the Kalman hypothesis is the filter's prediction, 0: its update",
                      packageValue([](core::FusionParams params) {
                        return params.kalman_source == core::KalmanHypothesisSource::kPredicted
                                   ? "1"
                                   : "0";
                      }));
  if (const auto status = command_line.parse(argc, argv)) return *status;
  if (const auto status = simulation.check()) return *status;

  core::FusionParams fusion;
  try {
    fusion = skeleton_fusion::loadFusionParamsFile(params_file);
  } catch (const std::exception& error) {
    std::cerr << "fusion_demo: " << error.what() << "\n";
    return 1;
  }
  for (FusionFlag& flag : fusion_flags) {
    if (command_line.given(flag.name)) flag.field(fusion) = flag.value;
  }
  if (command_line.given("kalman-predicted")) {
    fusion.kalman_source = kalman_predicted == "1" ? core::KalmanHypothesisSource::kPredicted
                                                 : core::KalmanHypothesisSource::kUpdated;
  }
  const std::string params_error = fusion.validationError();
  if (!params_error.empty()) {
    return command_line.fail("the fusion's parameters (" + params_file + " and the flags): " +
                             params_error);
  }
  try {
    sim::RigSimulator simulator = sim::makeSimulator(spec);
    if (simulator.personCount() > 1) {
      // Its engines are one person's; the fusion of several people is PersonFusion's.
      std::cerr << "fusion_demo: '" << simulator.sceneName() << "' has " << simulator.personCount()
                << " people; fusion_demo compares the methods on one person. For several, run "
                   "simulate_rig --scene, fuse_bag and evaluate (or benchmark_accuracy --scenes)\n";
      return 1;
    }
    const sim::RigConfig& rig = simulator.rig();
    const sim::Motion& motion = simulator.motion();
    const int sensor_count = static_cast<int>(rig.sensors.size());

    const std::vector<std::string>& methods = core::fusionMethodNames();
    std::vector<core::FusionEngine> engines;
    for (const std::string& method : methods) {
      core::FusionParams params = fusion;
      params.method = core::parseFusionMethod(method);
      engines.emplace_back(params);
    }
    using skeleton_fusion::eval::AccuracyAccumulator;
    std::vector<AccuracyAccumulator> sensor_stats(sensor_count), method_stats(methods.size());
    AccuracyAccumulator best_sensor_stats;
    std::vector<double> method_seconds(methods.size(), 0.0);

    // One capture per sensor makes a frame (the sensors run at one rate, phases within a period).
    std::vector<core::SensorInput> inputs;
    std::vector<sim::SensorCapture> group;
    sim::SensorCapture capture;
    long frames = 0;
    while (simulator.next(&capture)) {
      group.push_back(capture);
      if (static_cast<int>(group.size()) < sensor_count) continue;
      inputs.clear();
      double stamp = 0.0, time = 0.0;
      double best_error = std::numeric_limits<double>::infinity();
      int best = -1;
      for (const sim::SensorCapture& member : group) {
        inputs.push_back(sim::toSensorInput(member, rig.sensors[member.sensor]));
        stamp += member.stamp / group.size();
        time += member.capture_time / group.size();
        // One person for now: the first user of each sensor against person 0's truth.
        const core::Skeleton truth = simulator.personTruthAt(0, member.capture_time);
        if (!inputs.back().has_skeleton) {
          sensor_stats[member.sensor].addMissing(member.capture_time, truth);
          continue;
        }
        sensor_stats[member.sensor].add(member.capture_time, inputs.back().skeleton, truth);
        const double error = core::meanJointDistance(inputs.back().skeleton, truth);
        if (error < best_error) {
          best_error = error;
          best = static_cast<int>(inputs.size()) - 1;
        }
      }
      const core::Skeleton truth = simulator.personTruthAt(0, time);
      if (best >= 0) {
        best_sensor_stats.add(time, inputs[best].skeleton, truth);
      } else {
        best_sensor_stats.addMissing(time, truth);
      }
      for (size_t m = 0; m < engines.size(); ++m) {
        const auto start = std::chrono::steady_clock::now();
        const core::FusionOutput output = engines[m].process(stamp, inputs);
        method_seconds[m] +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (output.valid) {
          method_stats[m].add(time, output.skeleton, truth);
        } else {
          method_stats[m].addMissing(time, truth);
        }
      }
      group.clear();
      ++frames;
    }

    std::printf("skeleton_fusion demo: '%s' (%.1f s) seen by %d simulated sensors (%s), %ld "
                "frames, seed %u\n\n", motion.name.c_str(), motion.duration(), sensor_count,
                spec.rig_file.c_str(), frames, spec.seed);
    std::printf("%-16s %8s %8s %8s %8s %9s %10s\n", "estimate", "<=50mm", "<=100mm", "<=150mm",
                "<=200mm", "MPJPE mm", "us/frame");
    for (int k = 0; k < sensor_count; ++k) printRow(rig.sensors[k].name, sensor_stats[k], -1.0);
    printRow("Sensor Best", best_sensor_stats, -1.0);
    for (size_t m = 0; m < methods.size(); ++m) {
      printRow(methods[m], method_stats[m], 1e6 * method_seconds[m] / std::max(1L, frames));
    }
    const core::FusionStats& stats =
        engines[static_cast<int>(core::FusionMethod::kFullMirror)].stats();
    std::printf("\nfull_mirror: winning hypotheses sensor %ld, mirrored %ld, kalman %ld; gate "
                "accepted %ld, rejected %ld\n", stats.wins[0], stats.wins[1], stats.wins[2],
                stats.gate.accepted, stats.gate.rejected);
  } catch (const std::exception& error) {
    std::cerr << "fusion_demo: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
