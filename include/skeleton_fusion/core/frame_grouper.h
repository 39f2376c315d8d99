// Groups the frames of N free-running sensors (1 to 16, each about 30 Hz, own phase and clock
// offset) that belong to the same instant, so that each group is fused once. message_filters
// synchronizers take 2..9 fixed inputs; this takes any count known at start. ROS-free: stamps
// and arrival times are double seconds, and the caller pairs each sensor's messages first.
//
// Grouping. A group's frames lie within the sync window of its earliest stamp (the group's
// stamp), so phases plus clock offsets up to the window are tolerated. Free-running sensors
// (Xtions, Kinects: no hardware sync) capture at any phase of the frame period, so the window
// is by default (sync_window 0) measured from the stamps:
//  * the rig's period: each sensor's median interval between its recent frames (intervals
//    under min_period, a flood's, or over max_period, a gap's, are no periods), the lower
//    median of those over the sensors (initial_period until a sensor has three intervals);
//  * the phases' arc: the shortest arc of the period that holds every sensor's newest stamp
//    (modulo the period; sensors heard within max_period of the newest stamp);
//  * the window: the arc plus phase_margin (for the stamps' jitter), at most period_fraction of
//    the period.
// So the frames of one instant always fit one group, and the group is the tightest the phases
// allow: sensors at phases 0, 5 and 25 ms are grouped 25, 33, 38 ms (13 ms apart, the next
// frames of the first two), not 0, 5, 25. (A fixed window of half a period, the usual choice,
// splits the groups of three sensors out of four at random phases and of nearly every
// ten-sensor rig: no arc of half a period holds their phases.) A frame joins the open group it
// fits whose other frames' mean stamp is nearest, otherwise it opens a group. One frame per
// sensor per group: when its sensor already has a frame there (a sensor faster than the
// others), the one nearer the mean stamp of the group's other sensors is kept (in a group of
// that sensor alone, the one held). The loser, if the older of the two or newer by less than
// min_period (a flood's copy), is dropped (replaced_duplicates); if newer by more it is placed
// again, outside that group, since it may be the next instant's. A faster sensor's in-between
// frame that arrives before any frame it could pair with therefore comes out as a partial
// group of that sensor alone.
//
// Emission, in strictly increasing stamp order: the oldest open group goes out when it is
// complete (every sensor not gone has a frame in it), when max_wait has passed since its first
// frame arrived, when every missing sensor's frame is overdue (on the sensor's own cadence and
// usual delay, its next frame is of a later instant, or should have arrived due_margin ago: a
// frame lost on the way costs that, not max_wait), or when a newer group is complete (each
// sensor sends its frames in stamp order, so nothing more can come for the older one). A
// sensor is gone once no frame of it has arrived for gone_after (never-seen sensors count from
// the first call); from its next frame on it is waited for again; a sensor the caller excludes
// (setExcluded) is gone until included again. A frame is late (dropped, counted) when its
// stamp is not after the newest emitted group's, or when it fits no open group and lies within
// the sync window after that stamp (it belonged to that group; a duplicate if its sensor had a
// frame there). A stamp older than the newest seen by more than max_jump_back (a bag looping)
// clears everything, then is grouped afresh.
//
// Not thread-safe, no threads inside: the caller serialises add(), poll() and reset(). Call
// poll() after each add() and on a timer, so that partial groups go out after max_wait.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "skeleton_fusion/core/recent_samples.h"

