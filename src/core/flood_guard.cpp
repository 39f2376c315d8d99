#include "skeleton_fusion/core/flood_guard.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace skeleton_fusion::core {

std::string FloodGuardParams::validationError() const {
  std::ostringstream error;
  if (!(max_rate >= 0.0) || !std::isfinite(max_rate)) {
    error << "max_rate " << max_rate << " messages/s must not be negative";
  } else if (!(window > 0.0) || !std::isfinite(window)) {
    error << "window " << window << " s must be positive";
  } else if (!(pause > 0.0) || !std::isfinite(pause)) {
    error << "pause " << pause << " s must be positive";
  }
  return error.str();
}

FloodGuard::FloodGuard(int sensor_count, const FloodGuardParams& params) : params_(params) {
  if (sensor_count < 1) {
    throw std::invalid_argument("FloodGuard: sensor_count " + std::to_string(sensor_count) +
                                " must be at least 1");
  }
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument("FloodGuard: " + error);
  sensors_.resize(sensor_count);
  for (SensorState& sensor : sensors_) sensor.last_rate = NAN;
}

void FloodGuard::count(int sensor, long messages) {
  SensorState& state = sensors_.at(sensor);
  if (!state.paused) state.messages += messages;  // stragglers of a paused sensor do not count
}

FloodGuard::Decisions FloodGuard::check(double now) {
  Decisions decisions;
  for (size_t k = 0; k < sensors_.size(); ++k) {
    SensorState& state = sensors_[k];
    if (state.paused) {
      if (now < state.paused_until) continue;
      state.paused = false;
      state.started = false;  // judged afresh from now
      decisions.resume.push_back(static_cast<int>(k));
    }
    if (!state.started) {
      state.started = true;
      state.window_start = now;
      state.messages = 0;
      continue;
    }
    const double span = now - state.window_start;
    if (span < params_.window) continue;
    state.last_rate = state.messages / span;
    state.window_start = now;
    state.messages = 0;
    if (params_.max_rate > 0.0 && state.last_rate > params_.max_rate) {
      state.paused = true;
      state.paused_until = now + params_.pause;
      ++state.stops;
      decisions.stop.push_back({static_cast<int>(k), state.last_rate});
    }
  }
  return decisions;
}

}  // namespace skeleton_fusion::core
