// SensorClockGuard on hand-made stamp sequences: a rig of free-running 30 Hz sensors with their
// own phase, clock offset, stamp jitter and transport delay, one sensor's stamps corrupted for
// a while. Arrival times are the true capture instant plus a delay; captures are fed in
// arrival order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#include "skeleton_fusion/core/sensor_clock_guard.h"

namespace sf = skeleton_fusion::core;

namespace {

struct Capture {
  int sensor;
  double time;  // true capture instant, s
  double stamp;
  double arrival;
};

struct RigSpec {
  int sensors = 3;
  double rate = 30.0;
  double duration = 30.0;
  double clock_offset = 0.015;  // sensor k's clock is off by (k - 1) * this (-15, 0, +15 ms)
  double jitter = 0.002;        // std of the stamps' and of the delays' jitter
  double playback = 1.0;        // arrival clock runs this much slower than the stamps (a bag at 2x: 2)
  unsigned seed = 7;
};

constexpr double kNotSent = -12345.0;  // a stamp `corrupt` gives a capture never sent

// Every sensor's captures over the duration, stamp = `corrupt(sensor, time, stamp)`.
std::vector<Capture> rigCaptures(const RigSpec& spec,
                                 const std::function<double(int, double, double)>& corrupt = nullptr) {
  std::mt19937 random(spec.seed);
  std::normal_distribution<double> jitter(0.0, spec.jitter);
  std::vector<Capture> captures;
  for (int sensor = 0; sensor < spec.sensors; ++sensor) {
    const double phase = sensor * 0.37 / spec.rate;  // phases a third of a period apart
    const double offset = (sensor - 1) * spec.clock_offset;
    for (double time = 1.0 + phase; time < 1.0 + spec.duration; time += 1.0 / spec.rate) {
      double stamp = time + offset + jitter(random);
      if (corrupt) stamp = corrupt(sensor, time, stamp);
      if (stamp == kNotSent) continue;
      const double delay = 0.004 + std::abs(jitter(random));
      captures.push_back({sensor, time, stamp, 100.0 + time / spec.playback + delay});
    }
  }
  std::sort(captures.begin(), captures.end(),
            [](const Capture& a, const Capture& b) { return a.arrival < b.arrival; });
  return captures;
}

struct Outcome {
  std::vector<std::vector<Capture>> refused;   // per sensor
  std::vector<std::vector<Capture>> admitted;  // per sensor
  std::vector<Capture> loops;                  // the captures that completed a bag loop
  std::vector<std::vector<std::string>> reasons;  // per sensor, each new reason in order
};

Outcome run(sf::SensorClockGuard& guard, const std::vector<Capture>& captures, int sensors) {
  Outcome outcome;
  outcome.refused.resize(sensors);
  outcome.admitted.resize(sensors);
  outcome.reasons.resize(sensors);
  for (const Capture& capture : captures) {
    const sf::ClockVerdict verdict = guard.check(capture.sensor, capture.stamp, capture.arrival);
    if (verdict == sf::ClockVerdict::kRefuse) {
      outcome.refused[capture.sensor].push_back(capture);
      std::vector<std::string>& reasons = outcome.reasons[capture.sensor];
      if (reasons.empty() || reasons.back() != guard.reason(capture.sensor)) {
        reasons.push_back(guard.reason(capture.sensor));
      }
    } else {
      outcome.admitted[capture.sensor].push_back(capture);
      if (verdict == sf::ClockVerdict::kBagLoop) outcome.loops.push_back(capture);
    }
  }
  return outcome;
}

// The first admitted capture of `sensor` at or after `time`.
double firstAdmittedFrom(const Outcome& outcome, int sensor, double time) {
  for (const Capture& capture : outcome.admitted[sensor]) {
    if (capture.time >= time) return capture.time;
  }
  return INFINITY;
}

// Sensor 1's stamps corrupted by `fault` from 10 s to 15 s of capture time.
std::function<double(int, double, double)> faultOnSensor1(const std::function<double(double, double)>& fault) {
  return [fault](int sensor, double time, double stamp) {
    return sensor == 1 && time >= 10.0 && time < 15.0 ? fault(time, stamp) : stamp;
  };
}

// The checks every single-sensor fault case shares: only sensor 1 refused, from the fault's
// first capture to at most rejoin_after plus a period after its end; `reasons` seen in order.
void expectIsolatedFault(const Outcome& outcome, const sf::SensorClockGuard& guard,
                         const std::vector<std::string>& reasons, double rejoin_after = 0.5) {
  EXPECT_TRUE(outcome.refused[0].empty()) << "a healthy sensor was refused";
  EXPECT_TRUE(outcome.refused[2].empty()) << "a healthy sensor was refused";
  EXPECT_TRUE(outcome.loops.empty()) << "one sensor's fault taken for a bag loop";
  ASSERT_FALSE(outcome.refused[1].empty());
  EXPECT_NEAR(outcome.refused[1].front().time, 10.0, 1.0 / 30 + 1e-9) << "caught at once";
  for (const Capture& capture : outcome.refused[1]) {
    EXPECT_GE(capture.time, 10.0 - 1e-9);
    EXPECT_LT(capture.time, 15.0 + rejoin_after + 1.0 / 30);
  }
  for (const Capture& capture : outcome.admitted[1]) {
    EXPECT_FALSE(capture.time >= 10.0 && capture.time < 15.0) << "a corrupt stamp admitted at " << capture.time;
  }
  const double rejoined = firstAdmittedFrom(outcome, 1, 15.0) - 15.0;
  EXPECT_GE(rejoined, rejoin_after - 0.01);
  EXPECT_LE(rejoined, rejoin_after + 2.0 / 30 + 0.01);  // < 2 s asked; 0.5 s and a period or two here
  EXPECT_EQ(outcome.reasons[1], reasons);
  EXPECT_EQ(guard.quarantines(1), 1);
  EXPECT_EQ(guard.refused(1), static_cast<long>(outcome.refused[1].size()));
  EXPECT_FALSE(guard.quarantined(1));
  EXPECT_EQ(guard.reason(1), "");
}

}  // namespace

