#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "skeleton_fusion/driver/device_clock.h"

using namespace skeleton_fusion::driver;

namespace {

constexpr unsigned kSeed = 4711;
constexpr uint64_t kFramePeriodUs = 33333;
constexpr double kHostStart = 1.7e9;  // s, host clock (epoch seconds) when the device stamp is
constexpr uint64_t kDeviceStartUs = 3ull * 86400 * 1000000;  // 3 days of device uptime
// The median transport delay of the delays below: half the frames have less, i.e. a fraction
// 0.5 / 0.9 of the 0..20 ms range of the on-time ones.
constexpr double kMedianDelay = 0.020 * 0.5 / 0.9;

// Scheduling delays from capture to reception: 0..20 ms, or 100 ms for 10 % of the frames.
class Delays {
 public:
  Delays() : random_(kSeed) { std::printf("random seed %u\n", kSeed); }
  double next() {
    if (late_(random_)) return 0.100;
    return on_time_(random_);
  }

 private:
  std::mt19937 random_;
  std::bernoulli_distribution late_{0.1};
  std::uniform_real_distribution<double> on_time_{0.0, 0.020};
};

// Stamp errors (mapped minus capture time, s) of `frames` frames, the window's filling excluded.
struct ErrorStats {
  std::vector<double> errors;
  double mean() const {
    double sum = 0;
    for (double e : errors) sum += e;
    return sum / errors.size();
  }
  double stddev() const {
    const double m = mean();
    double sum = 0;
    for (double e : errors) sum += (e - m) * (e - m);
    return std::sqrt(sum / errors.size());
  }
  double min() const { return *std::min_element(errors.begin(), errors.end()); }
  double max() const { return *std::max_element(errors.begin(), errors.end()); }
  double fractionWithin(double bound) const {
    int within = 0;
    for (double e : errors) within += std::abs(e) <= bound;
    return static_cast<double>(within) / errors.size();
  }
};

// Frames k = first..first+count-1 of a device whose clock reads device_start_us at host time
// host_start; the errors of those at or after record_from.
ErrorStats run(DeviceClockMapper& mapper, Delays& delays, uint64_t device_start_us,
               double host_start, int count, int record_from) {
  ErrorStats stats;
  for (int k = 0; k < count; ++k) {
    const uint64_t device_us = device_start_us + k * kFramePeriodUs;
    const double capture = host_start + k * (kFramePeriodUs * 1e-6);
    const double mapped = mapper.toHost(device_us, capture + delays.next());
    if (k >= record_from) stats.errors.push_back(mapped - capture);
  }
  return stats;
}

}  // namespace

TEST(DeviceClockMapper, WithoutDelaysTheCaptureTimeIsRecoveredFromTheFirstFrame) {
  DeviceClockMapper mapper;
  EXPECT_EQ(mapper.currentOffset(), 0.0);
  EXPECT_EQ(mapper.windowFill(), 0);
  for (int k = 0; k < 50; ++k) {
    const uint64_t device_us = kDeviceStartUs + k * kFramePeriodUs;
    const double capture = kHostStart + k * (kFramePeriodUs * 1e-6);
    EXPECT_NEAR(mapper.toHost(device_us, capture), capture, 1e-6);
  }
  EXPECT_EQ(mapper.windowFill(), 31);
  EXPECT_NEAR(mapper.currentOffset(), kHostStart - kDeviceStartUs * 1e-6, 1e-6);
  EXPECT_EQ(mapper.resets(), 0);
}

