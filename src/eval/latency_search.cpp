#include "skeleton_fusion/eval/latency_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace skeleton_fusion::eval {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr long kMaxGridPoints = 1000000;  // beyond, the range and step are surely a mistake

// The mean joint error at one latency over the selected estimates; +infinity when fewer than
// min_matched_frames frames match.
LatencyEstimate scoreLatency(const std::vector<const StampedSkeleton*>& selected,
                             const TruthTrack& truth, double latency, long min_matched_frames) {
  double distance_sum = 0.0;
  long joints = 0;
  long frames = 0;
  for (const StampedSkeleton* estimate : selected) {
    const std::optional<core::Skeleton> shown = truth.at(estimate->stamp - latency);
    if (!shown) continue;
    long frame_joints = 0;
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      if (!shown->isValid(joint) || !estimate->skeleton.isValid(joint)) continue;
      distance_sum += (estimate->skeleton.positions[joint] - shown->positions[joint]).norm();
      ++frame_joints;
    }
    joints += frame_joints;
    frames += frame_joints > 0 ? 1 : 0;
  }
  const double error = frames >= min_matched_frames && joints > 0
                           ? distance_sum / static_cast<double>(joints)
                           : kInfinity;
  return LatencyEstimate{latency, error, frames};
}
}  // namespace

std::string LatencySearchParams::validationError() const {
  std::ostringstream error;
  if (!std::isfinite(min_latency) || !std::isfinite(max_latency) || min_latency > max_latency) {
    error << "min_latency " << min_latency << " s and max_latency " << max_latency
          << " s must be finite with min_latency <= max_latency";
  } else if (!(step > 0.0) || !std::isfinite(step)) {
    error << "step " << step << " s must be positive";
  } else if ((max_latency - min_latency) / step > kMaxGridPoints) {
    error << "range " << min_latency << " .. " << max_latency << " s over step " << step
          << " s gives more than " << kMaxGridPoints << " grid points";
  } else if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
    error << "tolerance " << tolerance << " s must be positive";
  } else if (min_matched_frames < 1) {
    error << "min_matched_frames " << min_matched_frames << " must be at least 1";
  }
  return error.str();
}

std::optional<LatencyEstimate> estimateLatency(const std::vector<StampedSkeleton>& estimates,
                                               const TruthTrack& truth,
                                               const LatencySearchParams& params) {
  const std::string invalid = params.validationError();
  if (!invalid.empty()) throw std::invalid_argument("estimateLatency: " + invalid);
  if (estimates.empty()) throw std::invalid_argument("estimateLatency: 0 estimates given");
  if (truth.empty()) throw std::invalid_argument("estimateLatency: the truth track is empty");

  std::vector<const StampedSkeleton*> selected;
  for (const StampedSkeleton& estimate : estimates) {
    if (estimate.stamp - params.max_latency >= truth.startTime() &&
        estimate.stamp - params.min_latency <= truth.endTime()) {
      selected.push_back(&estimate);
    }
  }
  const auto score = [&](double latency) {
    return scoreLatency(selected, truth, latency, params.min_matched_frames);
  };

  const long steps = static_cast<long>(
      std::floor((params.max_latency - params.min_latency) / params.step + 1e-9));
  std::vector<double> grid;
  for (long index = 0; index <= steps; ++index) {
    grid.push_back(params.min_latency + static_cast<double>(index) * params.step);
  }
  // max_latency itself too when the range is not a whole number of steps.
  if (params.max_latency - grid.back() > 1e-9 * params.step) grid.push_back(params.max_latency);
  LatencyEstimate best{0.0, kInfinity, 0};
  for (double latency : grid) {
    const LatencyEstimate candidate = score(latency);
    if (candidate.mean_error < best.mean_error) best = candidate;
  }
  if (best.mean_error == kInfinity) return std::nullopt;

  // Golden-section search of the bracket around the grid minimum.
  const double inverse_phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double low = std::max(params.min_latency, best.latency - params.step);
  double high = std::min(params.max_latency, best.latency + params.step);
  double inner_low = high - inverse_phi * (high - low);
  double inner_high = low + inverse_phi * (high - low);
  LatencyEstimate at_inner_low = score(inner_low);
  LatencyEstimate at_inner_high = score(inner_high);
  while (high - low > params.tolerance) {
    if (at_inner_low.mean_error < at_inner_high.mean_error) {
      high = inner_high;
      inner_high = inner_low;
      at_inner_high = at_inner_low;
      inner_low = high - inverse_phi * (high - low);
      at_inner_low = score(inner_low);
    } else {
      low = inner_low;
      inner_low = inner_high;
      at_inner_low = at_inner_high;
      inner_high = low + inverse_phi * (high - low);
      at_inner_high = score(inner_high);
    }
  }
  for (const LatencyEstimate& candidate :
       {at_inner_low, at_inner_high, score(0.5 * (low + high))}) {
    if (candidate.mean_error < best.mean_error) best = candidate;
  }
  return best;
}

}  // namespace skeleton_fusion::eval
