#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "skeleton_fusion/core/frame_grouper.h"

using namespace skeleton_fusion::core;

namespace {

struct TestFrame {
  int sensor = -1;
  int index = -1;  // capture number of that sensor
  double stamp = 0.0;
  double arrival = 0.0;
  std::unique_ptr<int> payload;  // move-only: the grouper must never copy a frame
};
using Grouper = FrameGrouper<TestFrame>;

struct Capture {
  int sensor;
  int index;
  double stamp;
  double arrival;
};

struct Emitted {
  Grouper::Group group;
  double emitted_at;
};

constexpr double kPeriod = 1.0 / 30.0;
constexpr double kTimerStep = 0.01;  // the caller's poll timer

// A free-running sensor: capture k at true time phase + k * period, stamped on its own clock
// (+ offset, with stamp jitter), arriving latency later (with arrival jitter).
void addSensor(std::vector<Capture>* captures, int sensor, int count, double period,
               double phase, double offset, double latency, std::mt19937* random,
               double stamp_jitter = 0.0003, double arrival_jitter = 0.001) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < count; ++k) {
    const double truth = phase + k * period;
    const double stamp = truth + offset + stamp_jitter * unit(*random);
    const double arrival = truth + latency + arrival_jitter * (1.0 + unit(*random));
    captures->push_back({sensor, k, stamp, arrival});
  }
}

void sortByArrival(std::vector<Capture>* captures) {
  std::stable_sort(captures->begin(), captures->end(),
                   [](const Capture& a, const Capture& b) { return a.arrival < b.arrival; });
}

void collect(Grouper* grouper, double now, std::vector<Emitted>* out) {
  for (Grouper::Group& group : grouper->poll(now)) out->push_back({std::move(group), now});
}

// Feeds the captures in the given order, polling after each add and on a 100 Hz timer in
// between, then on the timer until `end`.
std::vector<Emitted> run(Grouper* grouper, const std::vector<Capture>& captures, double end) {
  std::vector<Emitted> out;
  double previous = captures.empty() ? 0.0 : captures.front().arrival;
  for (const Capture& capture : captures) {
    for (double tick = previous + kTimerStep; tick < capture.arrival; tick += kTimerStep) {
      collect(grouper, tick, &out);
    }
    previous = capture.arrival;
    TestFrame frame{capture.sensor, capture.index, capture.stamp, capture.arrival,
                    std::make_unique<int>(capture.index)};
    grouper->add(capture.sensor, capture.stamp, std::move(frame), capture.arrival);
    EXPECT_LE(grouper->openGroups(), grouper->params().max_pending);
    collect(grouper, capture.arrival, &out);
  }
  for (double tick = previous + kTimerStep; tick <= end; tick += kTimerStep) {
    collect(grouper, tick, &out);
  }
  return out;
}

// What every output must satisfy: stamps strictly increasing (per segment between resets),
// one member per sensor sorted by sensor, members within the window of the group's stamp
// (its earliest), frames intact; and every frame added is accounted for exactly once.
// `window_bound`: the widest the window was (0: the grouper's window now).
void expectWellFormed(const std::vector<Emitted>& emitted, const Grouper& grouper,
                      size_t frames_added, int allowed_stamp_decreases = 0,
                      double window_bound = 0.0) {
  const double window = window_bound > 0.0 ? window_bound : grouper.syncWindow();
  int decreases = 0;
  size_t members = 0;
  for (size_t g = 0; g < emitted.size(); ++g) {
    const Grouper::Group& group = emitted[g].group;
    if (g > 0 && group.stamp <= emitted[g - 1].group.stamp) ++decreases;
    ASSERT_FALSE(group.members.empty()) << "group " << g;
    for (size_t m = 0; m < group.members.size(); ++m) {
      const auto& [sensor, frame] = group.members[m];
      if (m > 0) {
        EXPECT_LT(group.members[m - 1].first, sensor) << "group " << g;
      }
      EXPECT_EQ(frame.sensor, sensor);
      ASSERT_TRUE(frame.payload);
      EXPECT_EQ(*frame.payload, frame.index);
      EXPECT_GE(frame.stamp, group.stamp) << "group " << g;
      EXPECT_LE(frame.stamp - group.stamp, window + 1e-12) << "group " << g;
    }
    members += group.members.size();
  }
  EXPECT_EQ(decreases, allowed_stamp_decreases);
  const Grouper::Stats& stats = grouper.stats();
  EXPECT_EQ(static_cast<long>(emitted.size()),
            stats.complete_groups + stats.partial_groups - stats.dropped_unpolled);
  EXPECT_EQ(grouper.openGroups(), 0u);
  EXPECT_EQ(members + stats.late_frames + stats.replaced_duplicates + stats.dropped_invalid,
            frames_added)
      << "frames lost or duplicated (no reset or unpolled drop expected here)";
}

double latestArrival(const Grouper::Group& group) {
  double latest = -std::numeric_limits<double>::infinity();
  for (const auto& member : group.members) latest = std::max(latest, member.second.arrival);
  return latest;
}

double earliestArrival(const Grouper::Group& group) {
  double earliest = std::numeric_limits<double>::infinity();
  for (const auto& member : group.members) earliest = std::min(earliest, member.second.arrival);
  return earliest;
}

}  // namespace

