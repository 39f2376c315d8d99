#include "skeleton_fusion/eval/evaluation_session.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "skeleton_fusion/core/assignment.h"
#include "skeleton_fusion/eval/best_sensor.h"
#include "skeleton_fusion/eval/scored_frame.h"

namespace skeleton_fusion::eval {

namespace {
// cost(person, skeleton): MPJPE over the joints valid in both (NaN: none).
Eigen::MatrixXd matchingCost(const std::vector<core::Skeleton>& truths,
                             const std::vector<const core::Skeleton*>& skeletons) {
  Eigen::MatrixXd cost(truths.size(), skeletons.size());
  for (size_t person = 0; person < truths.size(); ++person) {
    for (size_t skeleton = 0; skeleton < skeletons.size(); ++skeleton) {
      cost(person, skeleton) = core::meanJointDistance(*skeletons[skeleton], truths[person]);
    }
  }
  return cost;
}

std::vector<const core::Skeleton*> skeletonsOf(const std::vector<IdentifiedSkeleton>& identified) {
  std::vector<const core::Skeleton*> skeletons;
  for (const IdentifiedSkeleton& one : identified) skeletons.push_back(&one.skeleton);
  return skeletons;
}
}  // namespace

EvaluationSession::EvaluationSession(const EvaluationOptions& options)
    : options_(options), coverage_(options.truth_max_gap) {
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
  TrackingAccumulator gate_check(options.match_gate);  // throws for a bad gate
}

void EvaluationSession::addTruth(double stamp, const std::vector<IdentifiedSkeleton>& people) {
  const TruthAppend appended = coverage_.append(stamp, core::Skeleton());
  if (appended == TruthAppend::kIgnored) return;
  if (appended == TruthAppend::kReset) truth_.clear();
  std::vector<int> added;
  for (const IdentifiedSkeleton& person : people) {
    if (std::find(added.begin(), added.end(), person.id) != added.end()) continue;
    added.push_back(person.id);
    truth_.try_emplace(person.id, options_.truth_max_gap).first->second.append(stamp,
                                                                              person.skeleton);
  }
  if (!added.empty()) ++truth_samples_;
}

void EvaluationSession::addTruth(double stamp, const core::Skeleton& truth) {
  addTruth(stamp, std::vector<IdentifiedSkeleton>{{1, truth}});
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

void EvaluationSession::addEstimates(const std::string& name, bool is_sensor, double stamp,
                                     const std::vector<IdentifiedSkeleton>& skeletons) {
  if (!std::isfinite(stamp)) return;
  std::vector<Estimate>& estimates = stream(name, is_sensor).estimates;
  if (estimates.size() >= options_.max_estimates_per_stream) {
    estimates.erase(estimates.begin(), estimates.begin() + estimates.size() / 10);
  }
  estimates.push_back({stamp, skeletons});
}

void EvaluationSession::addEstimate(const std::string& name, bool is_sensor, double stamp,
                                    const core::Skeleton* skeleton) {
  std::vector<IdentifiedSkeleton> skeletons;
  if (skeleton) skeletons.push_back({0, *skeleton});
  addEstimates(name, is_sensor, stamp, skeletons);
}

std::optional<EvaluationSession::PresentPeople> EvaluationSession::presentAt(double stamp) const {
  if (!coverage_.at(stamp)) return std::nullopt;
  PresentPeople present;
  for (const auto& [id, track] : truth_) {
    std::optional<core::Skeleton> truth = track.at(stamp);
    if (!truth) continue;
    present.ids.push_back(id);
    present.truths.push_back(std::move(*truth));
  }
  return present;
}

double EvaluationSession::latency(bool* estimated) const {
  *estimated = false;
  if (options_.fixed_latency) return *options_.fixed_latency;
  if (truth_.empty()) return 0.0;
  bool any_sensor = false;
  for (const Stream& stream : streams_) any_sensor = any_sensor || stream.is_sensor;
  // Per person the estimates that are theirs: with one person every skeleton; with several,
  // the skeletons matched to them at latency 0 (the search's range is well within the gate).
  std::map<int, std::vector<StampedSkeleton>> pooled;
  for (const Stream& stream : streams_) {
    if (any_sensor && !stream.is_sensor) continue;
    for (const Estimate& estimate : stream.estimates) {
      if (estimate.skeletons.empty()) continue;
      if (truth_.size() == 1) {
        for (const IdentifiedSkeleton& one : estimate.skeletons) {
          pooled[truth_.begin()->first].push_back({estimate.stamp, one.skeleton});
        }
        continue;
      }
      const std::optional<PresentPeople> present = presentAt(estimate.stamp);
      if (!present || present->ids.empty()) continue;
      const core::AssignmentResult assignment = core::solveAssignment(
          matchingCost(present->truths, skeletonsOf(estimate.skeletons)), options_.match_gate);
      for (size_t person = 0; person < present->ids.size(); ++person) {
        const int column = assignment.column_of_row[person];
        if (column >= 0) {
          pooled[present->ids[person]].push_back({estimate.stamp, estimate.skeletons[column].skeleton});
        }
      }
    }
  }
  // The people's latencies, weighted by their matched frames.
  double weighted = 0.0;
  long weight = 0;
  for (const auto& [person, estimates] : pooled) {
    if (estimates.empty()) continue;
    const std::optional<LatencyEstimate> found =
        estimateLatency(estimates, truth_.at(person), options_.latency_search);
    if (!found) continue;
    if (pooled.size() == 1) {
      *estimated = true;
      return found->latency;
    }
    weighted += found->latency * static_cast<double>(found->matched_frames);
    weight += found->matched_frames;
  }
  if (weight == 0) return 0.0;
  *estimated = true;
  return weighted / static_cast<double>(weight);
}

EvaluationSession::PersonScore& EvaluationSession::personScore(StreamScore* score,
                                                               int person) const {
  return score->people.try_emplace(person, PersonScore{AccuracyAccumulator(options_.accuracy), {}})
      .first->second;
}

EvaluationSession::StreamScore EvaluationSession::scoreStream(const Stream& stream,
                                                              double latency) const {
  StreamScore score;
  score.tracking.emplace(options_.match_gate);
  const double margin = options_.accuracy.swap_margin;
  for (const Estimate& estimate : stream.estimates) {
    const std::optional<PresentPeople> present = presentAt(estimate.stamp - latency);
    if (!present) {
      score.matched.emplace_back();
      continue;
    }
    std::vector<int> tracks;
    for (const IdentifiedSkeleton& one : estimate.skeletons) tracks.push_back(one.id);
    const std::vector<int> column_of = score.tracking->addFrame(
        present->ids, tracks, matchingCost(present->truths, skeletonsOf(estimate.skeletons)));
    std::map<int, int> matched;
    for (size_t person = 0; person < present->ids.size(); ++person) {
      PersonScore& scored = personScore(&score, present->ids[person]);
      const core::Skeleton& truth = present->truths[person];
      const int column = column_of[person];
      if (column >= 0) {
        const core::Skeleton& skeleton = estimate.skeletons[column].skeleton;
        scored.accuracy.add(estimate.stamp, skeleton, truth);
        scored.frames.push_back(scoreFrame(estimate.stamp, &skeleton, truth, margin));
      } else {
        scored.accuracy.addMissing(estimate.stamp, truth);
        scored.frames.push_back(scoreFrame(estimate.stamp, nullptr, truth, margin));
      }
      matched[present->ids[person]] = column;
    }
    score.matched.push_back(std::move(matched));
  }
  return score;
}

EvaluationSession::StreamScore EvaluationSession::bestSensorScore(
    double latency, const std::vector<const StreamScore*>& sensors, long* frames) const {
  // Every sensor capture, by stamp; an instant is the captures within the sync window of its
  // first.
  struct Capture {
    double stamp;
    const Estimate* estimate;
    const std::map<int, int>* matched;  // its skeleton per person, as its sensor's row matched it
  };
  std::vector<Capture> captures;
  size_t sensor = 0;
  for (const Stream& stream : streams_) {
    if (!stream.is_sensor) continue;
    const StreamScore& score = *sensors[sensor++];
    for (size_t e = 0; e < stream.estimates.size(); ++e) {
      captures.push_back({stream.estimates[e].stamp, &stream.estimates[e], &score.matched[e]});
    }
  }
  std::sort(captures.begin(), captures.end(),
            [](const Capture& a, const Capture& b) { return a.stamp < b.stamp; });
  StreamScore score;
  const double margin = options_.accuracy.swap_margin;
  *frames = 0;
  for (size_t first = 0; first < captures.size();) {
    size_t end = first;
    while (end < captures.size() &&
           captures[end].stamp - captures[first].stamp <= options_.sensor_sync_window) {
      ++end;
    }
    const double stamp = captures[first].stamp;
    const std::optional<PresentPeople> present = presentAt(stamp - latency);
    if (present) {
      // A capture the truth does not cover at its own stamp is matched against the instant's.
      std::vector<std::map<int, int>> fallback(end - first);
      for (size_t c = first; c < end; ++c) {
        const Estimate& estimate = *captures[c].estimate;
        if (!captures[c].matched->empty() || estimate.skeletons.empty() || present->ids.empty()) {
          continue;
        }
        const core::AssignmentResult assignment = core::solveAssignment(
            matchingCost(present->truths, skeletonsOf(estimate.skeletons)), options_.match_gate);
        for (size_t person = 0; person < present->ids.size(); ++person) {
          fallback[c - first][present->ids[person]] = assignment.column_of_row[person];
        }
      }
      for (size_t person = 0; person < present->ids.size(); ++person) {
        const int id = present->ids[person];
        const core::Skeleton& truth = present->truths[person];
        std::vector<std::optional<core::Skeleton>> candidates;
        std::vector<const core::Skeleton*> sources;
        std::vector<double> source_stamps;
        for (size_t c = first; c < end; ++c) {
          const std::map<int, int>& matched =
              captures[c].matched->empty() ? fallback[c - first] : *captures[c].matched;
          const auto found = matched.find(id);
          if (found == matched.end() || found->second < 0) continue;
          candidates.push_back(captures[c].estimate->skeletons[found->second].skeleton);
          sources.push_back(&captures[c].estimate->skeletons[found->second].skeleton);
          source_stamps.push_back(captures[c].stamp);
        }
        const std::optional<BestSensorChoice> best =
            candidates.empty() ? std::nullopt : bestSensor(candidates, truth);
        PersonScore& scored = personScore(&score, id);
        if (best) {
          // Scored against the truth at its own stamp, as its sensor's row scores it.
          const core::Skeleton& chosen = *sources[best->sensor];
          const double chosen_stamp = source_stamps[best->sensor];
          const std::optional<core::Skeleton> own_truth = truth_.at(id).at(chosen_stamp - latency);
          const core::Skeleton& reference = own_truth ? *own_truth : truth;
          scored.accuracy.add(chosen_stamp, chosen, reference);
          // At the instant's stamp, as the fusion stamps a group by its earliest frame.
          scored.frames.push_back(scoreFrame(stamp, &chosen, reference, margin));
        } else {
          scored.accuracy.addMissing(stamp, truth);
          scored.frames.push_back(scoreFrame(stamp, nullptr, truth, margin));
        }
      }
      ++*frames;
    }
    first = end;
  }
  return score;
}

ReportRow EvaluationSession::row(const std::string& name, const StreamScore& score) const {
  ReportRow row;
  row.name = name;
  std::vector<AccuracyAccumulator> parts;
  for (const auto& entry : score.people) parts.push_back(entry.second.accuracy);
  row.summary = pooledSummary(parts);
  if (score.tracking) row.tracking = score.tracking->figures();
  if (truth_.size() > 1) {
    std::vector<PersonTracking> tracking;
    if (score.tracking) tracking = score.tracking->people();
    for (const auto& entry : truth_) {
      PersonReport person;
      person.person = entry.first;
      const auto scored = score.people.find(entry.first);
      person.summary = scored != score.people.end() ? scored->second.accuracy.summary()
                                                    : pooledSummary({});
      for (const PersonTracking& figures : tracking) {
        if (figures.person == entry.first) person.tracking = figures;
      }
      row.people.push_back(std::move(person));
    }
  }
  return row;
}

EvaluationResult EvaluationSession::result() const {
  if (coverage_.empty()) return truthFreeResult();
  if (options_.alignment.rigid) return alignedResult();
  return scoredResult();
}

TruthFreeFigures EvaluationSession::truthFreeOf(const Stream& stream) const {
  std::vector<std::vector<StreamFrame>> sorted_sensors;  // only when out of order
  std::vector<NamedStream> sensors;
  if (!stream.is_sensor) {
    for (const Stream& other : streams_) {
      if (!other.is_sensor) continue;
      const auto earlier = [](const StreamFrame& a, const StreamFrame& b) { return a.stamp < b.stamp; };
      if (std::is_sorted(other.estimates.begin(), other.estimates.end(), earlier)) {
        sensors.push_back({other.name, &other.estimates});
        continue;
      }
      sorted_sensors.reserve(streams_.size());  // no reallocation: the pointers stay valid
      sorted_sensors.push_back(other.estimates);
      std::stable_sort(sorted_sensors.back().begin(), sorted_sensors.back().end(), earlier);
      sensors.push_back({other.name, &sorted_sensors.back()});
    }
  }
  return truthFreeFigures(stream.estimates, sensors, options_.sensor_sync_window,
                          options_.accuracy.max_jitter_gap);
}

EvaluationResult EvaluationSession::truthFreeResult() const {
  EvaluationResult result;
  result.truth = false;
  for (const Stream& stream : streams_) {
    ReportRow row;
    row.name = stream.name;
    row.summary = pooledSummary({});
    row.truth_free = truthFreeOf(stream);
    result.frames = std::max(result.frames, row.truth_free->frames);
    result.rows.push_back(std::move(row));
  }
  return result;
}

std::vector<const EvaluationSession::Stream*> EvaluationSession::alignmentReference() const {
  const std::string& wanted = options_.alignment.reference_row;
  std::string names;
  std::vector<const Stream*> sensors;
  for (const Stream& stream : streams_) {
    if (!wanted.empty() && stream.name == wanted) return {&stream};
    names += (names.empty() ? "" : ", ") + stream.name;
    if (stream.is_sensor) sensors.push_back(&stream);
  }
  if (!wanted.empty()) {
    throw std::invalid_argument("rigid alignment: no row " + wanted + " to fit on (the rows: " +
                                (names.empty() ? std::string("none") : names) + ")");
  }
  if (!sensors.empty()) return sensors;
  if (streams_.empty()) throw std::invalid_argument("rigid alignment: no estimates to fit on");
  return {&streams_.front()};
}

std::vector<SkeletonPair> EvaluationSession::alignmentPairs(const Stream& reference,
                                                            double latency) const {
  const TruthTrack& truth = truth_.begin()->second;
  std::vector<SkeletonPair> pairs;
  for (const Estimate& estimate : reference.estimates) {
    if (estimate.skeletons.size() != 1) continue;
    std::optional<core::Skeleton> shown = truth.at(estimate.stamp - latency);
    if (!shown) continue;
    pairs.push_back({std::move(*shown), estimate.skeletons.front().skeleton});
  }
  return pairs;
}

EvaluationSession EvaluationSession::alignedCopy(const SkeletonAlignment& alignment) const {
  EvaluationSession aligned = *this;
  aligned.options_.alignment.rigid = false;
  for (auto& entry : aligned.truth_) {
    entry.second.transformSamples(
        [&alignment](const core::Skeleton& truth) { return alignedTruth(truth, alignment); });
  }
  return aligned;
}

EvaluationResult EvaluationSession::alignedResult() const {
  const AlignmentOptions& options = options_.alignment;
  if (truth_.size() != 1) {
    std::string ids;
    for (const auto& entry : truth_) ids += (ids.empty() ? "" : ", ") + std::to_string(entry.first);
    throw std::invalid_argument("rigid alignment needs one person in the truth; it has " +
                                std::to_string(truth_.size()) + " (ids " + ids + ")");
  }
  if (options.max_rounds < 1) {
    throw std::invalid_argument("rigid alignment: max_rounds " +
                                std::to_string(options.max_rounds) + " must be at least 1");
  }
  const std::vector<const Stream*> reference = alignmentReference();
  AlignmentReport report;
  for (const Stream* stream : reference) {
    report.reference_row += (report.reference_row.empty() ? "" : "+") + stream->name;
  }
  double latency = options_.fixed_latency.value_or(0.0);
  bool estimated = false;
  for (;;) {
    std::vector<SkeletonPair> pairs;
    for (const Stream* stream : reference) {
      const std::vector<SkeletonPair> more = alignmentPairs(*stream, latency);
      pairs.insert(pairs.end(), more.begin(), more.end());
    }
    try {
      report.alignment = alignSkeletons(pairs, options.fit);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("rigid alignment on " + report.reference_row + " (" +
                                  std::to_string(pairs.size()) + " frames paired with the truth): " +
                                  error.what());
    }
    report.frames = static_cast<long>(pairs.size());
    ++report.rounds;
    if (options_.fixed_latency || report.rounds >= options.max_rounds) break;
    bool found = false;
    const double next = alignedCopy(report.alignment).latency(&found);
    if (!found) break;
    estimated = true;
    const bool converged = std::abs(next - latency) < options.latency_tolerance;
    latency = next;
    if (converged) break;
  }
  EvaluationSession aligned = alignedCopy(report.alignment);
  aligned.options_.fixed_latency = latency;
  EvaluationResult result = aligned.scoredResult();
  result.latency_estimated = estimated;
  result.alignment = std::move(report);
  return result;
}

EvaluationResult EvaluationSession::scoredResult() const {
  EvaluationResult result;
  result.latency = latency(&result.latency_estimated);
  // Each row's scoring, in row order: sensors, best_sensor, the others.
  std::vector<StreamScore> scores;
  std::vector<std::string> names;
  for (const Stream& stream : streams_) {
    if (!stream.is_sensor) continue;
    scores.push_back(scoreStream(stream, result.latency));
    names.push_back(stream.name);
  }
  const size_t sensor_count = scores.size();
  std::optional<size_t> reference;
  if (sensor_count > 0) {
    std::vector<const StreamScore*> sensors;
    for (const StreamScore& score : scores) sensors.push_back(&score);
    StreamScore best = bestSensorScore(result.latency, sensors, &result.frames);
    scores.push_back(std::move(best));
    names.push_back("best_sensor");
    reference = scores.size() - 1;
  }
  for (const Stream& stream : streams_) {
    if (stream.is_sensor) continue;
    scores.push_back(scoreStream(stream, result.latency));
    names.push_back(stream.name);
  }
  for (size_t index = 0; index < scores.size(); ++index) {
    result.rows.push_back(row(names[index], scores[index]));
  }
  if (sensor_count == 0 && !result.rows.empty()) {
    const ReportRow& first = result.rows.front();
    result.frames = first.tracking ? first.tracking->frames : first.summary.frames;
  }

  // Per person, the row's frames as scored (empty when it has none).
  const auto framesOf = [](const StreamScore& score, int person) {
    const auto found = score.people.find(person);
    return found != score.people.end() ? found->second.frames : std::vector<ScoredFrame>();
  };
  std::vector<int> people;
  for (const auto& entry : truth_) people.push_back(entry.first);
  const double window = options_.sensor_sync_window;
  for (size_t index = 0; index < result.rows.size(); ++index) {
    ReportRow& row = result.rows[index];
    if (reference && index != *reference) {
      std::vector<std::pair<std::vector<ScoredFrame>, std::vector<ScoredFrame>>> pairs;
      for (const int person : people) {
        pairs.emplace_back(framesOf(scores[index], person), framesOf(scores[*reference], person));
      }
      row.common = commonJoints(pairs, names[*reference], window);
      for (size_t p = 0; p < row.people.size(); ++p) {
        row.people[p].common = commonJoints({pairs[p]}, names[*reference], window);
      }
    }
    if (index >= sensor_count) {
      std::vector<LabellingRecovery> recoveries;
      for (const int person : people) {
        std::vector<std::vector<ScoredFrame>> sensors;
        for (size_t s = 0; s < sensor_count; ++s) sensors.push_back(framesOf(scores[s], person));
        recoveries.push_back(labellingRecovery(framesOf(scores[index], person), sensors, window));
      }
      row.labelling = pooledRecovery(recoveries);
      for (size_t p = 0; p < row.people.size(); ++p) row.people[p].labelling = recoveries[p];
    }
  }
  for (ReportRow& row : result.rows) {
    const auto found = stream_index_.find(row.name);
    if (found != stream_index_.end()) row.truth_free = truthFreeOf(streams_[found->second]);
  }
  return result;
}

}  // namespace skeleton_fusion::eval
