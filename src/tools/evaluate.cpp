// evaluate: the accuracy of every estimate in a bag against its ground truth (see
// ros/bag_evaluation.h for the rows), as a table on stdout, JSON, CSV and a Figure-4 plot.
//   rosrun skeleton_fusion evaluate --bag FUSED.bag [--truth /mocap/skeletons] [--json OUT.json]
//        [--csv OUT.csv] [--plot OUT.png] [--latency auto|S] [--latency-range S]
//        [--world-frame world] [--match-gate 0.5] [--align none|rigid] [--align-row ROW]
//        [--align-outlier-factor 3]
// `--name VALUE` or `--name=VALUE`; --help lists every option with its default and bounds
// (|latency| <= 2 s, 0 < latency range <= 2 s, 0 < match gate <= 5 m). Below the accuracy
// table, the tracking table (identity switches, MOTA, IDF1...; eval/tracking_metrics.h). A bad command line exits 2 with one line on
// stderr; a failure 1, e.g. a bag with nothing to evaluate (the message lists its topics).
// --align rigid fits the truth's frame to the world first (eval/evaluation_session.h) and prints
// the transform above the table. A bag without the truth topic gets the truth-free figures
// (jitter, bone-length std, distance to each sensor) instead of the accuracy table.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "command_line.h"
#include "progress_bar.h"
#include "skeleton_fusion/eval/evaluation_report.h"
#include "skeleton_fusion/ros/bag_evaluation.h"
#include "skeleton_fusion/ros/package_files.h"

using skeleton_fusion::ProgressBar;
namespace tools = skeleton_fusion::tools;

namespace {

// s; a fixed latency, or the latency search's half-range, beyond this is not a clock offset
// between the sensors and the MoCap system but a mistake.
constexpr double kMaxLatency = 2.0;
const tools::Bounds kLatencyBounds = tools::Bounds::closed(-kMaxLatency, kMaxLatency, "s");
// m; a gate beyond this would match a skeleton to someone across the room.
constexpr double kMaxMatchGate = 5.0;

bool writeFile(const std::string& path, const std::string& text) {
  std::ofstream file(path);
  file << text;
  if (!file) std::cerr << "evaluate: cannot write " << path << "\n";
  return static_cast<bool>(file);
}

}  // namespace

