// A per-sensor rate limit at the door: a sensor sending captures faster than it may (a driver
// gone wrong, a relay looping) is thinned before its captures cost anything (image conversion,
// TF lookups, grouping, fusion), so that a flood on one sensor costs the others nothing and the
// fused output never runs faster than the rig. ROS-free: stamps and arrival times are double
// seconds; the caller asks admit() for each capture of sane stamps (core/sensor_clock_guard.h).
//
// A sensor's rate is the count of intervals between its captures that arrived in the last
// `window` seconds, over the span they cover (at least min_span, so that a burst counts at
// once). Its limit is
// max_rate (the declared bound; 0: none) and rig_factor times the fastest other sensor's rate
// (the measured one, of those heard for a window at least, so that a sensor just started is
// no yardstick), whichever is lower; a sensor with no such other sensor has max_rate only. Over its limit, a sensor is thinned: of its captures, one is kept per
// instant of the others (within `instant` of the newest stamp another sensor had admitted, and
// none of its own kept within `instant` before that instant); with no other sensor, one per
// 1 / limit seconds of stamps. It is no longer thinned once its rate is under the limit again.
// Not thread-safe: the caller serialises admit().
#pragma once

#include <cstddef>
#include <deque>
#include <string>
#include <vector>

namespace skeleton_fusion::core {

struct CaptureThinnerParams {
  double max_rate = 150.0;     // captures/s of one sensor; 0: no declared bound
  double rig_factor = 2.5;     // a sensor faster than this times the fastest other one is thinned
  double window = 0.5;         // s of arrival over which rates are measured
  double min_span = 0.1;       // s; the shortest span a rate is taken over
  double instant = 1.0 / 60;   // s; the sync window: a thinned sensor keeps one capture per instant
  size_t max_samples = 4096;   // arrivals kept per sensor (bounded memory under any flood)

  // Empty when usable, else what is wrong, naming the value and its bounds.
  std::string validationError() const;
};

class CaptureThinner {
 public:
  // Throws std::invalid_argument naming the bad value.
  CaptureThinner(int sensor_count, const CaptureThinnerParams& params);

  // Whether to keep this capture; `sensor` must be in range.
  bool admit(int sensor, double stamp, double arrival);

  // Whether the sensor was over its limit at its last capture and still is at `now`.
  bool thinned(int sensor, double now) const;
  double rate(int sensor, double now) const;  // captures/s over the window before `now`
  double limit(int sensor) const { return sensors_.at(sensor).limit; }  // at its last capture; 0: none
  long dropped(int sensor) const { return sensors_.at(sensor).dropped; }  // captures thinned out
  const CaptureThinnerParams& params() const { return params_; }

 private:
  struct SensorState {
    std::deque<double> arrivals;  // of the last window
    double heard_since = 0.0;     // arrival that ended its last silence of a window or more
    bool thinned = false;
    double limit = 0.0;
    bool has_kept = false;
    double last_kept_stamp = 0.0;  // of the newest capture it admitted
    long dropped = 0;
  };
  double rateOf(const SensorState& state, double now) const;
  double limitFor(int sensor, double now) const;

  CaptureThinnerParams params_;
  std::vector<SensorState> sensors_;
};

}  // namespace skeleton_fusion::core