namespace skeleton_fusion::core {

struct FrameGrouperParams {
  double sync_window = 0.0;  // s; 0: measured (the phases' arc plus phase_margin, see above)
  double phase_margin = 0.004;       // s, added to the phases' arc (stamp jitter)
  double period_fraction = 0.9;      // of the period, the widest measured window (below 1)
  double initial_period = 1.0 / 30;  // s, assumed until the stamps tell
  double min_period = 1.0 / 200;     // s; a shorter interval between a sensor's frames is a flood's
  double max_period = 0.5;           // s; a longer one is a gap (frames lost, a sensor paused)
  double max_wait = 0.05;      // s of arrival clock after a group's first frame, then sent partial
  double due_margin = 0.015;   // s after a missing sensor's frame was due, then sent partial
  double gone_after = 1.0;     // s of arrival clock; a sensor silent this long is not waited for
  double max_jump_back = 1.0;  // s; a stamp older than the newest seen by more resets
  size_t max_pending = 8;      // open groups at most, the oldest sent beyond (bounded memory)

  // Empty when usable, else what is wrong, naming the value.
  std::string validationError() const {
    std::ostringstream error;
    if (!(sync_window >= 0.0) || !std::isfinite(sync_window)) {
      error << "sync_window " << sync_window << " s must be positive, or 0 for the measured one";
    } else if (!(phase_margin >= 0.0 && phase_margin <= 1.0)) {
      error << "phase_margin " << phase_margin << " s must be in [0, 1]";
    } else if (!(period_fraction > 0.0 && period_fraction < 1.0)) {
      error << "period_fraction " << period_fraction << " must be in (0, 1)";
    } else if (!(min_period > 0.0 && min_period <= initial_period && initial_period <= max_period &&
                 std::isfinite(max_period))) {
      error << "min_period " << min_period << " s, initial_period " << initial_period
            << " s and max_period " << max_period << " s must be positive and in that order";
    } else if (!(max_wait >= 0.0) || !std::isfinite(max_wait)) {
      error << "max_wait " << max_wait << " s must not be negative";
    } else if (!(due_margin >= 0.0) || !std::isfinite(due_margin)) {
      error << "due_margin " << due_margin << " s must not be negative";
    } else if (!(gone_after > 0.0) || !std::isfinite(gone_after)) {
      error << "gone_after " << gone_after << " s must be positive";
    } else if (!(max_jump_back > 0.0) || !std::isfinite(max_jump_back)) {
      error << "max_jump_back " << max_jump_back << " s must be positive";
    } else if (max_pending < 1) {
      error << "max_pending " << max_pending << " must be at least 1";
    }
    return error.str();
  }
};

struct FrameGrouperStats {
  long complete_groups = 0;       // emitted with every sensor not gone
  long partial_groups = 0;        // emitted without some sensor not gone
  long late_frames = 0;           // their group was already emitted
  long replaced_duplicates = 0;   // a second frame of a sensor for one group, the worse dropped
  long resets = 0;                // stamps jumped back by more than max_jump_back
  long dropped_invalid = 0;       // non-finite stamp or arrival, or sensor index out of range
  long dropped_unpolled = 0;      // emitted, but beyond max_pending left uncollected by poll()
};

template <typename Frame>  // moved, never copied: move-only types are fine
class FrameGrouper {
 public:
  using Params = FrameGrouperParams;
  using Stats = FrameGrouperStats;

  struct Group {
    double stamp = 0.0;  // earliest member stamp; strictly increasing from group to group
    std::vector<std::pair<int, Frame>> members;  // (sensor index, frame), sorted by sensor
    bool complete = false;  // every sensor not gone (when the group was decided) is a member
    double last_arrival = 0.0;  // arrival of its newest member (latency is measured from it)
  };

  // Throws std::invalid_argument naming the bad value.
  FrameGrouper(int sensor_count, const Params& params)
      : sensor_count_(sensor_count), params_(params) {
    if (sensor_count < 1) {
      throw std::invalid_argument("FrameGrouper: sensor_count " + std::to_string(sensor_count) +
                                  " must be at least 1");
    }
    const std::string error = params.validationError();
    if (!error.empty()) throw std::invalid_argument("FrameGrouper: " + error);
    sensors_.resize(sensor_count);
    periods_.resize(sensor_count);
    excluded_.assign(sensor_count, false);
    in_last_emitted_.assign(sensor_count, false);
    measured_window_ = params.period_fraction * params.initial_period;
  }

