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
//
// Rigid alignment (AlignmentOptions::rigid, evaluate --align rigid): when the truth's frame
// was never calibrated to the estimates' world, one rigid transform (rigid_alignment.h, both
// labellings tried) is fitted on one reference row's skeletons against the truth at the same
// instants, and the truth moved by it (and relabelled when mirrored) before anything is scored:
// every row is scored against the same moved truth, so the rows stay comparable. By default the
// fit pools every sensor row's frames: the raw measurements, which every method starts from;
// fitted on a fusion row, the transform would absorb that method's own errors and favour it
// (reference_row names one row instead). Only frames with exactly one skeleton are paired, and
// the truth must have one person. With the latency estimated, fit and latency search alternate: fit at
// latency 0, search the latency against the moved truth, refit at that latency, and so on
// until the latency moves by less than latency_tolerance (or max_rounds fits).
//
// Without any truth sample (a recording without MoCap), result() gives one row per stream
// with only its truth-free figures (truth_free_figures.h) and EvaluationResult::truth false;
// with truth, every row but best_sensor has them too, over all of its stream's frames.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "skeleton_fusion/eval/accuracy_metrics.h"
#include "skeleton_fusion/eval/evaluation_report.h"
#include "skeleton_fusion/eval/identified_skeleton.h"
#include "skeleton_fusion/eval/latency_search.h"
#include "skeleton_fusion/eval/rigid_alignment.h"
#include "skeleton_fusion/eval/scored_frame.h"
#include "skeleton_fusion/eval/tracking_metrics.h"
#include "skeleton_fusion/eval/truth_free_figures.h"
#include "skeleton_fusion/eval/truth_track.h"

namespace skeleton_fusion::eval {

struct AlignmentOptions {
  bool rigid = false;          // false: the truth is in the estimates' frame as it is
  std::string reference_row;   // empty: every sensor row pooled (or the first row without any)
  RigidFitOptions fit;
  int max_rounds = 5;               // fits at most, alternating with the latency search (>= 1)
  double latency_tolerance = 5e-4;  // s; the alternation stops when the latency moves less
};

struct EvaluationOptions {
  std::optional<double> fixed_latency;  // s; empty: estimated (latency_search.h's convention)
  LatencySearchParams latency_search;
  double sensor_sync_window = 1.0 / 60.0;  // s; sensor captures of one instant, for best_sensor
  double truth_max_gap = 0.1;  // s; the truth is not interpolated over longer gaps
  AccuracyOptions accuracy;
  size_t max_estimates_per_stream = 30 * 60 * 60;  // an hour at 30 Hz; older ones are dropped
  // m: a skeleton farther than this (MPJPE over common joints) from a person is not theirs.
  double match_gate = kDefaultMatchGate;
  AlignmentOptions alignment;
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
  // False when no truth sample was added: the rows have only truth-free figures, frames is
  // the most frames of a row and latency 0 (not estimated).
  bool truth = true;
  std::optional<AlignmentReport> alignment;  // with AlignmentOptions::rigid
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

  // Throws std::invalid_argument when the rigid alignment cannot be made (no such reference
  // row, several people in the truth, too few or collinear joint pairs), saying why.
  EvaluationResult result() const;
  // Truth samples with at least one person.
  long truthSamples() const { return truth_samples_; }
  long truthResets() const { return coverage_.resets(); }

 private:
  using Estimate = StreamFrame;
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
  TruthFreeFigures truthFreeOf(const Stream& stream) const;
  // The rows scored against the truth as it is (the whole evaluation without alignment).
  EvaluationResult scoredResult() const;
  EvaluationResult truthFreeResult() const;
  EvaluationResult alignedResult() const;
  // The rows the alignment is fitted on: the one named, or every sensor row.
  std::vector<const Stream*> alignmentReference() const;
  // The reference's frames paired with the truth `latency` before them.
  std::vector<SkeletonPair> alignmentPairs(const Stream& reference, double latency) const;
  // A copy whose truth is moved by `alignment` (and which does not align again).
  EvaluationSession alignedCopy(const SkeletonAlignment& alignment) const;

  EvaluationOptions options_;
  std::map<int, TruthTrack> truth_;  // per person
  TruthTrack coverage_;              // every truth sample, people or none (empty skeletons)
  long truth_samples_ = 0;
  std::vector<Stream> streams_;  // in row order
  bool declared_ = false;        // declareStream() fixed the order
  std::map<std::string, size_t> stream_index_;
};

}  // namespace skeleton_fusion::eval