TEST(SensorClockGuard, RealisticPhasesOffsetsAndJitterNeverQuarantineAnyone) {
  // 3 sensors at 30 Hz, clocks -15, 0, +15 ms off, 2 ms jitter on stamps and delays, 10 min.
  RigSpec spec;
  spec.duration = 600.0;
  sf::SensorClockGuard guard(3, sf::SensorClockGuardParams());
  const Outcome outcome = run(guard, rigCaptures(spec), 3);
  for (int sensor = 0; sensor < 3; ++sensor) {
    EXPECT_EQ(guard.quarantines(sensor), 0) << "sensor " << sensor;
    EXPECT_EQ(guard.refused(sensor), 0) << "sensor " << sensor;
    EXPECT_GE(outcome.admitted[sensor].size(), 17999u);
  }
  EXPECT_EQ(guard.bagLoops(), 0);
}

TEST(SensorClockGuard, ABagPlayedTwiceAsFastNeverQuarantinesAnyone) {
  RigSpec spec;
  spec.duration = 120.0;
  spec.playback = 2.0;  // stamps run twice as fast as arrivals
  sf::SensorClockGuard guard(3, sf::SensorClockGuardParams());
  run(guard, rigCaptures(spec), 3);
  for (int sensor = 0; sensor < 3; ++sensor) EXPECT_EQ(guard.quarantines(sensor), 0);
}

TEST(SensorClockGuard, AClockTwoSecondsBehindQuarantinesThatSensorOnly) {
  sf::SensorClockGuard guard(3, sf::SensorClockGuardParams());
  const Outcome outcome = run(guard, rigCaptures(RigSpec(), faultOnSensor1([](double, double stamp) {
                                return stamp - 2.0;
                              })), 3);
  // Its first capture went back by 2 s less a period (1.97 s, shown 2.0 s).
  expectIsolatedFault(outcome, guard, {"stamps went back by 2.0 s", "clock 2.0 s behind the rig"});
}

TEST(SensorClockGuard, AClockTwoSecondsAheadQuarantinesThatSensorOnlyAndItsReturnIsNoBagLoop) {
  sf::SensorClockGuard guard(3, sf::SensorClockGuardParams());
  const Outcome outcome = run(guard, rigCaptures(RigSpec(), faultOnSensor1([](double, double stamp) {
                                return stamp + 2.0;
                              })), 3);
  // Back to the right time, its stamps go back by 2 s less a period: still quarantined.
  expectIsolatedFault(outcome, guard, {"clock 2.0 s ahead of the rig", "stamps went back by 2.0 s"});
}

TEST(SensorClockGuard, StampsThousandSecondsInTheFuture) {
  sf::SensorClockGuard guard(3, sf::SensorClockGuardParams());
  const Outcome outcome = run(guard, rigCaptures(RigSpec(), faultOnSensor1([](double, double stamp) {
                                return stamp + 1000.0;
                              })), 3);
  expectIsolatedFault(outcome, guard, {"clock 1000 s ahead of the rig", "stamps went back by 1000 s"});
}

TEST(SensorClockGuard, StampZero) {
  sf::SensorClockGuard guard(3, sf::SensorClockGuardParams());
  const Outcome outcome = run(guard, rigCaptures(RigSpec(), faultOnSensor1([](double, double) {
                                return 0.0;
                              })), 3);
  expectIsolatedFault(outcome, guard, {"stamp 0"});
}