TEST(FrameGrouper, ThreeSensorsWithPhasesAndClockOffsetsGiveCompleteGroups) {
  const unsigned seed = 42;
  std::mt19937 random(seed);
  std::vector<Capture> captures;
  const int frames = 300;
  addSensor(&captures, 0, frames, kPeriod, 0.000, +0.002, 0.006, &random);
  addSensor(&captures, 1, frames, kPeriod, 0.004, -0.003, 0.011, &random);
  addSensor(&captures, 2, frames, kPeriod, 0.009, +0.001, 0.004, &random);
  sortByArrival(&captures);
  Grouper grouper(3, Grouper::Params());
  const std::vector<Emitted> emitted = run(&grouper, captures, captures.back().arrival + 0.2);

  expectWellFormed(emitted, grouper, captures.size());
  ASSERT_EQ(emitted.size(), static_cast<size_t>(frames)) << "seed " << seed;
  for (size_t g = 0; g < emitted.size(); ++g) {
    const Grouper::Group& group = emitted[g].group;
    EXPECT_TRUE(group.complete) << "group " << g;
    ASSERT_EQ(group.members.size(), 3u) << "group " << g;
    for (const auto& member : group.members) EXPECT_EQ(member.second.index, static_cast<int>(g));
    // Out as soon as its last frame arrived: no waiting.
    EXPECT_DOUBLE_EQ(emitted[g].emitted_at, latestArrival(group)) << "group " << g;
    EXPECT_DOUBLE_EQ(group.last_arrival, latestArrival(group)) << "group " << g;
  }
  EXPECT_EQ(grouper.stats().complete_groups, frames);
  EXPECT_EQ(grouper.stats().partial_groups, 0);
  EXPECT_EQ(grouper.stats().late_frames, 0);
  EXPECT_EQ(grouper.stats().replaced_duplicates, 0);
}

// Free-running sensors capture at any phase of the period. Phases spread over 22 ms (three
// sensors) or 27 ms (ten) of a 33 ms period all fit the measured window (the phases' arc plus
// 4 ms, at most 90 % of the period); the fixed half period splits every instant.
TEST(FrameGrouper, PhasesAcrossMostOfThePeriodGiveCompleteGroups) {
  struct Rig {
    int sensors;
    double phase_step;  // s between consecutive sensors' phases
    double window;      // s, expected
  };
  for (const Rig rig : {Rig{3, 0.011, 0.022 + 0.004}, Rig{10, 0.003, 0.9 * kPeriod}}) {
    SCOPED_TRACE(std::to_string(rig.sensors) + " sensors");
    const unsigned seed = 7;
    std::mt19937 random(seed);
    std::vector<Capture> captures;
    const int frames = 200;
    for (int sensor = 0; sensor < rig.sensors; ++sensor) {
      addSensor(&captures, sensor, frames, kPeriod, sensor * rig.phase_step, 0.0, 0.004, &random);
    }
    sortByArrival(&captures);
    Grouper measured(rig.sensors, Grouper::Params());
    const std::vector<Emitted> emitted = run(&measured, captures, captures.back().arrival + 0.2);
    expectWellFormed(emitted, measured, captures.size());
    EXPECT_NEAR(measured.syncWindow(), rig.window, 0.001);
    ASSERT_EQ(emitted.size(), static_cast<size_t>(frames));
    for (size_t g = 0; g < emitted.size(); ++g) {
      EXPECT_TRUE(emitted[g].group.complete) << "group " << g;
      ASSERT_EQ(emitted[g].group.members.size(), static_cast<size_t>(rig.sensors)) << "group " << g;
      for (const auto& member : emitted[g].group.members) {
        EXPECT_EQ(member.second.index, static_cast<int>(g));
      }
      EXPECT_DOUBLE_EQ(emitted[g].emitted_at, latestArrival(emitted[g].group)) << "group " << g;
    }

    Grouper::Params half_period;
    half_period.sync_window = kPeriod / 2;
    Grouper fixed(rig.sensors, half_period);
    run(&fixed, captures, captures.back().arrival + 0.2);
    EXPECT_EQ(fixed.stats().complete_groups, 0) << "the fixed half period splits every instant";
    EXPECT_GT(fixed.stats().partial_groups, frames * 3 / 2 - 1);  // measured: 300 and 360
  }
}

// Phases 0, 5 and 25 ms: the tightest grouping is each sensor 2's frame with the next frames of
// sensors 0 and 1 (13.3 ms apart), not the frames of one period's count (25 ms apart), which
// a window of 90 % of the period would allow and the first frames would set.
TEST(FrameGrouper, GroupsAreTheTightestThePhasesAllow) {
  std::mt19937 random(4);
  std::vector<Capture> captures;
  const int frames = 200;
  const double phases[] = {0.0, 0.005, 0.025};
  for (int sensor = 0; sensor < 3; ++sensor) {
    addSensor(&captures, sensor, frames, kPeriod, phases[sensor], 0.0, 0.004, &random);
  }
  sortByArrival(&captures);
  Grouper grouper(3, Grouper::Params());
  const std::vector<Emitted> emitted = run(&grouper, captures, captures.back().arrival + 0.2);
  expectWellFormed(emitted, grouper, captures.size());
  EXPECT_NEAR(grouper.syncWindow(), kPeriod - 0.020 + 0.004, 0.001);
  // The first instant goes out partial, the last sensor 2's frame alone: 201 groups.
  ASSERT_EQ(emitted.size(), static_cast<size_t>(frames + 1));
  for (size_t g = 1; g + 1 < emitted.size(); ++g) {
    const Grouper::Group& group = emitted[g].group;
    EXPECT_TRUE(group.complete) << "group " << g;
    ASSERT_EQ(group.members.size(), 3u) << "group " << g;
    EXPECT_EQ(group.members[0].second.index, static_cast<int>(g));      // sensor 0's next frame
    EXPECT_EQ(group.members[2].second.index, static_cast<int>(g) - 1);  // with sensor 2's
    EXPECT_NEAR(group.members[1].second.stamp - group.stamp, kPeriod - 0.020, 0.001) << "group " << g;
  }
}

