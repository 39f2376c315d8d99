// Which sensors flood: a sensor whose messages come faster than a rate no depth sensor gives
// (a driver gone wrong, a bag played far too fast) is to be ignored for a while, so that its
// traffic cannot starve the process that receives it. ROS-free: the caller counts each
// sensor's messages, calls check() now and then with a clock in seconds, and stops listening
// to the sensors it names in `stop` until they appear in `resume`.
//
// A sensor is judged over windows of at least `window` seconds: more than max_rate messages
// per second in one (its mean rate since the last check) stops it for `pause` seconds; it then
// resumes and is judged afresh. Not thread-safe: the caller serialises count() and check().
#pragma once

#include <string>
#include <vector>

namespace skeleton_fusion::core {

struct FloodGuardParams {
  double max_rate = 450.0;  // messages per second of one sensor; 0: never stop a sensor
  double window = 0.5;      // s; the shortest span a rate is measured over
  double pause = 2.0;       // s a flooding sensor is ignored

  // Empty when usable, else what is wrong, naming the value.
  std::string validationError() const;
};

class FloodGuard {
 public:
  struct Stop {
    int sensor;
    double rate;  // messages per second measured over the window
  };
  struct Decisions {
    std::vector<Stop> stop;    // flooding: stop listening to them
    std::vector<int> resume;   // their pause is over: listen again
  };

  // Throws std::invalid_argument naming the bad value.
  FloodGuard(int sensor_count, const FloodGuardParams& params);

  void count(int sensor, long messages = 1);
  Decisions check(double now);
  bool paused(int sensor) const { return sensors_.at(sensor).paused; }
  long stops(int sensor) const { return sensors_.at(sensor).stops; }
  double lastRate(int sensor) const { return sensors_.at(sensor).last_rate; }  // of the last window, NaN before one
  const FloodGuardParams& params() const { return params_; }

 private:
  struct SensorState {
    long messages = 0;  // since the window began
    double window_start = 0.0;
    bool started = false;
    bool paused = false;
    double paused_until = 0.0;
    long stops = 0;
    double last_rate;
  };
  FloodGuardParams params_;
  std::vector<SensorState> sensors_;
};

}  // namespace skeleton_fusion::core