TEST(SensorClockGuard, StampsRunningBackwards) {
  // From 10 s on, the clock runs backwards from 9.5 s: each stamp two periods before the last.
  sf::SensorClockGuard guard(3, sf::SensorClockGuardParams());
  const Outcome outcome = run(guard, rigCaptures(RigSpec(), faultOnSensor1([](double time, double) {
                                return 9.5 - (time - 10.0);
                              })), 3);
  ASSERT_GE(outcome.reasons[1].size(), 2u);
  EXPECT_EQ(outcome.reasons[1][0], "stamps went back by 0.5 s");
  for (size_t k = 1; k < outcome.reasons[1].size(); ++k) {  // 0.067 s give or take the jitter
    EXPECT_EQ(outcome.reasons[1][k].rfind("stamps went back by 0.0", 0), 0u) << outcome.reasons[1][k];
  }
  expectIsolatedFault(outcome, guard, outcome.reasons[1]);
}

TEST(SensorClockGuard, EveryLiveSensorGoingBackIsOneBagLoop) {
  // A 20 s bag played twice: the second time every stamp is 20 s earlier.
  RigSpec spec;
  spec.duration = 40.0;
  sf::SensorClockGuard guard(3, sf::SensorClockGuardParams());
  const Outcome outcome = run(guard, rigCaptures(spec, [](int, double time, double stamp) {
                                return time >= 21.0 ? stamp - 20.0 : stamp;
                              }), 3);
  EXPECT_EQ(guard.bagLoops(), 1);
  ASSERT_EQ(outcome.loops.size(), 1u);
  EXPECT_NEAR(outcome.loops[0].time, 21.0, 1.0 / 30);
  // The sensors that went back before the last did lose their capture of the loop's instant,
  // nothing more.
  long refused = 0;
  for (int sensor = 0; sensor < 3; ++sensor) {
    refused += guard.refused(sensor);
    EXPECT_LE(guard.refused(sensor), 1) << "sensor " << sensor;
    EXPECT_FALSE(guard.quarantined(sensor));
    EXPECT_LT(firstAdmittedFrom(outcome, sensor, 21.0), 21.0 + 2.0 / 30);
  }
  EXPECT_EQ(refused, 2);
}

TEST(SensorClockGuard, ABagLoopWhileOneSensorIsQuarantinedLeavesItQuarantined) {
  RigSpec spec;
  spec.duration = 40.0;
  sf::SensorClockGuard guard(3, sf::SensorClockGuardParams());
  const Outcome outcome = run(guard, rigCaptures(spec, [](int sensor, double time, double stamp) {
                                if (sensor == 1 && time >= 10.0) stamp += 2.0;  // for good
                                return time >= 21.0 ? stamp - 20.0 : stamp;
                              }), 3);
  EXPECT_EQ(guard.bagLoops(), 1);
  EXPECT_TRUE(guard.quarantined(1));
  EXPECT_EQ(guard.reason(1), "clock 2.0 s ahead of the rig");
  EXPECT_FALSE(guard.quarantined(0));
  EXPECT_FALSE(guard.quarantined(2));
  EXPECT_LE(guard.refused(0) + guard.refused(2), 1);
}

TEST(SensorClockGuard, TwoSensorsTheOneWhoseClockJumpsIsQuarantined) {
  RigSpec spec;
  spec.sensors = 2;
  sf::SensorClockGuard guard(2, sf::SensorClockGuardParams());
  const Outcome outcome = run(guard, rigCaptures(spec, faultOnSensor1([](double, double stamp) {
                                return stamp + 2.0;
                              })), 2);
  EXPECT_TRUE(outcome.refused[0].empty());
  EXPECT_EQ(outcome.reasons[1], (std::vector<std::string>{"clock 2.0 s ahead of the rig", "stamps went back by 2.0 s"}));
}

