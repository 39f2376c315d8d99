// One evaluation: ground truth and any number of estimate streams (each sensor's raw skeleton,
// each fusion method) in, one report row per stream plus the oracle "best sensor" out. Shared
// by the offline `evaluate` tool and the live evaluation node, so both compute the same rows.
//
// Estimates are kept until result(): the constant latency between the estimate and MoCap
// clocks must be known before any frame is scored. It is estimated from the sensors' raw
// skeletons (a fusion method's own lag is part of its error, not of the clocks' offset), or
// from every stream when there is no sensor, unless it is fixed.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "skeleton_fusion/eval/accuracy_metrics.h"
#include "skeleton_fusion/eval/evaluation_report.h"
#include "skeleton_fusion/eval/latency_search.h"
#include "skeleton_fusion/eval/scored_frame.h"
#include "skeleton_fusion/eval/truth_track.h"

namespace skeleton_fusion::eval {

struct EvaluationOptions {
  std::optional<double> fixed_latency;  // s; empty: estimated (latency_search.h's convention)
  LatencySearchParams latency_search;
  double sensor_sync_window = 1.0 / 60.0;  // s; sensor captures of one instant, for best_sensor
  double truth_max_gap = 0.1;  // s; the truth is not interpolated over longer gaps
  AccuracyOptions accuracy;
  size_t max_estimates_per_stream = 30 * 60 * 60;  // an hour at 30 Hz; older ones are dropped
};

struct EvaluationResult {
  // Sensors, best_sensor, then the others (see declareStream). Every row but best_sensor has
  // its common-joint figures against best_sensor (when there is a sensor), every row but the
  // sensors' its labelling recovery against the sensors' rows, both with sensor_sync_window
  // as the pairing window.
  std::vector<ReportRow> rows;
  double latency = 0.0;         // s, used to score (estimated or fixed)
  bool latency_estimated = false;
  long frames = 0;              // instants scored in the best_sensor row (or the first row)
};

class EvaluationSession {
 public:
  // Throws std::invalid_argument naming a bad option.
  explicit EvaluationSession(const EvaluationOptions& options = EvaluationOptions());

  // Fixes a stream's place among the rows before its first estimate (otherwise: sensors in
  // name order, the others in the order first seen).
  void declareStream(const std::string& stream, bool is_sensor);
  void addTruth(double stamp, const core::Skeleton& truth);
  // `skeleton` null: the stream gave no estimate at that instant (a miss). A sensor stream's
  // rows take part in best_sensor and in the latency estimate.
  void addEstimate(const std::string& stream, bool is_sensor, double stamp,
                   const core::Skeleton* skeleton);

  EvaluationResult result() const;
  long truthSamples() const { return static_cast<long>(truth_.size()); }
  long truthResets() const { return truth_.resets(); }

 private:
  struct Estimate {
    double stamp;
    bool present;
    core::Skeleton skeleton;
  };
  struct Stream {
    std::string name;
    bool is_sensor;
    std::vector<Estimate> estimates;
  };

  Stream& stream(const std::string& name, bool is_sensor);
  double latency(bool* estimated) const;
  // Also each instant's frame as scored, at the instant's stamp, into *scored.
  ReportRow bestSensorRow(double latency, long* frames, std::vector<ScoredFrame>* scored) const;

  EvaluationOptions options_;
  TruthTrack truth_;
  std::vector<Stream> streams_;  // in row order
  bool declared_ = false;        // declareStream() fixed the order
  std::map<std::string, size_t> stream_index_;
};

}  // namespace skeleton_fusion::eval
