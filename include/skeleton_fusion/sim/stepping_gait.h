// Stepping locomotion for the procedural motions: the body follows a path (a circle walked, or a
// spot turned on) from rest to rest, putting its feet down on footprints alternately. A planted
// foot does not move across the floor (it lands on its heel and rolls flat, and its heel rises
// before toe-off, which moves the ankle straight up and down); a swinging foot travels
// from one footprint to the next on a smooth arc. The pelvis sways over the stance foot and
// vaults like an inverted pendulum: highest at mid-stance, sinking about each landing (a cos^2
// wave one step period wide) as deep as the legs need to reach both ankles. The arms swing
// against the legs. Every curve is C1, with the body at rest at both ends in the
// relaxed standing pose.
//
// Timing (Perry's gait cycle): alternate feet lift off every `step_period`; a foot swings for
// 80 % of a step period (40 % of the cycle), so both feet are down for the remaining 20 %. A
// footprint is where the path will be at the foot's mid-stance, so the foot lands ahead of the
// pelvis and leaves behind it.
#pragma once

#include <array>
#include <functional>
#include <utility>
#include <vector>

#include "skeleton_fusion/sim/kinematic_body.h"

namespace skeleton_fusion::sim {

// Progress along a path (m, or rad for a turn) that starts and ends at rest: the speed rises
// from 0 to `cruise_speed` during `ramp_time` (smoothstep), stays there and falls back to 0
// during the last `ramp_time` of `move_time`. Each ramp covers half what cruising would, so the
// whole covers cruise_speed * (move_time - ramp_time). The ramps shrink to move_time / 2 when
// the movement is shorter than two of them.
class CruiseProfile {
 public:
  CruiseProfile(double cruise_speed = 0.0, double move_time = 0.0, double ramp_time = 0.0);
  double distance(double t) const;    // since t = 0; constant before 0 and after move_time
  double speedRatio(double t) const;  // current speed / cruise speed, 0..1
  double totalDistance() const { return cruise_speed_ * (move_time_ - ramp_time_); }
  double moveTime() const { return move_time_; }

 private:
  double cruise_speed_;
  double move_time_;
  double ramp_time_;
};

struct SteppingGaitParams {
  std::function<Stance(double progress)> path;  // where the body stands at each progress
  CruiseProfile profile;    // progress over time, counted from start_time
  double start_time = 0.5;  // s: the first (left) foot lifts off and the path starts; until then
                            //    the weight shifts onto the right foot
  double end_time = 0.0;    // s: the clip's end. The last foot must be down by
                            //    end_time - start_time: the weight settles in the last stretch
  double step_period = 0.5; // s between the lift-offs of alternate feet
  double narrowing = 0.0;   // at cruising speed the feet land this fraction of the hip width
                            //    nearer the path than when standing
  double heel_strike = 0.0; // m the ankle stands above flat when the heel strikes (the toes
                            //    still up), at cruising speed
  double heel_rise = 0.0;   // m the heel lifts the ankle by toe-off, at cruising speed
  double arm_swing = 0.0;   // rad of shoulder flexion either way, at cruising speed
  double trunk_lean = 0.0;  // rad of forward lean, at cruising speed
};

class SteppingGait {
 public:
  // Throws std::invalid_argument when the steps do not fit between start_time and
  // end_time - start_time.
  SteppingGait(SteppingGaitParams params, const BodyProportions& body);

  BodyPose poseAt(double t) const;
  Stance endStance() const { return params_.path(params_.profile.totalDistance()); }

 private:
  struct Footprint {
    Eigen::Vector2d position;  // of the ankle
    double yaw;                // direction the foot points
    double land;               // s: foot down (0 for the initial stance)
    double lift;               // s: foot up again (infinite for the final stance)
    double heel_strike;        // m above flat at landing
    double heel_rise;          // m reached at lift-off
  };
  // Where the foot of `side` goes down to be under the pelvis at `time_of_mid_stance`.
  Footprint footprintAt(double time_of_mid_stance, int side, double land, double lift) const;
  double lastLanding() const;  // s: when the last foot is down
  // The ankle of `side` at time t and the direction its foot points.
  Eigen::Vector3d ankleAt(int side, double t, double& yaw) const;
  // Height of the planted ankle above flat: heel strike, then heel rise.
  double ankleLift(const Footprint& footprint, double t) const;
  double activity(double t) const;  // 0 at rest, 1 while stepping: fades sway and sinking in/out
  Stance pelvisStance(double t) const;  // the path's stance with the sway over the stance foot
  // The highest pelvis from which both legs reach their ankles at time t (with margin).
  double highestReachingPelvis(double t) const;
  // Fills landings_: how deep the pelvis must sink about each landing.
  void planSinking();
  double pelvisHeight(double t) const;

  SteppingGaitParams params_;
  BodyProportions body_;
  std::array<std::vector<Footprint>, 2> footprints_;  // per side, in time order
  double top_height_ = 0.0;  // pelvis height at mid-stance: the stance leg just short of straight
  std::vector<std::pair<double, double>> landings_;  // time (s) and depth (m) of the sinking
};

}  // namespace skeleton_fusion::sim