// The window's cap follows the rig's rate (the lower median of the sensors' periods: of two,
// the faster's), and its arc the phases modulo that period; a flood's intervals and a pause
// are no periods.
TEST(FrameGrouper, MeasuredWindowFollowsTheRigsRateAndIgnoresFloodsAndGaps) {
  struct Rig {
    std::vector<double> periods, phases;
    double window;  // s, expected
  };
  const std::vector<double> twenty_hertz(10, 0.05), every_5ms = {0.0,   0.005, 0.010, 0.015, 0.020,
                                                                  0.025, 0.030, 0.035, 0.040, 0.045};
  for (const Rig& rig : {Rig{twenty_hertz, every_5ms, 0.9 * 0.05},  // the arc (45 ms) + 4 ms, capped
                         Rig{{kPeriod, kPeriod / 2}, {0.0, 0.005}, 0.005 + 0.004},
                         Rig{{kPeriod / 2, kPeriod / 2, 2 * kPeriod, 2 * kPeriod},
                             {0.0, 0.002, 0.004, 0.006}, 0.006 + 0.004}}) {
    SCOPED_TRACE(std::to_string(rig.periods.size()) + " sensors, the first at " +
                 std::to_string(rig.periods[0]) + " s");
    std::mt19937 random(5);
    std::vector<Capture> captures;
    for (size_t sensor = 0; sensor < rig.periods.size(); ++sensor) {
      addSensor(&captures, static_cast<int>(sensor), static_cast<int>(3.0 / rig.periods[sensor]),
                rig.periods[sensor], rig.phases[sensor], 0.0, 0.005, &random);
    }
    sortByArrival(&captures);
    Grouper grouper(static_cast<int>(rig.periods.size()), Grouper::Params());
    const std::vector<Emitted> emitted = run(&grouper, captures, captures.back().arrival + 0.2);
    expectWellFormed(emitted, grouper, captures.size(), 0, 0.9 * 2 * kPeriod);
    EXPECT_NEAR(grouper.syncWindow(), rig.window, 0.0008);
  }

  // Three sensors at 30 Hz, phases 0, 3 and 6 ms; then sensor 2 floods (frames 0.5 ms apart)
  // for 0.1 s, goes silent for 2 s, and comes back at 30 Hz.
  std::mt19937 random(9);
  std::vector<Capture> captures;
  for (int sensor = 0; sensor < 3; ++sensor) {
    addSensor(&captures, sensor, 300, kPeriod, 0.003 * sensor, 0.0, 0.005, &random);
  }
  captures.erase(std::remove_if(captures.begin(), captures.end(), [](const Capture& capture) {
                   return capture.sensor == 2 && capture.stamp > 3.0 && capture.stamp < 5.2;
                 }), captures.end());
  for (int k = 0; k < 200; ++k) {
    const double stamp = 3.0 + 0.0005 * k;
    captures.push_back({2, 1000 + k, stamp, stamp + 0.002});
  }
  sortByArrival(&captures);
  Grouper grouper(3, Grouper::Params());
  std::vector<Emitted> out;
  double widest = 0.0, narrowest = 1.0;
  double previous = captures.front().arrival;
  for (const Capture& capture : captures) {
    for (double tick = previous + kTimerStep; tick < capture.arrival; tick += kTimerStep) {
      collect(&grouper, tick, &out);
    }
    previous = capture.arrival;
    grouper.add(capture.sensor, capture.stamp,
                TestFrame{capture.sensor, capture.index, capture.stamp, capture.arrival,
                          std::make_unique<int>(capture.index)},
                capture.arrival);
    collect(&grouper, capture.arrival, &out);
    if (capture.stamp > 0.2) {  // once each sensor has its three intervals
      widest = std::max(widest, grouper.syncWindow());
      narrowest = std::min(narrowest, grouper.syncWindow());
    }
  }
  // The flood's stamps sweep every phase (a wider window for a while), but its intervals never
  // make a period: the window is never below the arc of sensors 0 and 1 (sensor 2 silent),
  // nor above 90 % of 1/30 s.
  EXPECT_GT(narrowest, 0.003 + 0.004 - 0.0008);
  EXPECT_LT(widest, 0.9 * kPeriod + 0.0005);
  EXPECT_NEAR(grouper.syncWindow(), 0.006 + 0.004, 0.0008) << "after the flood and the pause";
}

