#include "skeleton_fusion/core/capture_thinner.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace skeleton_fusion::core {

std::string CaptureThinnerParams::validationError() const {
  std::ostringstream error;
  if (!(max_rate >= 0.0 && max_rate <= 10000.0)) {
    error << "max_rate " << max_rate << " captures/s must be in [0, 10000] (0: no bound)";
  } else if (!(rig_factor >= 1.0 && rig_factor <= 100.0)) {
    error << "rig_factor " << rig_factor << " must be in [1, 100]";
  } else if (!(window > 0.0 && window <= 10.0)) {
    error << "window " << window << " s must be in (0, 10]";
  } else if (!(min_span > 0.0 && min_span <= window)) {
    error << "min_span " << min_span << " s must be in (0, window " << window << " s]";
  } else if (!(instant > 0.0 && instant <= 1.0)) {
    error << "instant " << instant << " s must be in (0, 1]";
  } else if (max_samples < 2) {
    error << "max_samples " << max_samples << " must be at least 2";
  }
  return error.str();
}

CaptureThinner::CaptureThinner(int sensor_count, const CaptureThinnerParams& params)
    : params_(params) {
  if (sensor_count < 1) {
    throw std::invalid_argument("CaptureThinner: sensor_count " + std::to_string(sensor_count) +
                                " must be at least 1");
  }
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument("CaptureThinner: " + error);
  sensors_.resize(sensor_count);
}

double CaptureThinner::rateOf(const SensorState& state, double now) const {
  const auto first = std::lower_bound(state.arrivals.begin(), state.arrivals.end(), now - params_.window);
  const long count = std::distance(first, state.arrivals.end());
  if (count < 2) return 0.0;
  return (count - 1) / std::max(now - *first, params_.min_span);
}

double CaptureThinner::rate(int sensor, double now) const { return rateOf(sensors_.at(sensor), now); }

double CaptureThinner::limitFor(int sensor, double now) const {
  double fastest_other = 0.0;
  for (size_t k = 0; k < sensors_.size(); ++k) {
    const SensorState& other = sensors_[k];
    // A sensor just heard (again) has no rate yet that others can be measured against.
    if (static_cast<int>(k) == sensor || other.arrivals.empty() || now - other.heard_since < params_.window) {
      continue;
    }
    fastest_other = std::max(fastest_other, rateOf(other, now));
  }
  double limit = params_.max_rate;  // 0: none
  if (fastest_other > 0.0) {
    const double measured = params_.rig_factor * fastest_other;
    limit = limit > 0.0 ? std::min(limit, measured) : measured;
  }
  return limit;
}

bool CaptureThinner::admit(int sensor, double stamp, double arrival) {
  SensorState& state = sensors_.at(sensor);
  if (!state.arrivals.empty() && arrival < state.arrivals.back()) arrival = state.arrivals.back();
  if (state.arrivals.empty() || state.arrivals.back() < arrival - params_.window) state.heard_since = arrival;
  state.arrivals.push_back(arrival);
  while (state.arrivals.size() > params_.max_samples ||
         state.arrivals.front() < arrival - params_.window) {
    state.arrivals.pop_front();
  }
  state.limit = limitFor(sensor, arrival);
  state.thinned = state.limit > 0.0 && rateOf(state, arrival) > state.limit;
  bool keep = true;
  if (state.thinned && state.has_kept) {
    bool has_instant = false;
    double instant = 0.0;  // the newest stamp another sensor had admitted, within the window
    for (size_t k = 0; k < sensors_.size(); ++k) {
      const SensorState& other = sensors_[k];
      if (static_cast<int>(k) == sensor || !other.has_kept || other.arrivals.empty() ||
          other.arrivals.back() < arrival - params_.window) {
        continue;
      }
      instant = has_instant ? std::max(instant, other.last_kept_stamp) : other.last_kept_stamp;
      has_instant = true;
    }
    if (has_instant) {
      keep = std::abs(stamp - instant) <= params_.instant &&
             state.last_kept_stamp < instant - params_.instant;
    } else {
      keep = stamp - state.last_kept_stamp >= 1.0 / state.limit;
    }
  }
  if (!keep) {
    ++state.dropped;
    return false;
  }
  state.has_kept = true;
  state.last_kept_stamp = stamp;
  return true;
}

bool CaptureThinner::thinned(int sensor, double now) const {
  const SensorState& state = sensors_.at(sensor);
  return state.thinned && rateOf(state, now) > state.limit;
}

}  // namespace skeleton_fusion::core