// A rig whose first sensor heard has a clock 2 s ahead: it sets the rig's offset until the
// others, who agree with each other, outnumber it; then it is quarantined and they are fused.
// The first good sensor is refused until then and rejoins after rejoin_after.
TEST(SensorClockGuard, ABadClockHeardFirstDoesNotTakeTheRig) {
  for (int bad = 0; bad < 3; ++bad) {
    SCOPED_TRACE("sensor " + std::to_string(bad) + " 2 s ahead from the start");
    std::vector<Capture> captures = rigCaptures(RigSpec(), [bad](int sensor, double, double stamp) {
      return sensor == bad ? stamp + 2.0 : stamp;
    });
    // The bad sensor is heard first: it starts 0.2 s before the others.
    for (Capture& capture : captures) {
      if (capture.sensor == bad) capture.arrival -= 0.2;
    }
    std::sort(captures.begin(), captures.end(),
              [](const Capture& a, const Capture& b) { return a.arrival < b.arrival; });
    sf::SensorClockGuard guard(3, sf::SensorClockGuardParams());
    const Outcome outcome = run(guard, captures, 3);
    EXPECT_TRUE(guard.quarantined(bad));
    EXPECT_EQ(guard.reason(bad), "clock 2.2 s ahead of the rig");  // arriving 0.2 s sooner too
    for (int sensor = 0; sensor < 3; ++sensor) {
      if (sensor == bad) continue;
      EXPECT_FALSE(guard.quarantined(sensor)) << "sensor " << sensor;
      // Admitted from its first second on (the first good one after rejoin_after, 0.5 s).
      EXPECT_LT(firstAdmittedFrom(outcome, sensor, 0.0), 1.0 + 0.5 + 3.0 / 30) << "sensor " << sensor;
      EXPECT_LE(guard.refused(sensor), 20) << "sensor " << sensor;
      EXPECT_GE(outcome.admitted[sensor].size(), 880u) << "sensor " << sensor;  // of 900
    }
    // The bad sensor's captures before the second good one came (0.2 s and a period or two).
    EXPECT_LE(outcome.admitted[bad].size(), 10u);
    EXPECT_EQ(guard.bagLoops(), 0);
  }
}

// Two sensors: whichever is quarantined, the other keeps its standing (a tie of one clock
// against one is not lost to a quarantined sensor's).
TEST(SensorClockGuard, TwoSensorsEitherOneQuarantinedLeavesTheOther) {
  for (int faulty = 0; faulty < 2; ++faulty) {
    SCOPED_TRACE("sensor " + std::to_string(faulty) + " 2 s ahead from 10 to 15 s");
    RigSpec spec;
    spec.sensors = 2;
    sf::SensorClockGuard guard(2, sf::SensorClockGuardParams());
    const Outcome outcome = run(guard, rigCaptures(spec, [faulty](int sensor, double time, double stamp) {
      return sensor == faulty && time >= 10.0 && time < 15.0 ? stamp + 2.0 : stamp;
    }), 2);
    EXPECT_TRUE(outcome.refused[1 - faulty].empty());
    EXPECT_EQ(outcome.reasons[faulty], (std::vector<std::string>{"clock 2.0 s ahead of the rig", "stamps went back by 2.0 s"}));
    EXPECT_FALSE(guard.quarantined(faulty)) << "rejoined after the fault";
  }
}

TEST(SensorClockGuard, OneSensorRigLoopsAtOnceJumpsAheadAndPauses) {
  RigSpec spec;
  spec.sensors = 1;
  spec.duration = 40.0;
  sf::SensorClockGuard guard(1, sf::SensorClockGuardParams());
  const Outcome outcome = run(guard, rigCaptures(spec, [](int, double time, double stamp) {
                                if (time >= 30.0) return stamp - 29.0;   // a bag loop
                                if (time >= 23.0) return stamp + 997.0;  // after a 3 s pause in playback
                                if (time >= 20.0) return kNotSent;       // the pause
                                if (time >= 10.0) return stamp + 1000.0; // the clock jumps ahead
                                return stamp;
                              }), 1);
  EXPECT_EQ(guard.bagLoops(), 1);
  ASSERT_EQ(outcome.loops.size(), 1u);
  EXPECT_NEAR(outcome.loops[0].time, 30.0, 1.0 / 30);
  // Ahead by 1000 s: refused for rejoin_after (and less than a period), then the new clock is
  // its own; the pause (stamps 3 s behind the arrivals) is a gap, admitted.
  EXPECT_EQ(outcome.reasons[0].front(), "stamps jumped ahead by 1000 s");
  ASSERT_FALSE(outcome.refused[0].empty());
  EXPECT_NEAR(outcome.refused[0].front().time, 10.0, 1.0 / 30);
  EXPECT_LT(outcome.refused[0].back().time, 10.0 + 0.5 + 1.0 / 30);
  EXPECT_EQ(guard.quarantines(0), 1);
  EXPECT_EQ(outcome.reasons[0].size(), 1u);
}

TEST(SensorClockGuard, RefusesParametersOutOfTheirBounds) {
  sf::SensorClockGuardParams params;
  params.tolerance = 0.0;
  EXPECT_NE(params.validationError().find("tolerance 0 s must be in (0, 60]"), std::string::npos);
  params = sf::SensorClockGuardParams();
  params.max_step_back = 0.5;
  EXPECT_NE(params.validationError().find("max_step_back 0.5 s"), std::string::npos);
  params = sf::SensorClockGuardParams();
  params.rejoin_after = NAN;
  EXPECT_FALSE(params.validationError().empty());
  EXPECT_THROW(sf::SensorClockGuard(0, sf::SensorClockGuardParams()), std::invalid_argument);
  EXPECT_THROW(sf::SensorClockGuard(3, params), std::invalid_argument);
}