  // Adds one sensor's frame with its capture stamp; `arrival` is when it arrived, on the clock
  // of poll()'s `now`. Never throws for bad input: it is dropped and counted.
  void add(int sensor, double stamp, Frame frame, double arrival) {
    if (sensor < 0 || sensor >= sensor_count_ || !std::isfinite(stamp) ||
        !std::isfinite(arrival)) {
      ++stats_.dropped_invalid;
      return;
    }
    if (has_newest_stamp_ && stamp < newest_stamp_ - params_.max_jump_back) {
      clear();
      ++stats_.resets;
    }
    startClock(arrival);
    sensors_[sensor].seen = true;
    sensors_[sensor].last_arrival = arrival;
    newest_stamp_ = has_newest_stamp_ ? std::max(newest_stamp_, stamp) : stamp;
    has_newest_stamp_ = true;
    measureWindow(sensor, stamp, arrival);
    size_t unpolled = ready_.size();  // emitted before this call and not collected since
    place(sensor, stamp, std::move(frame), arrival, kNoGroup);
    for (; unpolled > 0 && ready_.size() > params_.max_pending; --unpolled) {
      ready_.pop_front();  // nobody polls: keep memory bounded
      ++stats_.dropped_unpolled;
    }
  }

  // The groups ready at `now`, oldest stamp first.
  std::vector<Group> poll(double now) {
    std::vector<Group> groups(std::make_move_iterator(ready_.begin()),
                              std::make_move_iterator(ready_.end()));
    ready_.clear();
    if (std::isfinite(now)) {
      startClock(now);
      while (!open_.empty() && frontIsDecided(now)) groups.push_back(emitFront(now));
    }
    return groups;
  }

  const Stats& stats() const { return stats_; }
  // Forgets every frame, sensor and group not yet polled (as at construction); keeps the stats
  // and the exclusions.
  void reset() { clear(); }
  // An excluded sensor is not waited for (it counts as gone) until included again: one the
  // caller refuses for a while (its stamps quarantined, its flood thinned). Its frames, if
  // added, are grouped as any other's.
  void setExcluded(int sensor, bool excluded) {
    if (sensor >= 0 && sensor < sensor_count_) excluded_[sensor] = excluded;
  }

  int sensorCount() const { return sensor_count_; }
  const Params& params() const { return params_; }
  // s; the window frames are grouped within now: sync_window, or the measured one.
  double syncWindow() const {
    return params_.sync_window > 0.0 ? params_.sync_window : measured_window_;
  }
  size_t openGroups() const { return open_.size(); }
  size_t readyGroups() const { return ready_.size(); }
  bool isGone(int sensor, double now) const {
    if (sensor < 0 || sensor >= sensor_count_) return false;
    if (excluded_[sensor]) return true;
    if (!clock_started_) return false;
    const SensorState& state = sensors_[sensor];
    return now - (state.seen ? state.last_arrival : clock_start_) > params_.gone_after;
  }

 private:
  static constexpr long kNoGroup = -1;

  struct SensorState {
    bool seen = false;
    double last_arrival = 0.0;
  };
  static constexpr size_t kCadenceSamples = 9;  // a sensor's recent intervals and delays
  // A sensor's cadence: its period and usual delay are the medians of its recent samples, once
  // there are three. Intervals are kept through reset() (a bag loop does not change the rig's
  // rate), delays are not (stamp - arrival changes with a loop).
  struct SensorPeriod {
    bool has_stamp = false;
    double last_stamp = 0.0;
    RecentSamples intervals{kCadenceSamples};  // s between its frames, periods only
    RecentSamples delays{kCadenceSamples};     // s, arrival - stamp of its frames
    bool knowsPeriod() const { return intervals.count() >= 3; }
    double period() const { return intervals.percentile(50); }
  };
  struct Member {
    int sensor;
    double stamp;
    Frame frame;
    double arrival;
  };
  struct OpenGroup {
    long id;
    double opened_at;  // arrival of its first frame
    std::vector<Member> members;
    double earliest() const {
      double stamp = members.front().stamp;
      for (const Member& member : members) stamp = std::min(stamp, member.stamp);
      return stamp;
    }
    const Member* memberOf(int sensor) const {
      for (const Member& member : members) {
        if (member.sensor == sensor) return &member;
      }
      return nullptr;
    }
    Member* memberOf(int sensor) {
      return const_cast<Member*>(static_cast<const OpenGroup*>(this)->memberOf(sensor));
    }
  };

