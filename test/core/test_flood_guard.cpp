#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "skeleton_fusion/core/flood_guard.h"

namespace sf = skeleton_fusion::core;

namespace {

sf::FloodGuardParams params(double max_rate = 450.0) {
  sf::FloodGuardParams p;
  p.max_rate = max_rate;
  p.window = 0.5;
  p.pause = 2.0;
  return p;
}

}  // namespace

TEST(FloodGuard, StopsOnlyTheSensorFasterThanTheLimitAndResumesItAfterThePause) {
  sf::FloodGuard guard(3, params());
  EXPECT_TRUE(guard.check(0.0).stop.empty());  // starts every window
  guard.count(0, 100);  // 100 in 0.5 s: 200 /s
  guard.count(1, 300);  // 600 /s
  guard.count(2, 225);  // 450 /s: at the limit, not over it
  const sf::FloodGuard::Decisions first = guard.check(0.5);
  ASSERT_EQ(first.stop.size(), 1u);
  EXPECT_EQ(first.stop[0].sensor, 1);
  EXPECT_DOUBLE_EQ(first.stop[0].rate, 600.0);
  EXPECT_TRUE(first.resume.empty());
  EXPECT_TRUE(guard.paused(1));
  EXPECT_FALSE(guard.paused(0));
  EXPECT_FALSE(guard.paused(2));
  EXPECT_DOUBLE_EQ(guard.lastRate(0), 200.0);
  EXPECT_DOUBLE_EQ(guard.lastRate(2), 450.0);

  // Paused until 2.5: what still comes meanwhile is not held against it.
  guard.count(1, 5000);
  const sf::FloodGuard::Decisions during = guard.check(2.4);
  EXPECT_TRUE(during.stop.empty());
  EXPECT_TRUE(during.resume.empty());
  const sf::FloodGuard::Decisions after = guard.check(2.5);
  ASSERT_EQ(after.resume.size(), 1u);
  EXPECT_EQ(after.resume[0], 1);
  EXPECT_FALSE(guard.paused(1));
  // Judged afresh from 2.5: 100 messages by 3.0 is 200 /s.
  guard.count(1, 100);
  EXPECT_TRUE(guard.check(3.0).stop.empty());
  EXPECT_DOUBLE_EQ(guard.lastRate(1), 200.0);
  EXPECT_EQ(guard.stops(1), 1);
  EXPECT_EQ(guard.stops(0), 0);
}

TEST(FloodGuard, RateIsTheMeanOverAtLeastOneWindow) {
  sf::FloodGuard guard(1, params());
  guard.check(10.0);
  EXPECT_TRUE(std::isnan(guard.lastRate(0)));
  guard.count(0, 200);
  // 0.3 s is shorter than the window: not judged yet, although 200 in 0.3 s is 667 /s.
  EXPECT_TRUE(guard.check(10.3).stop.empty());
  EXPECT_TRUE(std::isnan(guard.lastRate(0)));
  guard.count(0, 40);
  // 240 over 0.6 s is 400 /s: below the limit.
  EXPECT_TRUE(guard.check(10.6).stop.empty());
  EXPECT_DOUBLE_EQ(guard.lastRate(0), 400.0);
  guard.count(0, 300);  // 300 over the next 0.5 s: 600 /s
  EXPECT_EQ(guard.check(11.1).stop.size(), 1u);
}

TEST(FloodGuard, ZeroMaxRateNeverStopsASensor) {
  sf::FloodGuard guard(1, params(0.0));
  guard.check(0.0);
  guard.count(0, 1000000);
  EXPECT_TRUE(guard.check(1.0).stop.empty());
  EXPECT_DOUBLE_EQ(guard.lastRate(0), 1e6);
}

TEST(FloodGuard, BadParametersAreRefusedByName) {
  EXPECT_THROW(sf::FloodGuard(0, params()), std::invalid_argument);
  sf::FloodGuardParams bad = params(-1.0);
  try {
    sf::FloodGuard guard(1, bad);
    FAIL() << "a negative max_rate was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("max_rate -1"), std::string::npos) << error.what();
  }
  bad = params();
  bad.window = 0.0;
  EXPECT_THROW(sf::FloodGuard(1, bad), std::invalid_argument);
  bad = params();
  bad.pause = NAN;
  EXPECT_THROW(sf::FloodGuard(1, bad), std::invalid_argument);
}