TEST(DeviceClockMapper, TheMedianIgnoresLateFramesAndKeepsTheMedianDelay) {
  DeviceClockMapper mapper;
  Delays delays;
  const ErrorStats stats = run(mapper, delays, kDeviceStartUs, kHostStart, 2000, 31);
  std::printf("median: stamp error mean %.2f ms, std %.2f ms, range %.2f..%.2f ms\n",
              stats.mean() * 1e3, stats.stddev() * 1e3, stats.min() * 1e3, stats.max() * 1e3);
  // The 100 ms frames never reach the stamps (a mean of the offsets would be 19 ms late) ...
  EXPECT_GE(stats.min(), 0.0);
  EXPECT_LE(stats.max(), 0.020);
  // ... which carry the median delay, 11.1 ms, with a small fraction of the delays' jitter.
  EXPECT_NEAR(stats.mean(), kMedianDelay, 0.002);
  EXPECT_LT(stats.stddev(), 0.003);
  EXPECT_EQ(mapper.resets(), 0);
}

TEST(DeviceClockMapper, TheWindowMinimumTracksTheCaptureTime) {
  DeviceClockMapperParams params;
  params.offset_quantile = 0.0;
  DeviceClockMapper mapper(params);
  Delays delays;
  const ErrorStats stats = run(mapper, delays, kDeviceStartUs, kHostStart, 2000, 31);
  std::printf("minimum: stamp error mean %.2f ms, within 2 ms %.1f %%, max %.2f ms\n",
              stats.mean() * 1e3, stats.fractionWithin(0.002) * 100, stats.max() * 1e3);
  EXPECT_GE(stats.min(), 0.0);  // never earlier than the capture
  EXPECT_LT(stats.mean(), 0.0015);
  EXPECT_GE(stats.fractionWithin(0.002), 0.9);
  EXPECT_LT(stats.max(), 0.008);
}

TEST(DeviceClockMapper, ADeviceClockGoingBackResetsOnceAndConvergesAgain) {
  DeviceClockMapper mapper;
  Delays delays;
  run(mapper, delays, kDeviceStartUs, kHostStart, 100, 0);
  EXPECT_EQ(mapper.resets(), 0);
  // The device is reopened 10 s later: its clock starts again near zero.
  const double reopened_at = kHostStart + 100 * kFramePeriodUs * 1e-6 + 10.0;
  const ErrorStats after = run(mapper, delays, 1000, reopened_at, 500, 0);
  EXPECT_EQ(mapper.resets(), 1);
  // From the reset on, the stamps are only as late as the frames in the window ...
  EXPECT_GE(after.min(), 0.0);
  EXPECT_LE(after.max(), 0.100 + 1e-9);
  // ... and once it has filled, back to the median delay.
  ErrorStats filled;
  filled.errors.assign(after.errors.begin() + 31, after.errors.end());
  EXPECT_LE(filled.max(), 0.020);
  EXPECT_NEAR(filled.mean(), kMedianDelay, 0.002);
}

TEST(DeviceClockMapper, ADeviceClockGoingBackLessThanTheThresholdResetsToo) {
  DeviceClockMapper mapper;
  Delays delays;
  run(mapper, delays, kDeviceStartUs, kHostStart, 100, 0);
  // Stamps 0.2 s back: the offset moves by less than reset_threshold_s, but the clock went back.
  const uint64_t device_back = kDeviceStartUs + 100 * kFramePeriodUs - 200000;
  const double host_now = kHostStart + 100 * kFramePeriodUs * 1e-6;
  const ErrorStats after = run(mapper, delays, device_back, host_now, 100, 31);
  EXPECT_EQ(mapper.resets(), 1);
  EXPECT_GE(after.min(), 0.0);
  EXPECT_LE(after.max(), 0.020);
}

TEST(DeviceClockMapper, AJumpOfTheOffsetResetsOnceAndConvergesAgain) {
  DeviceClockMapper mapper;
  Delays delays;
  run(mapper, delays, kDeviceStartUs, kHostStart, 100, 0);
  // The host clock is stepped by 3 s (the device clock runs on): the offset jumps.
  const uint64_t device_now = kDeviceStartUs + 100 * kFramePeriodUs;
  const double host_now = kHostStart + 100 * kFramePeriodUs * 1e-6 + 3.0;
  const ErrorStats after = run(mapper, delays, device_now, host_now, 200, 31);
  EXPECT_EQ(mapper.resets(), 1);
  EXPECT_GE(after.min(), 0.0);
  EXPECT_LE(after.max(), 0.020);
}

