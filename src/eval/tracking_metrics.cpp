#include "skeleton_fusion/eval/tracking_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "skeleton_fusion/core/assignment.h"

namespace skeleton_fusion::eval {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ratio(double numerator, long denominator) {
  return denominator > 0 ? numerator / static_cast<double>(denominator) : kNaN;
}
}  // namespace

TrackingAccumulator::TrackingAccumulator(double gate) : gate_(gate) {
  if (!(gate > 0.0) || !std::isfinite(gate)) {
    throw std::invalid_argument("match gate " + std::to_string(gate) +
                                " m must be positive and finite");
  }
}

std::vector<int> TrackingAccumulator::addFrame(const std::vector<int>& people,
                                               const std::vector<int>& tracks,
                                               const Eigen::MatrixXd& cost) {
  if (cost.rows() != static_cast<Eigen::Index>(people.size()) ||
      cost.cols() != static_cast<Eigen::Index>(tracks.size())) {
    throw std::invalid_argument("TrackingAccumulator::addFrame: cost is " +
                                std::to_string(cost.rows()) + " x " + std::to_string(cost.cols()) +
                                " for " + std::to_string(people.size()) + " people and " +
                                std::to_string(tracks.size()) + " skeletons");
  }
  const long frame = totals_.frames++;
  const auto within = [this](double c) { return std::isfinite(c) && c <= gate_; };
  std::vector<int> column_of(people.size(), -1);
  std::vector<bool> column_taken(tracks.size(), false);

  // 1. Correspondences of the previous frame that still hold.
  for (size_t row = 0; row < people.size(); ++row) {
    const auto state = people_.find(people[row]);
    if (state == people_.end() || state->second.last_matched_frame != frame - 1) continue;
    for (size_t column = 0; column < tracks.size(); ++column) {
      if (column_taken[column] || tracks[column] != state->second.last_track) continue;
      if (within(cost(row, column))) {
        column_of[row] = static_cast<int>(column);
        column_taken[column] = true;
      }
      break;  // a track's first skeleton of the frame only
    }
  }
  // 2. The others by the gated assignment.
  std::vector<int> free_rows, free_columns;
  for (size_t row = 0; row < people.size(); ++row) {
    if (column_of[row] < 0) free_rows.push_back(static_cast<int>(row));
  }
  for (size_t column = 0; column < tracks.size(); ++column) {
    if (!column_taken[column]) free_columns.push_back(static_cast<int>(column));
  }
  if (!free_rows.empty() && !free_columns.empty()) {
    Eigen::MatrixXd free_cost(free_rows.size(), free_columns.size());
    for (size_t r = 0; r < free_rows.size(); ++r) {
      for (size_t c = 0; c < free_columns.size(); ++c) {
        free_cost(r, c) = cost(free_rows[r], free_columns[c]);
      }
    }
    const core::AssignmentResult assignment = core::solveAssignment(free_cost, gate_);
    for (size_t r = 0; r < free_rows.size(); ++r) {
      const int c = assignment.column_of_row[r];
      if (c < 0) continue;
      column_of[free_rows[r]] = free_columns[c];
      column_taken[free_columns[c]] = true;
    }
  }

  // 3. The frame's counts.
  totals_.truth_count += static_cast<long>(people.size());
  totals_.estimate_count += static_cast<long>(tracks.size());
  for (size_t column = 0; column < tracks.size(); ++column) {
    bool& matched = track_matched_[tracks[column]];
    matched = matched || column_taken[column];
    if (!column_taken[column]) ++totals_.false_positives;
  }
  for (size_t row = 0; row < people.size(); ++row) {
    PersonState& state = people_[people[row]];
    state.figures.person = people[row];
    ++state.figures.present;
    const int column = column_of[row];
    if (column < 0) {
      ++state.figures.missed;
      ++totals_.misses;
      if (state.ever_matched) state.interrupted = true;
    } else {
      const int track = tracks[column];
      ++state.figures.matched;
      ++totals_.matches;
      matched_cost_sum_ += cost(row, column);
      if (state.ever_matched && state.last_track != track) {
        ++state.figures.id_switches;
        ++totals_.id_switches;
      }
      if (state.interrupted) {
        ++state.figures.fragmentations;
        ++totals_.fragmentations;
        state.interrupted = false;
      }
      state.ever_matched = true;
      state.last_track = track;
      state.last_matched_frame = frame;
    }
    for (size_t c = 0; c < tracks.size(); ++c) {
      if (within(cost(row, c))) ++co_occurrences_[{people[row], tracks[c]}];
    }
  }
  return column_of;
}

std::map<int, std::pair<int, long>> TrackingAccumulator::identities() const {
  std::vector<int> people, tracks;
  for (const auto& entry : people_) people.push_back(entry.first);
  for (const auto& entry : track_matched_) tracks.push_back(entry.first);
  std::map<int, std::pair<int, long>> result;
  if (people.empty() || tracks.empty()) return result;
  long most = 0;
  for (const auto& entry : co_occurrences_) most = std::max(most, entry.second);
  // Maximising the co-occurrences as a least-cost assignment: a pair costs (most + 1) - count
  // and leaving a person and a track both unassigned costs most + 1 (the gate), so the total
  // is (most + 1) (people + tracks) / 2 - IDTP.
  const double top = static_cast<double>(most + 1);
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(people.size(), tracks.size(), top);
  for (size_t p = 0; p < people.size(); ++p) {
    for (size_t t = 0; t < tracks.size(); ++t) {
      const auto found = co_occurrences_.find({people[p], tracks[t]});
      if (found != co_occurrences_.end()) cost(p, t) = top - static_cast<double>(found->second);
    }
  }
  const core::AssignmentResult assignment = core::solveAssignment(cost, top);
  for (size_t p = 0; p < people.size(); ++p) {
    const int t = assignment.column_of_row[p];
    if (t < 0) continue;
    const auto found = co_occurrences_.find({people[p], tracks[t]});
    if (found != co_occurrences_.end()) result[people[p]] = {tracks[t], found->second};
  }
  return result;
}

TrackingFigures TrackingAccumulator::figures() const {
  TrackingFigures figures = totals_;
  figures.tracks = static_cast<long>(track_matched_.size());
  figures.false_tracks = static_cast<long>(std::count_if(
      track_matched_.begin(), track_matched_.end(), [](const auto& entry) { return !entry.second; }));
  for (const auto& entry : identities()) figures.id_true_positives += entry.second.second;
  const double errors =
      static_cast<double>(figures.misses + figures.false_positives + figures.id_switches);
  figures.mota = figures.truth_count > 0 ? 1.0 - ratio(errors, figures.truth_count) : kNaN;
  figures.motp = ratio(matched_cost_sum_, figures.matches);
  const double idtp = static_cast<double>(figures.id_true_positives);
  figures.idf1 = ratio(2.0 * idtp, figures.truth_count + figures.estimate_count);
  figures.idp = ratio(idtp, figures.estimate_count);
  figures.idr = ratio(idtp, figures.truth_count);
  return figures;
}

std::vector<PersonTracking> TrackingAccumulator::people() const {
  const std::map<int, std::pair<int, long>> assigned = identities();
  std::vector<PersonTracking> result;
  for (const auto& [person, state] : people_) {
    PersonTracking figures = state.figures;
    const auto identity = assigned.find(person);
    if (identity != assigned.end()) {
      figures.identity = identity->second.first;
      figures.identity_frames = identity->second.second;
    }
    result.push_back(figures);
  }
  return result;
}

}  // namespace skeleton_fusion::eval