  void clear() {
    open_.clear();
    ready_.clear();
    sensors_.assign(sensor_count_, SensorState());
    for (SensorPeriod& period : periods_) {
      period.has_stamp = false;
      period.delays.clear();
    }
    clock_started_ = false;
    has_newest_stamp_ = false;
    has_emitted_ = false;
  }

  // Notes the interval since the sensor's newest frame and measures the window again.
  void measureWindow(int sensor, double stamp, double arrival) {
    SensorPeriod& own = periods_[sensor];
    if (own.has_stamp) {
      const double interval = stamp - own.last_stamp;
      if (interval >= params_.min_period && interval <= params_.max_period) {
        own.intervals.add(interval);
      }
    }
    own.delays.add(arrival - stamp);
    if (!own.has_stamp || stamp > own.last_stamp) own.last_stamp = stamp;
    own.has_stamp = true;
    if (params_.sync_window > 0.0) return;
    std::vector<double> sensor_periods;
    for (const SensorPeriod& period : periods_) {
      if (period.knowsPeriod()) sensor_periods.push_back(period.period());
    }
    double rig_period = params_.initial_period;
    if (!sensor_periods.empty()) {
      // The lower median: with two sensors, the faster, whose frames each have a partner.
      std::sort(sensor_periods.begin(), sensor_periods.end());
      rig_period = sensor_periods[(sensor_periods.size() - 1) / 2];
    }
    measured_window_ = std::min(params_.period_fraction * rig_period,
                                phasesArc(rig_period) + params_.phase_margin);
  }

  // Whether `sensor`'s frame for `group` is no longer to be waited for at `now`: on its own
  // cadence (its newest stamp plus whole periods) its next frame is of a later instant than
  // the group's, or should have arrived (its usual delay) more than due_margin ago: lost on
  // the way (an Xtion dropping a frame). Unknown before three intervals and three delays.
  bool overdue(const OpenGroup& group, int sensor, double now) const {
    const SensorPeriod& own = periods_[sensor];
    if (!own.has_stamp || !own.knowsPeriod() || own.delays.count() < 3) return false;
    const double start = group.earliest(), window = syncWindow(), period = own.period();
    double expected = own.last_stamp + period;
    if (expected < start - window) {
      expected += std::ceil((start - window - expected) / period) * period;
    }
    if (expected > start + window) return true;
    return now > expected + own.delays.percentile(50) + params_.due_margin;
  }

  // The shortest arc of `period` holding the phases of the sensors heard lately (their newest
  // stamps modulo the period): the period less the widest gap between consecutive phases.
  double phasesArc(double period) const {
    std::vector<double> phases;
    for (const SensorPeriod& sensor : periods_) {
      if (!sensor.has_stamp || sensor.last_stamp < newest_stamp_ - params_.max_period) continue;
      const double phase = std::fmod(sensor.last_stamp, period);
      phases.push_back(phase < 0.0 ? phase + period : phase);
    }
    if (phases.size() < 2) return 0.0;
    std::sort(phases.begin(), phases.end());
    double widest_gap = phases.front() + period - phases.back();
    for (size_t k = 1; k < phases.size(); ++k) {
      widest_gap = std::max(widest_gap, phases[k] - phases[k - 1]);
    }
    return period - widest_gap;
  }

