#include "skeleton_fusion/core/sensor_clock_guard.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "skeleton_fusion/core/number_text.h"

namespace skeleton_fusion::core {

namespace {

// Seconds as the reasons print them: 2.0 s, 0.5 s, 1000 s, 0.033 s.
std::string seconds(double value) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(value >= 100.0 ? 0 : value >= 0.1 ? 1 : 3);
  text << value << " s";
  return text.str();
}

}  // namespace

std::string SensorClockGuardParams::validationError() const {
  std::ostringstream error;
  if (!(tolerance > 0.0 && tolerance <= 60.0)) {
    error << "clock tolerance " << tolerance << " s must be in (0, 60]";
  } else if (!(max_step_back >= 0.0 && max_step_back < tolerance)) {
    error << "max_step_back " << max_step_back << " s must be in [0, tolerance " << tolerance
          << " s)";
  } else if (!(rejoin_after >= 0.0 && rejoin_after <= 10.0)) {
    error << "rejoin_after " << rejoin_after << " s must be in [0, 10]";
  } else if (!(live_after > 0.0 && live_after <= 60.0)) {
    error << "live_after " << live_after << " s must be in (0, 60]";
  } else if (!(loop_window > 0.0 && loop_window <= 60.0)) {
    error << "loop_window " << loop_window << " s must be in (0, 60]";
  }
  return error.str();
}

SensorClockGuard::SensorClockGuard(int sensor_count, const SensorClockGuardParams& params)
    : params_(params) {
  if (sensor_count < 1) {
    throw std::invalid_argument("SensorClockGuard: sensor_count " + std::to_string(sensor_count) +
                                " must be at least 1");
  }
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument("SensorClockGuard: " + error);
  sensors_.resize(sensor_count);
}

bool SensorClockGuard::live(const SensorState& state, double now) const {
  return state.seen && now - state.last_arrival <= params_.live_after;
}

bool SensorClockGuard::recentCandidate(const SensorState& state, double now) const {
  return state.quarantined && state.loop_candidate &&
         now - state.went_back_at <= params_.loop_window;
}

bool SensorClockGuard::rigOffset(int sensor, double now, double* offset) const {
  // The clock most live sensors agree on (this one's included), not that of whoever was
  // heard first: a rig that started with one bad clock among good ones must not follow it.
  // Ties go to the clock of another sensor not quarantined (a newcomer does not outvote the
  // rig it joins), then to the judged sensor's own if it is not quarantined (a sensor in good
  // standing is not judged by a quarantined one's clock), then to the lowest index.
  const auto usable = [&](size_t k) {
    const SensorState& state = sensors_[k];
    return live(state, now) && state.has_stamp;
  };
  bool others = false;
  long best = -1;
  double best_support = 0.0;
  for (size_t j = 0; j < sensors_.size(); ++j) {
    if (!usable(j)) continue;
    if (static_cast<int>(j) != sensor) others = true;
    double support = sensors_[j].quarantined ? 0.0 : static_cast<int>(j) == sensor ? 0.25 : 0.5;
    for (size_t k = 0; k < sensors_.size(); ++k) {
      if (usable(k) && std::abs(sensors_[k].offset - sensors_[j].offset) <= params_.tolerance) ++support;
    }
    if (support > best_support) {
      best = static_cast<long>(j);
      best_support = support;
    }
  }
  if (!others) return false;
  if (best == sensor) {  // its clock is the rig's
    *offset = sensors_[sensor].offset;
    return true;
  }
  // The median of the other sensors of that clock.
  std::vector<double> offsets;
  for (size_t k = 0; k < sensors_.size(); ++k) {
    if (static_cast<int>(k) != sensor && usable(k) &&
        std::abs(sensors_[k].offset - sensors_[best].offset) <= params_.tolerance) {
      offsets.push_back(sensors_[k].offset);
    }
  }
  std::sort(offsets.begin(), offsets.end());
  const size_t middle = offsets.size() / 2;
  *offset = offsets.size() % 2 == 1 ? offsets[middle] : 0.5 * (offsets[middle - 1] + offsets[middle]);
  return true;
}

