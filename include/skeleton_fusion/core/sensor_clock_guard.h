// Whose stamps can be trusted, sensor by sensor, before a capture reaches the grouper and the
// engine: one sensor's bad clock must cost the others nothing (before this guard, a stamp far
// off on one sensor was taken for a bag loop and reset the fusion of the whole rig). ROS-free:
// stamps and arrival times are double seconds; `arrival` is the receiving process's clock (the
// wall clock, also for bag playback: it runs at the rate the stamps do, give or take).
//
// A sensor's offset is stamp - arrival of its newest capture: its clock's offset plus its
// transport delay, steady from capture to capture whatever its phase. The rig's clock is the one
// most live sensors (a capture within live_after) agree on within tolerance, quarantined or
// not, the sensor judged included; a tie goes to the clock of sensors not quarantined. The
// rig's offset is the median offset of the other sensors on that clock. A
// capture is refused, and its sensor quarantined, when
//   - its stamp is not a positive finite number ("stamp 0");
//   - it is older than the sensor's previous stamp by more than max_step_back ("stamps went
//     back by 0.5 s"), unless no other live sensor is left on the old stamps (each went back
//     within loop_window, or is quarantined for a fault of its own): that is a bag loop (or
//     the rig's clock set back), reported so that the caller starts the grouping and the
//     fusion afresh, and those that went back to offsets agreeing with this one's rejoin at
//     once (a one-sensor rig loops at once);
//   - with other live sensors, its offset is farther than tolerance from the rig's ("clock
//     2.0 s behind the rig", "clock 2.0 s ahead of the rig");
//   - with none (a one-sensor rig, or the others silent), its offset grew by more than
//     tolerance since its previous capture ("stamps jumped ahead by 1000 s"); an offset that
//     shrinks (a pause in playback) is a gap, not a fault.
// A quarantined sensor rejoins at its first capture after rejoin_after seconds (arrival) during
// which every capture of it passed these checks; until then its captures are refused and
// counted. At start the first sensor heard sets the rig's offset, until more sensors agree on
// another clock: then it is quarantined and they are fused. Not thread-safe: the caller
// serialises check().
#pragma once

#include <string>
#include <vector>

namespace skeleton_fusion::core {

struct SensorClockGuardParams {
  double tolerance = 0.25;          // s; farthest a sensor's offset may be from the rig's
  double max_step_back = 1.0 / 60;  // s; a stamp older than its sensor's previous by more is a fault
  double rejoin_after = 0.5;        // s of arrival with every capture sane, then it rejoins
  double live_after = 1.0;          // s; a sensor silent this long is not part of the rig
  double loop_window = 1.0;         // s; every live sensor going back within this: a bag loop

  // Empty when usable, else what is wrong, naming the value and its bounds.
  std::string validationError() const;
};

enum class ClockVerdict {
  kAdmit,    // the capture may be grouped and fused
  kRefuse,   // dropped: its sensor is quarantined (reason())
  kBagLoop,  // admitted, but every live sensor went back: start the grouping and fusion afresh
};

class SensorClockGuard {
 public:
  // Throws std::invalid_argument naming the bad value.
  SensorClockGuard(int sensor_count, const SensorClockGuardParams& params);

  // Never throws for a bad stamp or arrival (refused, counted); `sensor` must be in range.
  ClockVerdict check(int sensor, double stamp, double arrival);

  bool quarantined(int sensor) const { return sensors_.at(sensor).quarantined; }
  // What is wrong with the sensor's stamps, in plain words; empty when it is not quarantined.
  const std::string& reason(int sensor) const { return sensors_.at(sensor).reason; }
  long refused(int sensor) const { return sensors_.at(sensor).refused; }        // captures
  long quarantines(int sensor) const { return sensors_.at(sensor).quarantines; }  // times
  long bagLoops() const { return bag_loops_; }
  const SensorClockGuardParams& params() const { return params_; }

 private:
  struct SensorState {
    bool seen = false;
    double last_arrival = 0.0;
    bool has_stamp = false;  // last_stamp and offset are set (forgotten at a bag loop)
    double last_stamp = 0.0;
    double offset = 0.0;  // stamp - arrival of the newest capture with a usable stamp
    bool quarantined = false;
    bool agreeing = false;  // quarantined, and every capture since agree_since passed
    double agree_since = 0.0;
    bool loop_candidate = false;  // quarantined by going back while admitted: maybe a bag loop
    double went_back_at = 0.0;
    std::string reason;
    long refused = 0;
    long quarantines = 0;
  };

  bool live(const SensorState& state, double now) const;
  bool recentCandidate(const SensorState& state, double now) const;
  // The rig's offset against which `sensor` is judged: the median offset of the other live
  // sensors on the clock most live sensors agree on; false when there are none.
  bool rigOffset(int sensor, double now, double* offset) const;
  bool isBagLoop(int sensor, double now) const;
  void startAfresh(int sensor, double now);  // after a bag loop that `sensor` completed

  SensorClockGuardParams params_;
  std::vector<SensorState> sensors_;
  long bag_loops_ = 0;
};

}  // namespace skeleton_fusion::core