TEST(DeviceClockMapper, DelaysBelowTheThresholdDoNotResetAndAStallBeyondResetsTwice) {
  DeviceClockMapper mapper;
  uint64_t device_us = kDeviceStartUs;
  double capture = kHostStart;
  auto frame = [&](double delay) {
    device_us += kFramePeriodUs;
    capture += kFramePeriodUs * 1e-6;
    return mapper.toHost(device_us, capture + delay) - capture;
  };
  for (int k = 0; k < 40; ++k) frame(0.005);
  EXPECT_NEAR(frame(0.45), 0.005, 1e-6);  // one frame 0.45 s late: outvoted
  EXPECT_EQ(mapper.resets(), 0);
  // 0.6 s late: taken for a jump, and the next, on time, for a jump back.
  EXPECT_NEAR(frame(0.6), 0.6, 1e-6);
  EXPECT_EQ(mapper.resets(), 1);
  EXPECT_NEAR(frame(0.005), 0.005, 1e-6);
  EXPECT_EQ(mapper.resets(), 2);
  EXPECT_EQ(mapper.windowFill(), 1);
}

TEST(DeviceClockMapper, TheMedianOfAnEvenCountIsTheMeanOfTheTwoMiddleOffsets) {
  DeviceClockMapperParams params;
  params.window_size = 4;
  DeviceClockMapper mapper(params);
  const double offsets[] = {1.0, 1.3, 1.1, 1.25, 1.4};
  const double medians[] = {1.0, 1.15, 1.1, 1.175, 1.275};  // the last without the first 1.0
  for (int k = 0; k < 5; ++k) {
    const uint64_t device_us = 1000000 + k * kFramePeriodUs;
    const double device_s = device_us * 1e-6;
    const double mapped = mapper.toHost(device_us, device_s + offsets[k]);
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_NEAR(mapper.currentOffset(), medians[k], 1e-12);
    EXPECT_NEAR(mapped, device_s + medians[k], 1e-12);
  }
  EXPECT_EQ(mapper.windowFill(), 4);
}

TEST(DeviceClockMapper, ANonFiniteReceiveTimeIsNotRecorded) {
  DeviceClockMapper mapper;
  mapper.toHost(2000000, 12.0);  // offset 10 s
  EXPECT_NEAR(mapper.toHost(3000000, std::numeric_limits<double>::quiet_NaN()), 13.0, 1e-12);
  EXPECT_EQ(mapper.windowFill(), 1);
  EXPECT_EQ(mapper.resets(), 0);
}

TEST(DeviceClockMapper, ClearForgetsWithoutCountingAReset) {
  DeviceClockMapper mapper;
  mapper.toHost(2000000, 12.0);
  mapper.clear();
  EXPECT_EQ(mapper.windowFill(), 0);
  EXPECT_NEAR(mapper.toHost(1000, 500.0), 500.0, 1e-12);  // back in time, yet no reset
  EXPECT_EQ(mapper.resets(), 0);
}

TEST(DeviceClockMapperParams, InvalidValuesNameTheKeyAndTheValue) {
  EXPECT_EQ(DeviceClockMapperParams().validationError(), "");
  DeviceClockMapperParams params;
  params.window_size = 0;
  EXPECT_NE(params.validationError().find("window_size 0"), std::string::npos);
  params = DeviceClockMapperParams();
  params.reset_threshold_s = -0.5;
  EXPECT_NE(params.validationError().find("reset_threshold_s -0.5"), std::string::npos);
  params = DeviceClockMapperParams();
  params.offset_quantile = 1.5;
  EXPECT_NE(params.validationError().find("offset_quantile 1.5"), std::string::npos);
  try {
    DeviceClockMapper mapper(params);
    ADD_FAILURE() << "accepted offset_quantile 1.5";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("offset_quantile 1.5"), std::string::npos);
  }
}