// An Xtion drops a frame now and then (USB): a group missing one goes out once that frame is
// overdue on its sensor's cadence (due_margin after its usual arrival), not after max_wait,
// and every frame that does come is grouped.
TEST(FrameGrouper, ALostFrameCostsItsDueTimeNotMaxWait) {
  std::mt19937 random(12);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Capture> all, captures;
  const int frames = 600;
  addSensor(&all, 0, frames, kPeriod, 0.000, 0.0, 0.005, &random);
  addSensor(&all, 1, frames, kPeriod, 0.004, 0.0, 0.006, &random);
  addSensor(&all, 2, frames, kPeriod, 0.012, 0.0, 0.008, &random);
  std::vector<bool> lost(frames, false);  // sensor 2's, one in 20 after its first second
  for (const Capture& capture : all) {
    const bool drop = capture.sensor == 2 && capture.index > 30 && unit(random) < 0.05;
    if (drop) lost[capture.index] = true;
    if (!drop) captures.push_back(capture);
  }
  sortByArrival(&captures);
  Grouper::Params params;
  Grouper grouper(3, params);
  const std::vector<Emitted> emitted = run(&grouper, captures, captures.back().arrival + 0.2);
  expectWellFormed(emitted, grouper, captures.size());
  ASSERT_EQ(emitted.size(), static_cast<size_t>(frames)) << "one group per instant";
  EXPECT_EQ(grouper.stats().late_frames, 0);
  EXPECT_EQ(grouper.stats().replaced_duplicates, 0);
  int without = 0;
  for (size_t g = 0; g < emitted.size(); ++g) {
    const Grouper::Group& group = emitted[g].group;
    const double waited = emitted[g].emitted_at - earliestArrival(group);
    if (!lost[g]) {
      EXPECT_TRUE(group.complete) << "group " << g;
      continue;
    }
    ++without;
    EXPECT_EQ(group.members.size(), 2u) << "group " << g;
    // Sensor 2's frame was due 12 ms after sensor 0's stamp, 8-10 ms on the way: it is given
    // due_margin more, then the group goes (at the next poll: a 10 ms timer here).
    const double due = 0.012 + 0.009 - 0.006;  // after sensor 0's arrival
    EXPECT_GE(waited, due + params.due_margin - 0.003) << "group " << g;
    EXPECT_LE(waited, due + params.due_margin + 0.003 + kTimerStep) << "group " << g;
    EXPECT_LT(waited, params.max_wait - 0.005) << "group " << g;
  }
  EXPECT_GT(without, 15);
}

TEST(FrameGrouper, SilentSensorIsWaitedForThenGoneThenWaitedForAgain) {
  const unsigned seed = 3;
  std::mt19937 random(seed);
  std::vector<Capture> captures;
  const int frames = 180;  // 6 s
  addSensor(&captures, 0, frames, kPeriod, 0.000, 0.0, 0.005, &random);
  addSensor(&captures, 1, frames, kPeriod, 0.004, 0.0, 0.005, &random);
  std::vector<Capture> third;
  addSensor(&third, 2, frames, kPeriod, 0.009, 0.0, 0.005, &random);
  for (const Capture& capture : third) {
    if (capture.stamp < 2.0 || capture.stamp >= 4.0) captures.push_back(capture);  // 2 s off
  }
  sortByArrival(&captures);
  Grouper::Params params;
  Grouper grouper(3, params);
  const std::vector<Emitted> emitted = run(&grouper, captures, captures.back().arrival + 0.2);

  expectWellFormed(emitted, grouper, captures.size());
  EXPECT_EQ(emitted.size(), static_cast<size_t>(frames)) << "one group per instant";
  double previous_emission = 0.0;
  for (size_t g = 0; g < emitted.size(); ++g) {
    const Grouper::Group& group = emitted[g].group;
    const double waited = emitted[g].emitted_at - earliestArrival(group);
    EXPECT_LT(emitted[g].emitted_at - previous_emission, 0.1) << "output stalled at " << g;
    previous_emission = emitted[g].emitted_at;
    if (group.stamp < 1.99 || group.stamp > 4.05) {
      EXPECT_TRUE(group.complete) << "stamp " << group.stamp;
      EXPECT_EQ(group.members.size(), 3u) << "stamp " << group.stamp;
    } else if (group.stamp > 2.0 && group.stamp < 2.9) {
      // Sensor 2 not gone yet: waited for until its frame is overdue (its phase 9 ms, its
      // delay 5-7 ms and due_margin 15 ms after sensor 0's frame, which arrived 5-7 ms after
      // its stamp; plus a timer step), not max_wait. Silent for over max_period (0.5 s), its
      // phase leaves the measured window, and with it the groups it could join: not waited for.
      EXPECT_FALSE(group.complete) << "stamp " << group.stamp;
      EXPECT_EQ(group.members.size(), 2u);
      if (group.stamp < 2.45) {
        EXPECT_GE(waited, 0.009 + params.due_margin - 0.003) << "stamp " << group.stamp;
      } else if (group.stamp > 2.55) {
        EXPECT_LT(waited, 0.009) << "stamp " << group.stamp;
      }
      EXPECT_LE(waited, 0.009 + params.due_margin + 0.003 + kTimerStep + 1e-9) << "stamp " << group.stamp;
    } else if (group.stamp > 3.05 && group.stamp < 3.99) {
      // Gone: complete without it, at once.
      EXPECT_TRUE(group.complete) << "stamp " << group.stamp;
      EXPECT_EQ(group.members.size(), 2u);
      EXPECT_DOUBLE_EQ(emitted[g].emitted_at, latestArrival(group)) << "stamp " << group.stamp;
    }
  }
  // Its first frame back finds its group already out (it was not waited for yet): late.
  EXPECT_LE(grouper.stats().late_frames, 1);
  EXPECT_GT(grouper.stats().partial_groups, 20);
}