int main(int argc, char** argv) {
  skeleton_fusion::BagEvaluationOptions options;
  std::string json_path, csv_path, plot_path, latency = "auto";
  double latency_range = 0.25;
  std::string align = "none";
  tools::CommandLine command_line(
      "evaluate", "--bag FUSED.bag [options]",
      "The accuracy of every estimate in a bag against its ground truth: a row per <sensor>/skeletons\n"
      "(moved to the world frame through the bag's TF), /fusion/skeletons (fusion) and\n"
      "/fusion/<method>/skeletons (<method>), plus the oracle best_sensor; a table on stdout,\n"
      "JSON, CSV and a Figure-4 plot.");
  command_line.required("bag", &options.bag, "FUSED.bag", "the bag to evaluate (as fuse_bag writes it)");
  command_line.text("truth", &options.truth_topic, "TOPIC", "SkeletonArray topic of the ground truth");
  command_line.text("world-frame", &options.world_frame, "FRAME", "the frame of the truth");
  command_line.text("json", &json_path, "OUT.json", "the report as JSON (per row and per joint)");
  command_line.text("csv", &csv_path, "OUT.csv", "the report as CSV");
  command_line.text("plot", &plot_path, "OUT.png", "bars per threshold per row, as the paper's Figure 4");
  command_line.text("latency", &latency, "auto|S",
                    "s the estimates are stamped after the truth they show (" +
                        kLatencyBounds.text("S") +
                        "); auto estimates it from the sensors' raw skeletons");
  command_line.number("latency-range", &latency_range, "S",
                      tools::Bounds::aboveZero(kMaxLatency, "s"),
                      "the latency search covers -S..S");
  command_line.number("match-gate", &options.evaluation.match_gate, "M",
                      tools::Bounds::aboveZero(kMaxMatchGate, "m"),
                      "a skeleton farther than M (MPJPE over common joints) from a person is not "
                      "theirs (a false positive, the person missed)");
  command_line.choice("align", &align, "MODE", {"none", "rigid"},
                      "rigid: the truth's frame is not calibrated to the world; fit one rigid "
                      "transform (both left/right labellings tried) on a reference row's joints "
                      "and move the truth by it before scoring");
  command_line.text("align-row", &options.evaluation.alignment.reference_row, "ROW",
                    "the row --align rigid fits on (a sensor, fusion or a method)",
                    "every sensor row pooled");
  command_line.number("align-outlier-factor", &options.evaluation.alignment.fit.outlier_factor,
                      "K", tools::Bounds::aboveZero(100.0, ""),
                      "--align rigid leaves out joint pairs farther than K times the median "
                      "residual (K > 1)");
  if (const auto status = command_line.parse(argc, argv)) return *status;
  options.evaluation.alignment.rigid = align == "rigid";
  if (!(options.evaluation.alignment.fit.outlier_factor > 1.0)) {
    std::cerr << "evaluate: --align-outlier-factor "
              << options.evaluation.alignment.fit.outlier_factor << " must be above 1\n";
    return tools::kUsageError;
  }
  if (latency != "auto") {
    double fixed = 0.0;
    if (!command_line.toNumber("latency", latency, kLatencyBounds, &fixed)) {
      return tools::kUsageError;
    }
    options.evaluation.fixed_latency = fixed;
  }
  options.evaluation.latency_search.min_latency = -latency_range;
  options.evaluation.latency_search.max_latency = latency_range;

  try {
    ProgressBar progress("messages");
    const skeleton_fusion::BagEvaluation evaluation = skeleton_fusion::evaluateBag(
        options, [&progress](long done, long total) { progress.update(done, total); });
    const auto& result = evaluation.result;
    if (!result.truth) {
      std::printf("%s: %ld frames, no ground truth (no topic %s): truth-free figures only\n",
                  options.bag.c_str(), result.frames, options.truth_topic.c_str());
    } else {
      std::printf("%s: %ld frames, latency %.1f ms (%s), %ld truth messages\n", options.bag.c_str(),
                  result.frames, 1e3 * result.latency,
                  result.latency_estimated ? "estimated" : "fixed", evaluation.truth_messages);
    }
    if (evaluation.no_transform > 0) {
      std::printf("  %ld sensor skeletons had no transform to %s and were left out\n",
                  evaluation.no_transform, options.world_frame.c_str());
    }
    if (result.alignment) {
      std::printf("%s", skeleton_fusion::eval::alignmentText(*result.alignment).c_str());
    } else if (result.truth && !evaluation.truth_frame.empty() &&
               evaluation.truth_frame != options.world_frame) {
      std::printf("  the truth is in frame %s, taken as %s as it is (--align rigid fits the "
                  "transform between them)\n",
                  evaluation.truth_frame.c_str(), options.world_frame.c_str());
    }
    if (result.truth) {
      std::printf("%s", skeleton_fusion::eval::reportTable(result.rows).c_str());
      const std::string tracking = skeleton_fusion::eval::trackingTable(result.rows);
      if (!tracking.empty()) std::printf("\ntracking (gate %.2f m)\n%s", options.evaluation.match_gate,
                                         tracking.c_str());
      std::printf("\ntruth-free figures (every frame of each row)\n%s",
                  skeleton_fusion::eval::truthFreeTable(result.rows, false).c_str());
    } else {
      std::printf("%s", skeleton_fusion::eval::truthFreeTable(result.rows, true).c_str());
    }
    const std::string json = skeleton_fusion::eval::reportJson(
        result.rows, result.truth ? result.latency : std::nan(""), result.frames, result.truth,
        result.alignment);
    if (!json_path.empty() && !writeFile(json_path, json)) return 1;
    if (!result.truth && (!csv_path.empty() || !plot_path.empty())) {
      std::cerr << "evaluate: no ground truth: --csv and --plot, which hold accuracy figures, "
                   "are not written (--json has the truth-free figures)\n";
      return 0;
    }
    if (!csv_path.empty() && !writeFile(csv_path, skeleton_fusion::eval::reportCsv(result.rows))) {
      return 1;
    }
    if (!plot_path.empty()) {
      // The plot is drawn by scripts/plot_accuracy (matplotlib) from the JSON.
      const std::string report = json_path.empty() ? plot_path + ".json" : json_path;
      if (json_path.empty() && !writeFile(report, json)) return 1;
      const std::string plotter = skeleton_fusion::packageExecutable("plot_accuracy");
      const int status = skeleton_fusion::runProgram(plotter, {report, plot_path});
      if (status != 0) {
        std::cerr << "evaluate: " << plotter << " " << report << " " << plot_path
                  << " exited with " << status << "\n";
        return 1;
      }
    }
  } catch (const std::exception& error) {
    std::cerr << "evaluate: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
