// CaptureThinner on hand-made arrivals: 30 Hz sensors of their own phases, one flooding at
// 2 kHz (each flooded capture stamped as it arrives, as a relay republishing one capture does).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "skeleton_fusion/core/capture_thinner.h"

namespace sf = skeleton_fusion::core;

namespace {

struct Capture {
  int sensor;
  double stamp;
  double arrival;
};

// Sensors 0..count-1 at `rates` Hz (phases a third of a period apart, 3 ms delay) from 0 to
// `duration`; sensor `flooder` sends at flood_rate instead from flood_start to flood_end.
std::vector<Capture> captures(const std::vector<double>& rates, double duration, int flooder = -1,
                              double flood_rate = 2000.0, double flood_start = 2.0,
                              double flood_end = 5.0) {
  std::vector<Capture> all;
  for (size_t sensor = 0; sensor < rates.size(); ++sensor) {
    const double period = 1.0 / rates[sensor];
    for (double t = sensor * 0.37 * period; t < duration; t += period) {
      if (static_cast<int>(sensor) == flooder && t >= flood_start && t < flood_end) continue;
      all.push_back({static_cast<int>(sensor), t, t + 0.003});
    }
  }
  if (flooder >= 0) {
    for (double t = flood_start; t < flood_end; t += 1.0 / flood_rate) all.push_back({flooder, t, t});
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const Capture& a, const Capture& b) { return a.arrival < b.arrival; });
  return all;
}

struct Kept {
  std::vector<std::vector<Capture>> kept;
  std::vector<long> offered;
};

Kept run(sf::CaptureThinner& thinner, const std::vector<Capture>& all, int sensors) {
  Kept result;
  result.kept.resize(sensors);
  result.offered.assign(sensors, 0);
  for (const Capture& capture : all) {
    ++result.offered[capture.sensor];
    if (thinner.admit(capture.sensor, capture.stamp, capture.arrival)) {
      result.kept[capture.sensor].push_back(capture);
    }
  }
  return result;
}

long countBetween(const std::vector<Capture>& captures, double from, double to) {
  return std::count_if(captures.begin(), captures.end(),
                       [&](const Capture& c) { return c.arrival >= from && c.arrival < to; });
}

}  // namespace

TEST(CaptureThinner, AFloodedSensorKeepsOneCapturePerInstantOfTheOthers) {
  sf::CaptureThinner thinner(3, sf::CaptureThinnerParams());
  const std::vector<Capture> all = captures({30, 30, 30}, 8.0, 2);
  const Kept result = run(thinner, all, 3);
  // The healthy sensors lose nothing.
  EXPECT_EQ(static_cast<long>(result.kept[0].size()), result.offered[0]);
  EXPECT_EQ(static_cast<long>(result.kept[1].size()), result.offered[1]);
  EXPECT_EQ(thinner.dropped(0), 0);
  EXPECT_EQ(thinner.dropped(1), 0);
  // The flood (6000 captures in 3 s): thinned from its 23rd capture on (its 15 healthy ones in
  // the window and 23 more make 38 / 0.5 s > 2.5 x 30 Hz), then one per instant of the others:
  // sensor 0's and 1's stamps interleave, the newest of either is the instant, and a capture
  // is kept only if none of its own is within 1/60 s before that instant: one per 1/30 s.
  const long flood_kept = countBetween(result.kept[2], 2.0, 5.0);
  EXPECT_GE(flood_kept, 23 + 85);
  EXPECT_LE(flood_kept, 23 + 91);
  EXPECT_EQ(thinner.dropped(2), result.offered[2] - static_cast<long>(result.kept[2].size()));
  EXPECT_GT(thinner.dropped(2), 5800);
  // Each capture kept once thinned lies within 1/60 s of a stamp of another sensor.
  for (const Capture& kept : result.kept[2]) {
    if (kept.arrival < 2.1 || kept.arrival >= 5.0) continue;
    double nearest = INFINITY;
    for (int other = 0; other < 2; ++other) {
      for (const Capture& capture : result.kept[other]) nearest = std::min(nearest, std::abs(capture.stamp - kept.stamp));
    }
    EXPECT_LE(nearest, 1.0 / 60 + 1e-9) << "kept at " << kept.stamp;
  }
  // Back at 30 Hz from 5 s: thinned until the flood has left the window (0.5 s), no longer.
  EXPECT_EQ(countBetween(result.kept[2], 5.6, 8.0), countBetween([&] {
              std::vector<Capture> offered;
              for (const Capture& c : all) if (c.sensor == 2) offered.push_back(c);
              return offered;
            }(), 5.6, 8.0));
  EXPECT_FALSE(thinner.thinned(2, 8.0));
  EXPECT_NEAR(thinner.limit(0), 75.0, 3.0);  // 2.5 x the fastest other (30 Hz), under 150
}

