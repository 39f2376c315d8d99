#include "skeleton_fusion/sim/stepping_gait.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "skeleton_fusion/sim/easing.h"

namespace skeleton_fusion::sim {

namespace {
// A foot swings for 40 % of the gait cycle (Perry): 0.8 of a step period.
constexpr double kSwingShare = 0.8;
// Stance is the other 1.2 step periods; mid-stance comes 0.6 of a step period after landing.
constexpr double kHalfStanceShare = 0.6;
// The foot is flat 0.2 step period (10 % of the gait cycle) after its heel strikes.
constexpr double kFootFlatShare = 0.2;
// In gait cycles since the left foot's first lift-off: the left heel strikes at 0.4, the left
// foot is at mid-stance at 0.7 (the right foot half a cycle later).
constexpr double kLeftHeelStrikePhase = kSwingShare / 2.0;
constexpr double kLeftMidStancePhase = (kSwingShare + kHalfStanceShare) / 2.0;
// The pelvis moves ~2 cm towards the stance foot (side-to-side excursion of walking, 3-5 cm).
constexpr double kSwayPerHeight = 0.012;
// A swinging ankle rises ~5 cm (for 1.75 m) above its straight path: toe clearance.
constexpr double kClearancePerHeight = 0.03;
// The pelvis stays low enough for each leg to reach its ankle within 99.5 % of its length:
// the knee never locks, the hip-to-ankle distance never reaches the singular straight leg.
constexpr double kReachMargin = 0.995;
// Times in a step period at which the legs' reach is checked to find how far the pelvis sinks.
constexpr int kReachSamples = 40;
// Sinking factors below this are too small to carry a reach deficit (they are near mid-stance,
// where the stance leg stands under the hip and reaches from the top height anyway).
constexpr double kLeastSinking = 0.05;
// Extra elbow flexion on the forward swing of an arm at cruising speed.
constexpr double kSwingElbowBend = 0.3;  // rad

// The pelvis' sinking about a landing, as a fraction of its depth, `from_landing` step periods
// away from it: a cos^2 bell from the other foot's mid-stance before (0.4 step period earlier)
// to this foot's mid-stance after (0.6 later). Successive bells tile the time and join with zero
// slope, so the pelvis height is C1, highest at every mid-stance, lowest at every landing.
double sinking(double from_landing) {
  constexpr double kBefore = 1.0 - kHalfStanceShare, kAfter = kHalfStanceShare;
  if (from_landing <= -kBefore || from_landing >= kAfter) return 0.0;
  const double c = std::cos(M_PI / 2.0 * from_landing / (from_landing < 0.0 ? kBefore : kAfter));
  return c * c;
}
}  // namespace

CruiseProfile::CruiseProfile(double cruise_speed, double move_time, double ramp_time)
    : cruise_speed_(cruise_speed), move_time_(move_time), ramp_time_(std::min(ramp_time, move_time / 2.0)) {
  if (!(move_time >= 0.0) || !(ramp_time >= 0.0)) {
    throw std::invalid_argument("CruiseProfile: negative move or ramp time");
  }
}

double CruiseProfile::distance(double t) const {
  if (ramp_time_ <= 0.0) return cruise_speed_ * std::clamp(t, 0.0, move_time_);
  const double speeding_up = cruise_speed_ * ramp_time_ * smoothstepIntegral(t / ramp_time_);
  const double cruising = cruise_speed_ * std::clamp(t - ramp_time_, 0.0, move_time_ - 2.0 * ramp_time_);
  const double slowing_down =
      cruise_speed_ * ramp_time_ *
      (0.5 - smoothstepIntegral((move_time_ - std::clamp(t, move_time_ - ramp_time_, move_time_)) / ramp_time_));
  return speeding_up + cruising + slowing_down;
}

double CruiseProfile::speedRatio(double t) const {
  if (t < 0.0 || t > move_time_) return 0.0;
  if (ramp_time_ <= 0.0) return 1.0;
  return std::min(smoothstep(t / ramp_time_), smoothstep((move_time_ - t) / ramp_time_));
}

SteppingGait::SteppingGait(SteppingGaitParams params, const BodyProportions& body)
    : params_(std::move(params)), body_(body) {
  if (!params_.path || !(params_.step_period > 0.0) || !(params_.start_time > 0.0)) {
    throw std::invalid_argument("SteppingGait: needs a path, a positive step period and start time");
  }
  const double infinity = std::numeric_limits<double>::infinity();
  const double period = params_.step_period;
  const double move_end = params_.start_time + params_.profile.moveTime();
  for (int side : {kLeftSide, kRightSide}) {
    footprints_[side].push_back(footprintAt(0.0, side, 0.0, infinity));
  }
  // Alternate feet, left first, until both stand where the path ends.
  double previous_mid_stance = -infinity;
  for (int step = 0;; ++step) {
    const int side = step % 2 == 0 ? kLeftSide : kRightSide;
    const double lift = params_.start_time + step * period;
    const double land = lift + kSwingShare * period;
    const double mid_stance = land + kHalfStanceShare * period;
    Footprint& leaving = footprints_[side].back();
    leaving.lift = lift;
    leaving.heel_rise = params_.heel_rise * params_.profile.speedRatio(lift - params_.start_time);
    footprints_[side].push_back(footprintAt(mid_stance, side, land, infinity));
    footprints_[side].back().heel_strike =
        params_.heel_strike * params_.profile.speedRatio(land - params_.start_time);
    if (mid_stance >= move_end && previous_mid_stance >= move_end) break;
    previous_mid_stance = mid_stance;
  }
  planSinking();
  if (lastLanding() > params_.end_time - params_.start_time) {
    throw std::invalid_argument("SteppingGait: the last step lands at " + std::to_string(lastLanding()) +
                                " s, after " + std::to_string(params_.end_time - params_.start_time) + " s");
  }
}

SteppingGait::Footprint SteppingGait::footprintAt(double time_of_mid_stance, int side, double land,
                                                  double lift) const {
  const double since_start = time_of_mid_stance - params_.start_time;
  const Stance stance = params_.path(params_.profile.distance(since_start));
  const double half_width =
      body_.hip_width / 2.0 * (1.0 - params_.narrowing * params_.profile.speedRatio(since_start));
  Footprint footprint;
  footprint.position = stance.position + sideSign(side) * half_width * leftOf(stance.heading);
  footprint.yaw = stance.heading;
  footprint.land = land;
  footprint.lift = lift;
  footprint.heel_strike = 0.0;
  footprint.heel_rise = 0.0;
  return footprint;
}

double SteppingGait::lastLanding() const {
  return std::max(footprints_[kLeftSide].back().land, footprints_[kRightSide].back().land);
}

double SteppingGait::ankleLift(const Footprint& footprint, double t) const {
  // The foot lands on its heel and is flat kFootFlatShare of a step period later.
  const double flattening =
      footprint.heel_strike * (1.0 - smoothstep((t - footprint.land) / (kFootFlatShare * params_.step_period)));
  if (footprint.heel_rise <= 0.0) return flattening;
  // The heel rises during the second half of the stance (at most 0.6 step period: from
  // mid-stance in steady walking) and is highest at toe-off.
  const double rise_time =
      std::min(kHalfStanceShare * params_.step_period, (footprint.lift - footprint.land) / 2.0);
  return flattening + footprint.heel_rise * smoothstep((t - (footprint.lift - rise_time)) / rise_time);
}

Eigen::Vector3d SteppingGait::ankleAt(int side, double t, double& yaw) const {
  const std::vector<Footprint>& prints = footprints_[side];
  size_t current = 0;  // the footprint stood on, or being stepped onto
  while (current + 1 < prints.size() && t >= prints[current].lift) ++current;
  const Footprint& to = prints[current];
  if (t >= to.land) {
    yaw = to.yaw;
    return Eigen::Vector3d(to.position.x(), to.position.y(), body_.ankle_height + ankleLift(to, t));
  }
  const Footprint& from = prints[current - 1];
  const double progress = (t - from.lift) / (to.land - from.lift);
  const double eased = smoothstep(progress);
  const Eigen::Vector2d ground = from.position + eased * (to.position - from.position);
  const double lift = std::sin(M_PI * progress);
  const double height = body_.ankle_height + (1.0 - eased) * from.heel_rise + eased * to.heel_strike +
                        kClearancePerHeight * body_.height() * lift * lift;
  yaw = from.yaw + eased * (to.yaw - from.yaw);
  return Eigen::Vector3d(ground.x(), ground.y(), height);
}

double SteppingGait::activity(double t) const {
  return smoothstep(t / params_.start_time) * smoothstep((params_.end_time - t) / params_.start_time);
}

Stance SteppingGait::pelvisStance(double t) const {
  const double since_start = t - params_.start_time;
  Stance stance = params_.path(params_.profile.distance(since_start));
  const double phase = since_start / (2.0 * params_.step_period);  // gait cycles
  const double sway = kSwayPerHeight * body_.height() * activity(t) *
                      std::cos(2.0 * M_PI * (phase - kLeftMidStancePhase));
  stance.position += sway * leftOf(stance.heading);
  return stance;
}

double SteppingGait::highestReachingPelvis(double t) const {
  const Stance pelvis = pelvisStance(t);
  BodyPose pose;
  pose.pelvis = Eigen::Vector3d(pelvis.position.x(), pelvis.position.y(), 0.0);
  pose.heading = pelvis.heading;
  const double reach = kReachMargin * body_.legLength();
  double height = std::numeric_limits<double>::infinity();
  for (int side : {kLeftSide, kRightSide}) {
    double yaw;
    const Eigen::Vector3d ankle = ankleAt(side, t, yaw);
    const Eigen::Vector3d hip = hipJoint(pose, body_, side);
    const double horizontal = std::hypot(hip.x() - ankle.x(), hip.y() - ankle.y());
    height = std::min(height, ankle.z() + std::sqrt(std::max(0.0, reach * reach - horizontal * horizontal)));
  }
  return height;
}

void SteppingGait::planSinking() {
  const double period = params_.step_period;
  // The top of the wave: what the legs reach at every mid-stance (the stance hip stands a few cm
  // outside its foot there).
  top_height_ = body_.ankle_height + kReachMargin * body_.legLength();
  for (int side : {kLeftSide, kRightSide}) {
    for (size_t i = 1; i < footprints_[side].size(); ++i) {
      const double landing = footprints_[side][i].land;
      for (double mid_stance : {landing - (1.0 - kHalfStanceShare) * period, landing + kHalfStanceShare * period}) {
        top_height_ = std::min(top_height_, highestReachingPelvis(mid_stance));
      }
    }
  }
  for (int side : {kLeftSide, kRightSide}) {
    for (size_t i = 1; i < footprints_[side].size(); ++i) {
      const double landing = footprints_[side][i].land;
      // As deep as the most demanding moment between the mid-stances around the landing needs.
      double depth = 0.0;
      for (int sample = 0; sample <= kReachSamples; ++sample) {
        const double from_landing = static_cast<double>(sample) / kReachSamples - (1.0 - kHalfStanceShare);
        const double share = sinking(from_landing);
        if (share < kLeastSinking) continue;
        const double t = landing + from_landing * period;
        depth = std::max(depth, (top_height_ - highestReachingPelvis(t)) / share);
      }
      landings_.emplace_back(landing, depth);
    }
  }
}

double SteppingGait::pelvisHeight(double t) const {
  double height = top_height_;
  for (const auto& [landing, depth] : landings_) height -= depth * sinking((t - landing) / params_.step_period);
  const double standing = body_.standingPelvisHeight();
  return standing + activity(t) * (height - standing);
}

BodyPose SteppingGait::poseAt(double t) const {
  const double since_start = t - params_.start_time;
  const double speed_ratio = params_.profile.speedRatio(since_start);
  const double phase = since_start / (2.0 * params_.step_period);  // gait cycles
  const Stance pelvis = pelvisStance(t);

  BodyPose pose = standingPose(pelvis, body_);
  pose.pelvis.z() = pelvisHeight(t);
  pose.trunk_flexion = params_.trunk_lean * speed_ratio;
  pose.head_flexion = -pose.trunk_flexion;  // eyes on the path
  // The arms swing against the legs: the right arm is forwards when the left heel strikes.
  const double swing = std::cos(2.0 * M_PI * (phase - kLeftHeelStrikePhase));
  for (int side : {kLeftSide, kRightSide}) {
    const double forwards = side == kRightSide ? swing : -swing;
    pose.arms[side].flexion = params_.arm_swing * speed_ratio * forwards;
    pose.arms[side].bend = kRestingElbowBend + kSwingElbowBend * speed_ratio * (1.0 + forwards) / 2.0;
  }
  std::array<Eigen::Vector3d, 2> ankles;
  std::array<double, 2> yaws;
  for (int side : {kLeftSide, kRightSide}) ankles[side] = ankleAt(side, t, yaws[side]);
  placeFeet(pose, body_, ankles, yaws);
  return pose;
}

}  // namespace skeleton_fusion::sim
