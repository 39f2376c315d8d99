// One evaluation: ground truth and any number of estimate streams (each sensor's raw skeleton,
// each fusion method) in, one report row per stream plus the oracle "best sensor" out. Shared
// by the offline `evaluate` tool and the live evaluation node, so both compute the same rows.
//
// Several people: the truth gives each person present at an instant, by a stable id; a stream
// gives at each of its frames its skeletons, each with its own id (a fusion track's id, a
// sensor's user label). In each frame of a stream the skeletons are matched to the people
// present (tracking_metrics.h: MPJPE over common joints, gated by match_gate, CLEAR MOT's
// matching), and each person is scored on its matched skeleton, or as a miss. A skeleton
// matched to nobody changes no accuracy figure; it is a false positive of the tracking figures.
// The oracle best_sensor takes, per instant and person, the sensor skeleton nearest that person
// among those matched to them. The truth covers an instant when it has samples (with or
// without people) around it no more than truth_max_gap apart; instants it does not cover are
// not scored. With one person and one skeleton per frame within the gate, this is exactly
// the single-person evaluation.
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
#include "skeleton_fusion/eval/tracking_metrics.h"
#include "skeleton_fusion/eval/truth_track.h"

namespace skeleton_fusion::eval {

struct EvaluationOptions {
  std::optional<double> fixed_latency;  // s; empty: estimated (latency_search.h's convention)
  LatencySearchParams latency_search;
  double sensor_sync_window = 1.0 / 60.0;  // s; sensor captures of one instant, for best_sensor
  double truth_max_gap = 0.1;  // s; the truth is not interpolated over longer gaps
  AccuracyOptions accuracy;
  size_t max_estimates_per_stream = 30 * 60 * 60;  // an hour at 30 Hz; older ones are dropped
  // m: a skeleton farther than this (MPJPE over common joints) from a person is not theirs.
  double match_gate = kDefaultMatchGate;
};

// A skeleton with its id: a ground-truth person's, a fusion track's or a sensor's user label.
struct IdentifiedSkeleton {
  int id = 0;
  core::Skeleton skeleton;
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
  // The people present at `stamp` (none: nobody is); ids distinct (a repeated id: the first).
  // A stamp before the newest truth sample (a bag looping) clears the truth of every person.
  void addTruth(double stamp, const std::vector<IdentifiedSkeleton>& people);
  // One person, id 1.
  void addTruth(double stamp, const core::Skeleton& truth);
  // The stream's skeletons at `stamp`; none: no estimate (every person present is missed). A
  // sensor stream's rows take part in best_sensor and in the latency estimate.
  void addEstimates(const std::string& stream, bool is_sensor, double stamp,
                    const std::vector<IdentifiedSkeleton>& skeletons);
  // One skeleton (id 0), or none when `skeleton` is null.
  void addEstimate(const std::string& stream, bool is_sensor, double stamp,
                   const core::Skeleton* skeleton);

  EvaluationResult result() const;
  // Truth samples with at least one person.
  long truthSamples() const { return truth_samples_; }
  long truthResets() const { return coverage_.resets(); }

 private:
  struct Estimate {
    double stamp;
    std::vector<IdentifiedSkeleton> skeletons;
  };
  struct Stream {
    std::string name;
    bool is_sensor;
    std::vector<Estimate> estimates;
  };
  // The people present at a stamp, in id order, with their truth there.
  struct PresentPeople {
    std::vector<int> ids;
    std::vector<core::Skeleton> truths;
  };
  // A row's scoring, per person (by id): accumulators and frames as scored.
  struct PersonScore {
    AccuracyAccumulator accuracy;
    std::vector<ScoredFrame> frames;
  };
  struct StreamScore {
    std::map<int, PersonScore> people;
    std::optional<TrackingAccumulator> tracking;
    // Per estimate (sensor streams): per person present, the index of its skeleton or -1;
    // empty for an estimate the truth does not cover.
    std::vector<std::map<int, int>> matched;
  };

  Stream& stream(const std::string& name, bool is_sensor);
  // nullopt when the truth does not cover `stamp`.
  std::optional<PresentPeople> presentAt(double stamp) const;
  double latency(bool* estimated) const;
  StreamScore scoreStream(const Stream& stream, double latency) const;
  // Also each instant's frames as scored, per person at the instant's stamp, into *scored.
  StreamScore bestSensorScore(double latency, const std::vector<const StreamScore*>& sensors,
                              long* frames) const;
  PersonScore& personScore(StreamScore* score, int person) const;
  ReportRow row(const std::string& name, const StreamScore& score) const;

  EvaluationOptions options_;
  std::map<int, TruthTrack> truth_;  // per person
  TruthTrack coverage_;              // every truth sample, people or none (empty skeletons)
  long truth_samples_ = 0;
  std::vector<Stream> streams_;  // in row order
  bool declared_ = false;        // declareStream() fixed the order
  std::map<std::string, size_t> stream_index_;
};

}  // namespace skeleton_fusion::eval