TEST(FrameGrouper, ExcludedSensorIsNotWaitedForAtAll) {
  // As above, but the caller excludes sensor 2 as soon as it stops (its stamps quarantined):
  // the groups without it are complete at once, not after max_wait; included again, it is
  // waited for again.
  std::mt19937 random(3);
  std::vector<Capture> captures;
  const int frames = 180;
  addSensor(&captures, 0, frames, kPeriod, 0.000, 0.0, 0.005, &random);
  addSensor(&captures, 1, frames, kPeriod, 0.004, 0.0, 0.005, &random);
  std::vector<Capture> third;
  addSensor(&third, 2, frames, kPeriod, 0.009, 0.0, 0.005, &random);
  for (const Capture& capture : third) {
    if (capture.stamp < 2.0 || capture.stamp >= 4.0) captures.push_back(capture);
  }
  sortByArrival(&captures);
  Grouper grouper(3, Grouper::Params());
  std::vector<Emitted> emitted;
  for (const Capture& capture : captures) {
    if (capture.sensor == 0 && capture.stamp >= 2.0 && capture.stamp < 2.1) grouper.setExcluded(2, true);
    if (capture.sensor == 2 && capture.stamp >= 4.0) grouper.setExcluded(2, false);
    TestFrame frame{capture.sensor, capture.index, capture.stamp, capture.arrival,
                    std::make_unique<int>(capture.index)};
    grouper.add(capture.sensor, capture.stamp, std::move(frame), capture.arrival);
    collect(&grouper, capture.arrival, &emitted);
  }
  collect(&grouper, captures.back().arrival + 0.2, &emitted);
  expectWellFormed(emitted, grouper, captures.size());
  EXPECT_EQ(emitted.size(), static_cast<size_t>(frames));
  for (const Emitted& out : emitted) {
    // The instant before the exclusion (sensor 2's frame of it never came) waited as usual.
    if (out.group.stamp > 1.95 && out.group.stamp < 2.0) continue;
    EXPECT_TRUE(out.group.complete) << "stamp " << out.group.stamp;
    EXPECT_DOUBLE_EQ(out.emitted_at, latestArrival(out.group)) << "stamp " << out.group.stamp;
    if (out.group.stamp > 2.0 && out.group.stamp < 3.99) EXPECT_EQ(out.group.members.size(), 2u);
    if (out.group.stamp > 4.05) EXPECT_EQ(out.group.members.size(), 3u);
  }
  EXPECT_LE(grouper.stats().partial_groups, 1);
  grouper.reset();  // keeps the exclusions
  grouper.setExcluded(0, true);
  EXPECT_TRUE(grouper.isGone(0, 0.0));
  EXPECT_FALSE(grouper.isGone(1, 0.0));
}

TEST(FrameGrouper, SixtyHertzSensorGivesOneFramePerGroup) {
  // Sensor 1 runs at 60 Hz among 30 Hz sensors 0 and 2; tried with it arriving with, before
  // and after the others.
  const double sensor1_latencies[] = {0.005, 0.001, 0.014};
  for (const double latency : sensor1_latencies) {
    SCOPED_TRACE("sensor 1 latency " + std::to_string(latency));
    const unsigned seed = 11;
    std::mt19937 random(seed);
    std::vector<Capture> captures;
    const int frames = 150;
    addSensor(&captures, 0, frames, kPeriod, 0.000, 0.0, 0.005, &random);
    addSensor(&captures, 1, 2 * frames, kPeriod / 2, 0.001, 0.0, latency, &random);
    addSensor(&captures, 2, frames, kPeriod, 0.004, 0.0, 0.005, &random);
    sortByArrival(&captures);
    Grouper grouper(3, Grouper::Params());
    const std::vector<Emitted> emitted = run(&grouper, captures, captures.back().arrival + 0.2);

    expectWellFormed(emitted, grouper, captures.size());
    int with_sensor0 = 0;
    for (const Emitted& out : emitted) {
      const Grouper::Group& group = out.group;
      if (group.members.front().first != 0) {
        // An in-between frame of the fast sensor that came before anything it pairs with.
        EXPECT_EQ(group.members.size(), 1u) << "stamp " << group.stamp;
        EXPECT_EQ(group.members.front().first, 1);
        EXPECT_EQ(group.members.front().second.index % 2, 1) << "stamp " << group.stamp;
        EXPECT_FALSE(group.complete);
        continue;
      }
      ++with_sensor0;
      EXPECT_TRUE(group.complete) << "stamp " << group.stamp;
      ASSERT_EQ(group.members.size(), 3u) << "stamp " << group.stamp;
      // The fast sensor's frame of the same instant (phase 1 ms), not the one between.
      EXPECT_EQ(group.members[1].second.index, 2 * group.members[0].second.index);
    }
    EXPECT_EQ(with_sensor0, frames) << "every 30 Hz frame emitted once";
    // Its in-between frames are either dropped as duplicates or out on their own.
    const long alone = static_cast<long>(emitted.size()) - frames;
    EXPECT_EQ(grouper.stats().replaced_duplicates + alone + grouper.stats().late_frames, frames);
    EXPECT_EQ(grouper.stats().late_frames, 0);
    if (latency == 0.005) {
      EXPECT_GT(grouper.stats().replaced_duplicates, frames / 2);
    }
  }
}

TEST(FrameGrouper, SameFrameTwiceIsADuplicate) {
  Grouper grouper(2, Grouper::Params());
  for (int copy = 0; copy < 2; ++copy) {
    grouper.add(0, 1.0, TestFrame{0, copy, 1.0, 1.01, std::make_unique<int>(copy)}, 1.01);
  }
  grouper.add(1, 1.001, TestFrame{1, 0, 1.001, 1.02, std::make_unique<int>(0)}, 1.02);
  const std::vector<Grouper::Group> groups = grouper.poll(1.5);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_TRUE(groups[0].complete);
  EXPECT_EQ(groups[0].members[0].second.index, 0) << "the first copy is kept";
  EXPECT_EQ(grouper.stats().replaced_duplicates, 1);
}

