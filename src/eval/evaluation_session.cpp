#include "skeleton_fusion/eval/evaluation_session.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "skeleton_fusion/eval/best_sensor.h"
#include "skeleton_fusion/eval/scored_frame.h"

namespace skeleton_fusion::eval {

EvaluationSession::EvaluationSession(const EvaluationOptions& options)
    : options_(options), truth_(options.truth_max_gap) {
  const std::string error = options.latency_search.validationError();
  if (!error.empty()) throw std::invalid_argument("latency search: " + error);
  if (options.fixed_latency && !std::isfinite(*options.fixed_latency)) {
    throw std::invalid_argument("fixed latency " + std::to_string(*options.fixed_latency) +
                                " s must be finite");
  }
  if (!(options.sensor_sync_window > 0.0)) {
    throw std::invalid_argument("sensor_sync_window " + std::to_string(options.sensor_sync_window) +
                                " s must be positive");
  }
  if (options.max_estimates_per_stream < 1) {
    throw std::invalid_argument("max_estimates_per_stream must be at least 1");
  }
  AccuracyAccumulator check(options.accuracy);  // throws for bad accuracy options
}

void EvaluationSession::addTruth(double stamp, const core::Skeleton& truth) {
  truth_.append(stamp, truth);
}

EvaluationSession::Stream& EvaluationSession::stream(const std::string& name, bool is_sensor) {
  auto found = stream_index_.find(name);
  if (found != stream_index_.end()) return streams_[found->second];
  // Undeclared sensors go in name order among the sensors; anything else at the end.
  size_t position = streams_.size();
  if (is_sensor && !declared_) {
    position = 0;
    while (position < streams_.size() && streams_[position].is_sensor &&
           streams_[position].name < name) {
      ++position;
    }
  }
  streams_.insert(streams_.begin() + position, Stream{name, is_sensor, {}});
  stream_index_.clear();
  for (size_t s = 0; s < streams_.size(); ++s) stream_index_[streams_[s].name] = s;
  return streams_[position];
}

void EvaluationSession::declareStream(const std::string& name, bool is_sensor) {
  declared_ = true;
  stream(name, is_sensor);
}

void EvaluationSession::addEstimate(const std::string& name, bool is_sensor, double stamp,
                                    const core::Skeleton* skeleton) {
  if (!std::isfinite(stamp)) return;
  std::vector<Estimate>& estimates = stream(name, is_sensor).estimates;
  if (estimates.size() >= options_.max_estimates_per_stream) {
    estimates.erase(estimates.begin(), estimates.begin() + estimates.size() / 10);
  }
  estimates.push_back({stamp, skeleton != nullptr, skeleton ? *skeleton : core::Skeleton()});
}

double EvaluationSession::latency(bool* estimated) const {
  *estimated = false;
  if (options_.fixed_latency) return *options_.fixed_latency;
  if (truth_.empty()) return 0.0;
  bool any_sensor = false;
  for (const Stream& stream : streams_) any_sensor = any_sensor || stream.is_sensor;
  std::vector<StampedSkeleton> pooled;
  for (const Stream& stream : streams_) {
    if (any_sensor && !stream.is_sensor) continue;
    for (const Estimate& estimate : stream.estimates) {
      if (estimate.present) pooled.push_back({estimate.stamp, estimate.skeleton});
    }
  }
  if (pooled.empty()) return 0.0;
  const std::optional<LatencyEstimate> found =
      estimateLatency(pooled, truth_, options_.latency_search);
  if (!found) return 0.0;
  *estimated = true;
  return found->latency;
}

ReportRow EvaluationSession::bestSensorRow(double latency, long* frames,
                                           std::vector<ScoredFrame>* scored) const {
  // Every sensor capture, by stamp; an instant is the captures within the sync window of its
  // first.
  struct Capture {
    double stamp;
    const Estimate* estimate;
  };
  std::vector<Capture> captures;
  for (const Stream& stream : streams_) {
    if (!stream.is_sensor) continue;
    for (const Estimate& estimate : stream.estimates) captures.push_back({estimate.stamp, &estimate});
  }
  std::sort(captures.begin(), captures.end(),
            [](const Capture& a, const Capture& b) { return a.stamp < b.stamp; });
  AccuracyAccumulator accumulator(options_.accuracy);
  *frames = 0;
  for (size_t first = 0; first < captures.size();) {
    size_t end = first;
    while (end < captures.size() &&
           captures[end].stamp - captures[first].stamp <= options_.sensor_sync_window) {
      ++end;
    }
    const double stamp = captures[first].stamp;
    const std::optional<core::Skeleton> truth = truth_.at(stamp - latency);
    if (truth) {
      std::vector<std::optional<core::Skeleton>> candidates;
      std::vector<const Estimate*> sources;
      for (size_t c = first; c < end; ++c) {
        if (!captures[c].estimate->present) continue;
        candidates.push_back(captures[c].estimate->skeleton);
        sources.push_back(captures[c].estimate);
      }
      const std::optional<BestSensorChoice> best =
          candidates.empty() ? std::nullopt : bestSensor(candidates, *truth);
      if (best) {
        // Scored against the truth at its own stamp, as its sensor's row scores it.
        const Estimate& chosen = *sources[best->sensor];
        const std::optional<core::Skeleton> own_truth = truth_.at(chosen.stamp - latency);
        accumulator.add(chosen.stamp, chosen.skeleton, own_truth ? *own_truth : *truth);
        // At the instant's stamp, as the fusion stamps a group by its earliest frame.
        scored->push_back(scoreFrame(stamp, &chosen.skeleton, own_truth ? *own_truth : *truth,
                                     options_.accuracy.swap_margin));
      } else {
        accumulator.addMissing(stamp, *truth);
        scored->push_back(scoreFrame(stamp, nullptr, *truth, options_.accuracy.swap_margin));
      }
      ++*frames;
    }
    first = end;
  }
  return {"best_sensor", accumulator.summary()};
}

EvaluationResult EvaluationSession::result() const {
  EvaluationResult result;
  result.latency = latency(&result.latency_estimated);
  bool any_sensor = false;
  for (const Stream& stream : streams_) any_sensor = any_sensor || stream.is_sensor;
  const double margin = options_.accuracy.swap_margin;
  // Each row's frames as scored, in row order, for the comparisons between rows.
  std::vector<std::vector<ScoredFrame>> scored;
  auto score = [&](const Stream& stream) {
    AccuracyAccumulator accumulator(options_.accuracy);
    std::vector<ScoredFrame> frames;
    for (const Estimate& estimate : stream.estimates) {
      const std::optional<core::Skeleton> truth = truth_.at(estimate.stamp - result.latency);
      if (!truth) continue;
      if (estimate.present) {
        accumulator.add(estimate.stamp, estimate.skeleton, *truth);
      } else {
        accumulator.addMissing(estimate.stamp, *truth);
      }
      frames.push_back(scoreFrame(estimate.stamp, estimate.present ? &estimate.skeleton : nullptr,
                                  *truth, margin));
    }
    scored.push_back(std::move(frames));
    return ReportRow{stream.name, accumulator.summary(), std::nullopt, std::nullopt};
  };
  for (const Stream& stream : streams_) {
    if (stream.is_sensor) result.rows.push_back(score(stream));
  }
  const std::vector<std::vector<ScoredFrame>> sensors = scored;
  std::optional<size_t> reference;
  if (any_sensor) {
    std::vector<ScoredFrame> frames;
    result.rows.push_back(bestSensorRow(result.latency, &result.frames, &frames));
    scored.push_back(std::move(frames));
    reference = result.rows.size() - 1;
  }
  for (const Stream& stream : streams_) {
    if (!stream.is_sensor) result.rows.push_back(score(stream));
  }
  if (!any_sensor && !result.rows.empty()) result.frames = result.rows.front().summary.frames;

  const double window = options_.sensor_sync_window;
  for (size_t row = 0; row < result.rows.size(); ++row) {
    if (reference && row != *reference) {
      result.rows[row].common =
          commonJoints(scored[row], scored[*reference], result.rows[*reference].name, window);
    }
    if (row >= sensors.size()) result.rows[row].labelling = labellingRecovery(scored[row], sensors, window);
  }
  return result;
}

}  // namespace skeleton_fusion::eval