  void startClock(double time) {
    if (clock_started_) return;
    clock_started_ = true;
    clock_start_ = time;
  }

  // Whether `stamp` of `sensor` may go into `group` (that sensor's own frame set aside), and
  // how far it is from the stamps it would be grouped with.
  bool fits(const OpenGroup& group, int sensor, double stamp, double* distance) const {
    double low = stamp, high = stamp, sum = 0.0;
    int others = 0;
    for (const Member& member : group.members) {
      if (member.sensor == sensor) continue;
      low = std::min(low, member.stamp);
      high = std::max(high, member.stamp);
      sum += member.stamp;
      ++others;
    }
    if (others == 0) {  // a group of this sensor alone: compare with its frame
      *distance = std::abs(stamp - group.members.front().stamp);
      return *distance <= syncWindow();
    }
    *distance = std::abs(stamp - sum / others);
    return high - low <= syncWindow();
  }

  // `excluded`: the group a newer duplicate lost in, not to be tried again.
  void place(int sensor, double stamp, Frame frame, double arrival, long excluded) {
    if (has_emitted_ && stamp <= last_emitted_stamp_) {  // never emitted out of order
      ++stats_.late_frames;
      return;
    }
    OpenGroup* best = nullptr;
    double best_distance = std::numeric_limits<double>::infinity();
    for (OpenGroup& group : open_) {
      double distance = 0.0;
      if (group.id != excluded && fits(group, sensor, stamp, &distance) &&
          distance < best_distance) {
        best = &group;
        best_distance = distance;
      }
    }
    if (best == nullptr) {
      if (has_emitted_ && stamp <= last_emitted_stamp_ + syncWindow()) {
        // It belonged to the group already emitted: a second frame of its sensor there (a
        // sensor faster than the others) is a duplicate, else it came late.
        ++(in_last_emitted_[sensor] ? stats_.replaced_duplicates : stats_.late_frames);
        return;
      }
      OpenGroup group{next_id_++, arrival, {}};
      group.members.push_back(Member{sensor, stamp, std::move(frame), arrival});
      open_.push_back(std::move(group));
      sortOpen();
      while (open_.size() > params_.max_pending) {  // bounded under a flood
        ready_.push_back(emitFront(arrival));
      }
      return;
    }
    Member* held = best->memberOf(sensor);
    if (held == nullptr) {
      best->members.push_back(Member{sensor, stamp, std::move(frame), arrival});
      sortOpen();
      return;
    }
    double held_distance = 0.0;  // of the held frame to the others' mean
    fits(*best, sensor, held->stamp, &held_distance);
    const bool swapped = best_distance < held_distance;
    if (swapped) {  // the new frame is the better match
      std::swap(held->stamp, stamp);
      std::swap(held->frame, frame);
    }
    // (stamp, frame) is now the loser. A newer one may be its sensor's next instant (a sensor
    // faster than the others), unless it follows the held frame by less than any sensor's
    // period (a flood's copy, which would split the instant's other frames among the two).
    const bool next_instant = stamp - held->stamp >= params_.min_period;
    const long lost_in = best->id;
    if (swapped) mergeInto(lost_in);  // invalidates best and held
    sortOpen();
    if (next_instant && excluded == kNoGroup) {
      place(sensor, stamp, std::move(frame), arrival, lost_in);
    } else {
      ++stats_.replaced_duplicates;
    }
  }

  // A replaced frame may have kept other frames out of its group (their span with it was too
  // wide): the open groups that now fit it whole, with no sensor in both, join it.
  void mergeInto(long id) {
    for (bool merged = true; merged;) {
      merged = false;
      auto target = std::find_if(open_.begin(), open_.end(),
                                 [id](const OpenGroup& group) { return group.id == id; });
      for (auto other = open_.begin(); other != open_.end() && !merged; ++other) {
        if (other == target || !canMerge(*target, *other)) continue;
        target->opened_at = std::min(target->opened_at, other->opened_at);
        for (Member& member : other->members) target->members.push_back(std::move(member));
        open_.erase(other);
        merged = true;
      }
    }
  }