// `sensor` has just gone back while admitted (or while a recent candidate): a bag loop when no
// other live sensor is still admitted on the old stamps. A candidate whose offset does not agree
// with this sensor's went back for a fault of its own, and stays quarantined.
bool SensorClockGuard::isBagLoop(int sensor, double now) const {
  for (size_t k = 0; k < sensors_.size(); ++k) {
    const SensorState& state = sensors_[k];
    if (static_cast<int>(k) != sensor && live(state, now) && !state.quarantined) return false;
  }
  return true;
}

void SensorClockGuard::startAfresh(int sensor, double now) {
  const double offset = sensors_[sensor].offset;
  for (size_t k = 0; k < sensors_.size(); ++k) {
    SensorState& state = sensors_[k];
    if (static_cast<int>(k) == sensor ||
        (recentCandidate(state, now) && std::abs(state.offset - offset) <= params_.tolerance)) {
      state.quarantined = false;
      state.loop_candidate = false;
      state.agreeing = false;
      state.reason.clear();
    } else if (state.quarantined || !live(state, now)) {
      state.has_stamp = false;  // its stamps were of before the loop
    }
  }
}

ClockVerdict SensorClockGuard::check(int sensor, double stamp, double arrival) {
  SensorState& state = sensors_.at(sensor);
  std::string fault;
  bool went_back = false;
  if (!std::isfinite(arrival)) {
    fault = "arrival time " + numberText(arrival) + " is not finite";
  } else if (!std::isfinite(stamp) || !(stamp > 0.0)) {
    fault = "stamp " + numberText(stamp, 12);
  } else {
    const double offset = stamp - arrival;
    const bool had_stamp = state.has_stamp;
    const double previous_stamp = state.last_stamp, previous_offset = state.offset;
    state.has_stamp = true;
    state.last_stamp = stamp;
    state.offset = offset;
    double rig = 0.0;
    if (had_stamp && stamp < previous_stamp - params_.max_step_back) {
      went_back = true;
      fault = "stamps went back by " + seconds(previous_stamp - stamp);
      if (!state.quarantined || recentCandidate(state, arrival)) {
        state.loop_candidate = true;
        state.went_back_at = arrival;
        state.seen = true;
        state.last_arrival = arrival;
        if (isBagLoop(sensor, arrival)) {
          startAfresh(sensor, arrival);
          ++bag_loops_;
          return ClockVerdict::kBagLoop;
        }
      }
    } else if (rigOffset(sensor, arrival, &rig)) {
      const double off = offset - rig;
      if (std::abs(off) > params_.tolerance) {
        fault = "clock " + seconds(std::abs(off)) + (off < 0.0 ? " behind" : " ahead of") + " the rig";
      }
    } else if (had_stamp && offset - previous_offset > params_.tolerance) {
      fault = "stamps jumped ahead by " + seconds(offset - previous_offset);
    }
  }
  if (std::isfinite(arrival)) {
    state.seen = true;
    state.last_arrival = arrival;
  }
  if (!fault.empty()) {
    if (!state.quarantined) {
      state.quarantined = true;
      state.loop_candidate = went_back;
      ++state.quarantines;
    }
    state.reason = fault;
    state.agreeing = false;
    ++state.refused;
    return ClockVerdict::kRefuse;
  }
  if (!state.quarantined) return ClockVerdict::kAdmit;
  if (!state.agreeing) {
    state.agreeing = true;
    state.agree_since = arrival;
  }
  if (arrival - state.agree_since >= params_.rejoin_after) {
    state.quarantined = false;
    state.loop_candidate = false;
    state.agreeing = false;
    state.reason.clear();
    return ClockVerdict::kAdmit;
  }
  ++state.refused;
  return ClockVerdict::kRefuse;
}

}  // namespace skeleton_fusion::core
