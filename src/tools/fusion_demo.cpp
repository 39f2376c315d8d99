// fusion_demo: the core's whole job on a built-in synthetic scene (no ROS, no data files).
// A person walks a circle among K sensors that err like NiTE; every fusion method is run on
// the same frames and compared with the truth, as the paper's Figure 4.
//   fusion_demo [--duration S] [--seed N] [--sensors K] [--rate HZ]
//               [--mu X] [--sigma X] [--sigma-scale X] [--noise-floor M] [--gate G]
//               [--sensor-jitter M] [--kalman-predicted 0|1]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "skeleton_fusion/core/fusion_engine.h"
#include "skeleton_fusion/core/joint_error_stats.h"
#include "skeleton_fusion/core/synthetic_scene.h"

namespace sf = skeleton_fusion::core;

namespace {

struct Options {
  double duration = 20.0;
  unsigned seed = 1;
  int sensors = 3;
  double rate = 30.0;
  sf::FusionParams fusion;
};

bool parseNumber(const char* text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text, &end);
  return end != text && *end == '\0';
}

bool parseOptions(int argc, char** argv, Options* options) {
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") return false;
    double value = 0.0;
    if (i + 1 >= argc || !parseNumber(argv[i + 1], &value)) {
      std::cerr << "fusion_demo: " << flag << " needs a number\n";
      return false;
    }
    ++i;
    if (flag == "--duration" && value > 0.0) {
      options->duration = value;
    } else if (flag == "--seed" && value >= 0.0) {
      options->seed = static_cast<unsigned>(value);
    } else if (flag == "--sensors" && value >= 1.0 && value <= 16.0) {
      options->sensors = static_cast<int>(value);
    } else if (flag == "--rate" && value > 0.0) {
      options->rate = value;
    } else if (flag == "--mu") {
      options->fusion.observation.mu = value;
    } else if (flag == "--sigma") {
      options->fusion.observation.sigma = value;
    } else if (flag == "--sigma-scale") {
      options->fusion.sigma_scale = value;
    } else if (flag == "--noise-floor") {
      options->fusion.dynamic_noise_floor = value;
    } else if (flag == "--sensor-jitter") {
      options->fusion.sensor_jitter_at_2m = value;
    } else if (flag == "--gate") {
      options->fusion.kalman.gate = value;
    } else if (flag == "--kalman-predicted") {
      options->fusion.kalman_source = value != 0.0 ? sf::KalmanHypothesisSource::kPredicted
                                                   : sf::KalmanHypothesisSource::kUpdated;
    } else {
      std::cerr << "fusion_demo: unknown option or out-of-range value: " << flag << " "
                << argv[i] << "\n";
      return false;
    }
  }
  return true;
}

void printRow(const std::string& name, const sf::JointErrorStats& stats, double microseconds) {
  std::printf("%-16s", name.c_str());
  for (double threshold : sf::kErrorThresholds) {
    std::printf(" %7.1f%%", 100.0 * stats.fractionWithin(threshold));
  }
  std::printf(" %9.1f", 1000.0 * stats.meanError());
  if (microseconds >= 0.0) std::printf(" %10.0f", microseconds);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parseOptions(argc, argv, &options)) {
    std::cerr << "usage: fusion_demo [--duration S=20] [--seed N=1] [--sensors K=3] [--rate HZ=30]\n"
                 "         [--mu 0.1] [--sigma 0.1] [--sigma-scale 1] [--noise-floor 0.02]\n"
                 "         [--sensor-jitter 0.02] [--gate 2] [--kalman-predicted 0]\n";
    return 2;
  }
  sf::SyntheticSceneParams scene_params;
  scene_params.sensor_count = options.sensors;
  scene_params.seed = options.seed;
  scene_params.rate = options.rate;
  sf::SyntheticScene scene(scene_params);

  const std::vector<std::string>& methods = sf::fusionMethodNames();
  std::vector<sf::FusionEngine> engines;
  const std::string params_error = options.fusion.validationError();
  if (!params_error.empty()) {
    std::cerr << "fusion_demo: " << params_error << "\n";
    return 2;
  }
  for (const std::string& method : methods) {
    sf::FusionParams params = options.fusion;
    params.method = sf::parseFusionMethod(method);
    engines.emplace_back(params);
  }
  std::vector<sf::JointErrorStats> sensor_stats(options.sensors), method_stats(methods.size());
  sf::JointErrorStats best_sensor_stats;
  std::vector<double> method_seconds(methods.size(), 0.0);

  const int frame_count = static_cast<int>(options.duration * options.rate);
  for (int f = 0; f < frame_count; ++f) {
    const sf::SyntheticFrame frame = scene.nextFrame();
    double best_error = std::numeric_limits<double>::infinity();
    int best = 0;
    for (int k = 0; k < options.sensors; ++k) {
      sensor_stats[k].add(frame.inputs[k].skeleton, frame.truth);
      const double error = sf::meanJointDistance(frame.inputs[k].skeleton, frame.truth);
      if (error < best_error) {
        best_error = error;
        best = k;
      }
    }
    best_sensor_stats.add(frame.inputs[best].skeleton, frame.truth);
    for (size_t m = 0; m < engines.size(); ++m) {
      const auto start = std::chrono::steady_clock::now();
      const sf::FusionOutput output = engines[m].process(frame.stamp, frame.inputs);
      method_seconds[m] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (output.valid) {
        method_stats[m].add(output.skeleton, frame.truth);
      } else {
        method_stats[m].addMissing(frame.truth);
      }
    }
  }

  std::printf("skeleton_fusion demo: synthetic walk, %d sensors, %d frames at %.0f Hz, seed %u\n",
              options.sensors, frame_count, options.rate, options.seed);
  std::printf("(the built-in stand-in scene; the rig simulator replaces it)\n\n");
  std::printf("%-16s %8s %8s %8s %8s %9s %10s\n", "estimate", "<=50mm", "<=100mm", "<=150mm",
              "<=200mm", "MPJPE mm", "us/frame");
  for (int k = 0; k < options.sensors; ++k) {
    printRow("Sensor " + std::to_string(k + 1), sensor_stats[k], -1.0);
  }
  printRow("Sensor Best", best_sensor_stats, -1.0);
  for (size_t m = 0; m < methods.size(); ++m) {
    printRow(methods[m], method_stats[m], 1e6 * method_seconds[m] / frame_count);
  }
  const sf::FusionStats& full_stats = engines[static_cast<int>(sf::FusionMethod::kFull)].stats();
  std::printf("\nfull: winning hypotheses sensor %ld, kalman %ld; gate accepted %ld, rejected %ld\n",
              full_stats.wins[0], full_stats.wins[2], full_stats.gate.accepted,
              full_stats.gate.rejected);
  return 0;
}