TEST(CaptureThinner, ThinnedIsTrueDuringTheFloodAndTheRateIsMeasured) {
  sf::CaptureThinner thinner(3, sf::CaptureThinnerParams());
  const std::vector<Capture> all = captures({30, 30, 30}, 8.0, 2);
  bool checked = false;
  for (const Capture& capture : all) {
    thinner.admit(capture.sensor, capture.stamp, capture.arrival);
    if (!checked && capture.arrival >= 4.0) {
      checked = true;
      EXPECT_TRUE(thinner.thinned(2, 4.0));
      EXPECT_FALSE(thinner.thinned(0, 4.0));
      EXPECT_NEAR(thinner.rate(2, 4.0), 2000.0, 10.0);
      EXPECT_NEAR(thinner.rate(0, 4.0), 30.0, 2.5);
    }
  }
  EXPECT_TRUE(checked);
  EXPECT_NEAR(thinner.rate(2, 10.0), 0.0, 1e-12);  // silent since 8 s
}

TEST(CaptureThinner, ASensorTwiceAsFastAsTheRigIsNotThinned) {
  // 60 Hz beside two at 30 Hz: under 2.5 x 30.
  sf::CaptureThinner thinner(3, sf::CaptureThinnerParams());
  const std::vector<Capture> all = captures({30, 30, 60}, 10.0);
  const Kept result = run(thinner, all, 3);
  for (int sensor = 0; sensor < 3; ++sensor) EXPECT_EQ(thinner.dropped(sensor), 0) << sensor;
}

TEST(CaptureThinner, AOneSensorRigIsHeldToTheDeclaredRate) {
  sf::CaptureThinnerParams params;
  params.max_rate = 45.0;
  sf::CaptureThinner thinner(1, params);
  const Kept result = run(thinner, captures({30}, 8.0, 0), 1);
  // Before and after: all of its 30 Hz. During: at most one per 1/45 s of stamps, after the
  // 4.5 captures of 0.1 s that are not yet over the rate.
  EXPECT_EQ(countBetween(result.kept[0], 0.0, 2.0), 60);
  const long flood_kept = countBetween(result.kept[0], 2.0, 5.0);
  EXPECT_GE(flood_kept, 3 * 45 - 5);
  EXPECT_LE(flood_kept, 3 * 45 + 25);
  for (size_t k = 1; k < result.kept[0].size(); ++k) {
    const Capture& a = result.kept[0][k - 1];
    const Capture& b = result.kept[0][k];
    if (a.arrival >= 2.2 && b.arrival < 5.0) EXPECT_GE(b.stamp - a.stamp, 1.0 / 45 - 1e-9);
  }
  EXPECT_EQ(countBetween(result.kept[0], 5.6, 8.0), 72);
}

TEST(CaptureThinner, NoBoundAtAllWithoutMaxRateAndOtherSensors) {
  sf::CaptureThinnerParams params;
  params.max_rate = 0.0;
  sf::CaptureThinner thinner(1, params);
  const Kept result = run(thinner, captures({30}, 4.0, 0, 500.0, 1.0, 2.0), 1);
  EXPECT_EQ(thinner.dropped(0), 0);
  EXPECT_EQ(static_cast<long>(result.kept[0].size()), result.offered[0]);
}

TEST(CaptureThinner, RefusesParametersOutOfTheirBounds) {
  sf::CaptureThinnerParams params;
  params.max_rate = -1.0;
  EXPECT_NE(params.validationError().find("max_rate -1 captures/s must be in [0, 10000]"), std::string::npos);
  params = sf::CaptureThinnerParams();
  params.rig_factor = 0.5;
  EXPECT_NE(params.validationError().find("rig_factor 0.5"), std::string::npos);
  params = sf::CaptureThinnerParams();
  params.min_span = 1.0;
  EXPECT_NE(params.validationError().find("min_span 1 s"), std::string::npos);
  EXPECT_THROW(sf::CaptureThinner(0, sf::CaptureThinnerParams()), std::invalid_argument);
  EXPECT_THROW(sf::CaptureThinner(2, params), std::invalid_argument);
}