TEST(FrameGrouper, LateFrameIsDroppedAndOrderKept) {
  Grouper grouper(2, Grouper::Params());
  std::vector<Emitted> out;
  auto add = [&](int sensor, double stamp, double arrival) {
    grouper.add(sensor, stamp, TestFrame{sensor, 0, stamp, arrival, std::make_unique<int>(0)},
                arrival);
    collect(&grouper, arrival, &out);
  };
  add(0, 0.0000, 0.005);
  add(1, 0.0020, 0.006);
  ASSERT_EQ(out.size(), 1u);
  add(0, 0.0333, 0.038);
  add(1, 0.0353, 0.039);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_DOUBLE_EQ(out[1].group.stamp, 0.0333);

  add(1, 0.0300, 0.040);  // older than the newest emitted group
  add(1, 0.0400, 0.041);  // newer, but within its window: it belonged to it, which had sensor 1's
  add(0, -0.5000, 0.042);  // much older, though not enough for a reset
  EXPECT_EQ(grouper.stats().late_frames, 2);
  EXPECT_EQ(grouper.stats().replaced_duplicates, 1);  // 0.0400: a second frame of sensor 1 there
  EXPECT_EQ(grouper.stats().resets, 0);
  EXPECT_EQ(grouper.openGroups(), 0u);
  EXPECT_EQ(out.size(), 2u);

  add(0, 0.0667, 0.071);
  add(1, 0.0687, 0.072);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(out[2].group.complete);
  EXPECT_DOUBLE_EQ(out[2].group.stamp, 0.0667);
  EXPECT_LT(out[0].group.stamp, out[1].group.stamp);
  EXPECT_LT(out[1].group.stamp, out[2].group.stamp);
}