  bool canMerge(const OpenGroup& a, const OpenGroup& b) const {
    double low = a.earliest(), high = low;
    for (const OpenGroup* group : {&a, &b}) {
      for (const Member& member : group->members) {
        if (group == &b && a.memberOf(member.sensor) != nullptr) return false;
        low = std::min(low, member.stamp);
        high = std::max(high, member.stamp);
      }
    }
    return high - low <= syncWindow();
  }

  void sortOpen() {
    std::stable_sort(open_.begin(), open_.end(), [](const OpenGroup& a, const OpenGroup& b) {
      return a.earliest() < b.earliest();
    });
  }

  // Gone sensors are judged at most max_wait after the group opened, so that a late poll()
  // sees the group as a prompt one would have.
  bool isComplete(const OpenGroup& group, double now) const {
    const double at = std::min(now, group.opened_at + params_.max_wait);
    for (int sensor = 0; sensor < sensor_count_; ++sensor) {
      if (!isGone(sensor, at) && group.memberOf(sensor) == nullptr) return false;
    }
    return true;
  }

  bool frontIsDecided(double now) const {
    const OpenGroup& front = open_.front();
    if (isComplete(front, now)) return true;
    if (now - front.opened_at >= params_.max_wait) return true;
    bool awaited = false;  // a sensor not gone whose frame may still come
    for (int sensor = 0; sensor < sensor_count_ && !awaited; ++sensor) {
      awaited = !isGone(sensor, now) && front.memberOf(sensor) == nullptr &&
                !overdue(front, sensor, now);
    }
    if (!awaited) return true;
    for (size_t k = 1; k < open_.size(); ++k) {
      if (isComplete(open_[k], now)) return true;
    }
    return false;
  }

  Group emitFront(double now) {
    OpenGroup& open = open_.front();
    Group group;
    group.stamp = open.earliest();
    group.complete = isComplete(open, now);
    std::sort(open.members.begin(), open.members.end(),
              [](const Member& a, const Member& b) { return a.sensor < b.sensor; });
    group.members.reserve(open.members.size());
    group.last_arrival = open.members.front().arrival;
    for (Member& member : open.members) {
      group.last_arrival = std::max(group.last_arrival, member.arrival);
      group.members.emplace_back(member.sensor, std::move(member.frame));
    }
    ++(group.complete ? stats_.complete_groups : stats_.partial_groups);
    has_emitted_ = true;
    last_emitted_stamp_ = group.stamp;
    in_last_emitted_.assign(sensor_count_, false);
    for (const auto& member : group.members) in_last_emitted_[member.first] = true;
    open_.erase(open_.begin());
    return group;
  }

  int sensor_count_;
  Params params_;
  Stats stats_;
  std::vector<SensorState> sensors_;
  std::vector<SensorPeriod> periods_;
  double measured_window_ = 0.0;  // s, the measured window (see above)
  std::vector<bool> excluded_;  // by setExcluded()
  std::vector<OpenGroup> open_;  // sorted by earliest stamp, all after last_emitted_stamp_
  std::deque<Group> ready_;      // emitted by add() (overflow), awaiting poll(); bounded too
  long next_id_ = 0;
  bool clock_started_ = false;
  double clock_start_ = 0.0;  // arrival clock at the first call: never-seen sensors count from it
  bool has_newest_stamp_ = false;
  double newest_stamp_ = 0.0;
  bool has_emitted_ = false;
  double last_emitted_stamp_ = 0.0;
  std::vector<bool> in_last_emitted_;  // by sensor: a member of the newest emitted group
};

}  // namespace skeleton_fusion::core