TEST(FrameGrouper, FrameOlderThanEmittedIsLateEvenWhenItFitsAnOpenGroup) {
  Grouper::Params params;
  params.sync_window = 1.0 / 60;  // fixed: the stamps below are placed against it
  Grouper grouper(3, params);
  std::vector<Emitted> out;
  auto add = [&](int sensor, double stamp, double arrival) {
    grouper.add(sensor, stamp, TestFrame{sensor, 0, stamp, arrival, std::make_unique<int>(0)},
                arrival);
    collect(&grouper, arrival, &out);
  };
  add(0, 0.0333, 0.040);
  add(1, 0.0343, 0.041);
  add(2, 0.0353, 0.042);
  ASSERT_EQ(out.size(), 1u);
  add(0, 0.0520, 0.060);  // opens a group
  add(1, 0.0400, 0.061);  // joins it
  add(0, 0.0450, 0.062);  // nearer sensor 1's frame than 0.052: replaces it, which moves on
  add(2, 0.0300, 0.063);  // would fit {0.040, 0.045}, but its stamp is before 0.0333
  EXPECT_EQ(grouper.stats().late_frames, 1);
  collect(&grouper, 0.2, &out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_DOUBLE_EQ(out[1].group.stamp, 0.040);
  EXPECT_EQ(out[1].group.members.size(), 2u);
  EXPECT_DOUBLE_EQ(out[2].group.stamp, 0.052);
}

TEST(FrameGrouper, GroupMissingALostFrameGoesOutOnceTheNextIsComplete) {
  Grouper grouper(2, Grouper::Params());
  std::vector<Emitted> out;
  auto add = [&](int sensor, double stamp, double arrival) {
    grouper.add(sensor, stamp, TestFrame{sensor, 0, stamp, arrival, std::make_unique<int>(0)},
                arrival);
    collect(&grouper, arrival, &out);
  };
  add(0, 0.0000, 0.005);
  add(1, 0.0020, 0.006);
  add(0, 0.0333, 0.038);  // sensor 1's frame of this instant is lost
  add(0, 0.0667, 0.071);
  EXPECT_EQ(out.size(), 1u) << "still waiting: 33 ms < max_wait";
  add(1, 0.0687, 0.072);  // sensor 1 is past 0.0333: nothing more can come for it
  ASSERT_EQ(out.size(), 3u);
  EXPECT_FALSE(out[1].group.complete);
  EXPECT_DOUBLE_EQ(out[1].group.stamp, 0.0333);
  EXPECT_DOUBLE_EQ(out[1].emitted_at, 0.072);
  EXPECT_TRUE(out[2].group.complete);
}

TEST(FrameGrouper, LatePollJudgesGroupsAsAPromptOneWould) {
  Grouper grouper(2, Grouper::Params());
  grouper.add(0, 0.0, TestFrame{0, 0, 0.0, 0.005, std::make_unique<int>(0)}, 0.005);
  // By 2 s sensor 1 is gone, but it was not when the group's max_wait ran out.
  const std::vector<Grouper::Group> groups = grouper.poll(2.0);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_FALSE(groups[0].complete);
  EXPECT_TRUE(grouper.isGone(1, 2.0));
  EXPECT_FALSE(grouper.isGone(1, 0.5));
}

TEST(FrameGrouper, BagLoopResetsAndGroupingResumes) {
  // Stamps jump back 10 s; the arrival clock either jumps with them (simulated time) or not.
  for (const bool arrival_jumps : {true, false}) {
    SCOPED_TRACE(arrival_jumps ? "simulated time" : "wall time");
    const unsigned seed = 5;
    std::mt19937 random(seed);
    std::vector<Capture> first, second;
    addSensor(&first, 0, 300, kPeriod, 0.000, 0.0, 0.005, &random);
    addSensor(&first, 1, 300, kPeriod, 0.006, 0.0, 0.007, &random);
    addSensor(&second, 0, 90, kPeriod, 0.000, 0.0, 0.005, &random);
    addSensor(&second, 1, 90, kPeriod, 0.006, 0.0, 0.007, &random);
    sortByArrival(&first);
    sortByArrival(&second);
    if (!arrival_jumps) {
      for (Capture& capture : second) capture.arrival += 10.1;
    }
    std::vector<Capture> captures = first;
    captures.insert(captures.end(), second.begin(), second.end());
    Grouper grouper(2, Grouper::Params());
    const std::vector<Emitted> emitted = run(&grouper, captures, captures.back().arrival + 0.2);

    expectWellFormed(emitted, grouper, captures.size(), 1);
    EXPECT_EQ(grouper.stats().resets, 1);
    ASSERT_EQ(emitted.size(), 390u);
    for (const Emitted& out : emitted) {
      EXPECT_TRUE(out.group.complete) << "stamp " << out.group.stamp;
      EXPECT_EQ(out.group.members.size(), 2u) << "stamp " << out.group.stamp;
    }
    EXPECT_GT(emitted[299].group.stamp, 9.9);
    EXPECT_LT(emitted[300].group.stamp, 0.01);
  }
}

// A flooding sensor's copies (stamped 0.5 ms apart, as a relay gone wrong republishes its
// latest capture) come before the instant's last frame: they are duplicates, and the instant
// stays whole. Placed again as the sensor's next instant, a copy drew that last frame (nearer
// its stamp than the group's mean) into a group of its own: two partial groups per instant.
TEST(FrameGrouper, FloodCopiesWithinAnInstantDoNotSplitIt) {
  std::vector<Capture> captures;
  const int frames = 100;
  for (int k = 0; k < frames; ++k) {
    const double t = k * kPeriod;
    captures.push_back({0, k, t, t + 0.003});
    captures.push_back({2, k, t + 0.010, t + 0.0130});
    for (int copy = 1; copy <= 3; ++copy) {
      captures.push_back({2, 1000 + 3 * k + copy, t + 0.010 + 0.0005 * copy, t + 0.0130 + 0.0005 * copy});
    }
    captures.push_back({1, k, t + 0.014, t + 0.020});
  }
  sortByArrival(&captures);
  Grouper grouper(3, Grouper::Params());
  const std::vector<Emitted> emitted = run(&grouper, captures, captures.back().arrival + 0.2);
  expectWellFormed(emitted, grouper, captures.size());
  ASSERT_EQ(emitted.size(), static_cast<size_t>(frames));
  for (size_t g = 0; g < emitted.size(); ++g) {
    const Grouper::Group& group = emitted[g].group;
    EXPECT_TRUE(group.complete) << "group " << g;
    ASSERT_EQ(group.members.size(), 3u) << "group " << g;
    EXPECT_EQ(group.members[2].second.index, static_cast<int>(g)) << "the first of the copies is kept";
  }
  EXPECT_EQ(grouper.stats().replaced_duplicates, 3 * frames);
  EXPECT_EQ(grouper.stats().partial_groups, 0);
}

TEST(FrameGrouper, FloodOfOneSensorKeepsMemoryBounded) {
  Grouper::Params params;
  const int frames = 10000;
  {
    SCOPED_TRACE("polled after each frame");
    Grouper grouper(3, params);
    std::vector<Capture> captures;
    for (int k = 0; k < frames; ++k) captures.push_back({0, k, 0.02 * k, 0.001 * k});
    const std::vector<Emitted> emitted = run(&grouper, captures, captures.back().arrival + 0.2);
    expectWellFormed(emitted, grouper, frames);
    EXPECT_EQ(emitted.size(), static_cast<size_t>(frames));
    // Until the silent sensors count as gone (1 s) groups overflow or wait; then complete.
    EXPECT_GT(grouper.stats().partial_groups, 900);
    EXPECT_GT(grouper.stats().complete_groups, 8000);
  }
  {
    SCOPED_TRACE("never polled");
    Grouper grouper(3, params);
    for (int k = 0; k < frames; ++k) {
      grouper.add(0, 0.02 * k, TestFrame{0, k, 0.02 * k, 0.0, std::make_unique<int>(k)}, 0.0);
      ASSERT_LE(grouper.openGroups(), params.max_pending);
      ASSERT_LE(grouper.readyGroups(), params.max_pending);
    }
    EXPECT_EQ(grouper.stats().dropped_unpolled,
              static_cast<long>(frames - 2 * params.max_pending));  // open + uncollected kept
    const std::vector<Grouper::Group> groups = grouper.poll(0.0);
    ASSERT_EQ(groups.size(), params.max_pending);
    EXPECT_EQ(groups.back().members.front().second.index,
              frames - static_cast<int>(params.max_pending) - 1)
        << "the newest emitted groups are kept";
  }
}

TEST(FrameGrouper, InvalidInputIsCountedNotThrown) {
  Grouper grouper(3, Grouper::Params());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(grouper.add(0, nan, TestFrame{}, 0.0));
  EXPECT_NO_THROW(grouper.add(0, inf, TestFrame{}, 0.0));
  EXPECT_NO_THROW(grouper.add(5, 1.0, TestFrame{}, 0.0));
  EXPECT_NO_THROW(grouper.add(-1, 1.0, TestFrame{}, 0.0));
  EXPECT_NO_THROW(grouper.add(1, 1.0, TestFrame{}, nan));
  EXPECT_EQ(grouper.stats().dropped_invalid, 5);
  EXPECT_EQ(grouper.openGroups(), 0u);
  EXPECT_TRUE(grouper.poll(nan).empty());
  EXPECT_TRUE(grouper.poll(10.0).empty());
  EXPECT_EQ(grouper.stats().resets, 0);
}

TEST(FrameGrouper, ConstructorNamesTheBadValue) {
  auto expectThrowNaming = [](int sensors, const Grouper::Params& params, const std::string& name) {
    try {
      Grouper grouper(sensors, params);
      ADD_FAILURE() << "no exception for bad " << name;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
    }
  };
  Grouper::Params params;
  params.sync_window = -0.01;
  expectThrowNaming(3, params, "sync_window");
  params.sync_window = std::numeric_limits<double>::infinity();
  expectThrowNaming(3, params, "sync_window");
  params = Grouper::Params();
  params.period_fraction = 1.0;  // two frames of one sensor would fit a group
  expectThrowNaming(3, params, "period_fraction");
  params = Grouper::Params();
  params.min_period = 0.05;  // above the initial period
  expectThrowNaming(3, params, "min_period");
  params = Grouper::Params();
  params.max_wait = -0.1;
  expectThrowNaming(3, params, "max_wait");
  params = Grouper::Params();
  params.gone_after = std::numeric_limits<double>::quiet_NaN();
  expectThrowNaming(3, params, "gone_after");
  params = Grouper::Params();
  params.max_jump_back = 0.0;
  expectThrowNaming(3, params, "max_jump_back");
  params = Grouper::Params();
  params.max_pending = 0;
  expectThrowNaming(3, params, "max_pending");
  expectThrowNaming(0, Grouper::Params(), "sensor_count");
  EXPECT_NO_THROW(Grouper(16, Grouper::Params()));
}

TEST(FrameGrouper, OneSensorGivesACompleteGroupPerFrameAtOnce) {
  Grouper grouper(1, Grouper::Params());
  for (int k = 0; k < 100; ++k) {
    const double stamp = k * kPeriod, arrival = stamp + 0.01;
    grouper.add(0, stamp, TestFrame{0, k, stamp, arrival, std::make_unique<int>(k)}, arrival);
    const std::vector<Grouper::Group> groups = grouper.poll(arrival);
    ASSERT_EQ(groups.size(), 1u) << "frame " << k;
    EXPECT_TRUE(groups[0].complete);
    EXPECT_DOUBLE_EQ(groups[0].stamp, stamp);
    ASSERT_EQ(groups[0].members.size(), 1u);
    EXPECT_EQ(groups[0].members[0].second.index, k);
  }
  EXPECT_EQ(grouper.stats().complete_groups, 100);
}

TEST(FrameGrouper, SixteenSensorsAreAllGrouped) {
  const unsigned seed = 16;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> phase(0.0, 0.010), offset(-0.002, 0.002),
      latency(0.003, 0.015);
  std::vector<Capture> captures;
  const int frames = 200;
  for (int sensor = 0; sensor < 16; ++sensor) {
    addSensor(&captures, sensor, frames, kPeriod, phase(random), offset(random), latency(random),
              &random);
  }
  sortByArrival(&captures);
  Grouper grouper(16, Grouper::Params());
  const std::vector<Emitted> emitted = run(&grouper, captures, captures.back().arrival + 0.2);

  expectWellFormed(emitted, grouper, captures.size());
  ASSERT_EQ(emitted.size(), static_cast<size_t>(frames)) << "seed " << seed;
  for (size_t g = 0; g < emitted.size(); ++g) {
    EXPECT_TRUE(emitted[g].group.complete) << "group " << g;
    ASSERT_EQ(emitted[g].group.members.size(), 16u) << "group " << g;
    for (const auto& member : emitted[g].group.members) {
      EXPECT_EQ(member.second.index, static_cast<int>(g));
    }
  }
}

TEST(FrameGrouper, RandomRigsKeepTheInvariants) {
  // 1 to 16 sensors at 15, 30 or 60 Hz, 5 % of frames lost, latencies up to 40 ms, any
  // max_pending: whatever the grouping, the output stays well-formed and no frame is lost
  // uncounted.
  for (unsigned seed = 0; seed < 100; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int sensors = 1 + random() % 16;
    std::vector<Capture> captures;
    for (int sensor = 0; sensor < sensors; ++sensor) {
      const double periods[] = {kPeriod / 2, kPeriod, kPeriod, kPeriod * 2};
      const double period = periods[random() % 4];
      std::vector<Capture> own;
      addSensor(&own, sensor, static_cast<int>(2.0 / period), period, 0.012 * unit(random),
                0.006 * (unit(random) - 0.5), 0.001 + 0.04 * unit(random), &random);
      for (const Capture& capture : own) {
        if (unit(random) >= 0.05) captures.push_back(capture);
      }
    }
    sortByArrival(&captures);
    Grouper::Params params;
    params.max_pending = 1 + random() % 8;
    Grouper grouper(sensors, params);
    const std::vector<Emitted> emitted = run(&grouper, captures, captures.back().arrival + 0.2);
    // The measured window: 90 % of the initial or of a sensor's period, 15 Hz at the slowest.
    expectWellFormed(emitted, grouper, captures.size(), 0, params.period_fraction * 2 * kPeriod);
    EXPECT_EQ(grouper.stats().dropped_unpolled, 0);
  }
}

TEST(FrameGrouper, ResetForgetsFramesAndKeepsStats) {
  Grouper grouper(2, Grouper::Params());
  grouper.add(0, 1.0, TestFrame{0, 0, 1.0, 1.0, std::make_unique<int>(0)}, 1.0);
  grouper.add(5, 1.0, TestFrame{}, 1.0);
  EXPECT_EQ(grouper.openGroups(), 1u);
  grouper.reset();
  EXPECT_EQ(grouper.openGroups(), 0u);
  EXPECT_TRUE(grouper.poll(2.0).empty());
  EXPECT_EQ(grouper.stats().dropped_invalid, 1);
  // After a reset an older stamp is not late.
  grouper.add(0, 0.5, TestFrame{0, 1, 0.5, 2.0, std::make_unique<int>(1)}, 2.0);
  grouper.add(1, 0.5, TestFrame{1, 1, 0.5, 2.0, std::make_unique<int>(1)}, 2.0);
  const std::vector<Grouper::Group> groups = grouper.poll(2.0);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_TRUE(groups[0].complete);
  EXPECT_EQ(grouper.stats().late_frames, 0);
  EXPECT_EQ(grouper.stats().resets, 0);
}
