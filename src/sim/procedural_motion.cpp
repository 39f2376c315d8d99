#include "skeleton_fusion/sim/procedural_motion.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <utility>

#include "skeleton_fusion/sim/easing.h"
#include "skeleton_fusion/sim/stepping_gait.h"

namespace skeleton_fusion::sim {

namespace {
const std::vector<std::string> kMotionNames = {"walk_circle", "turn_in_place", "squats",      "arms",
                                               "bend_to_floor", "random_poses", "demo",   "walk_line",
                                               "visit"};

// --- Locomotion ------------------------------------------------------------------------------
constexpr double kGaitStartTime = 0.5;   // s of weight shift before the first step (and settling after)
constexpr double kCruiseRampTime = 1.0;  // s to reach cruising speed, and to stop again
constexpr double kGaitSettleTime = 1.5;  // s left after the path's end for the feet to close up
// Each speed ramp is worth half its time of cruising.
static_assert(kWalkStartStopTime == 2.0 * kGaitStartTime + 2.0 * (kCruiseRampTime / 2.0) + kGaitSettleTime,
              "walk_circle's time budget");
// Steps are kStepLengthPerHeight x H long at kReferenceSpeed, growing with the speed's square root.
constexpr double kStepLengthPerHeight = 0.29;
constexpr double kReferenceSpeed = 1.0;  // m/s
constexpr double kWalkHeelStrikePerHeight = 0.01;  // ~2 cm: the foot lands heel first, toes up
constexpr double kWalkHeelRisePerHeight = 0.034;  // ~6 cm at toe-off: the foot rolls onto the toes
constexpr double kWalkNarrowing = 0.4;   // walking feet land 0.6 hip widths apart (~11 cm)
constexpr double kWalkArmSwing = 0.3;    // rad of shoulder flexion either way
constexpr double kWalkTrunkLean = 0.05;  // rad forwards
// m/s. Faster, the long steps of feet without toes would make the pelvis bob over 7 cm.
constexpr double kMinWalkingSpeed = 0.5, kMaxWalkingSpeed = 1.2;
constexpr double kMinCircleRadius = 0.5, kMaxCircleRadius = 1.5;  // m
constexpr double kWalkLineDefaultLength = 3.0;  // m: across a 3-sensor rig's shared view
constexpr double kVisitWalk = 1.5;          // m walked in, and out again
constexpr double kVisitDefaultStand = 5.0;  // s standing at the origin
constexpr double kMinVisitStand = 1.0;      // s
constexpr double kTurnRate = M_PI / 3.0;   // rad/s cruising (60 deg/s)
constexpr double kTurnStepPeriod = 0.5;    // s between the lift-offs of alternate feet
constexpr double kDemoTurnAngle = 2.75 * M_PI;  // nominal: a full turn and three quarters, to face +x

// --- Poses -----------------------------------------------------------------------------------
// Winter's segment table: head, arms and trunk (HAT) are 0.678 of the body mass, their centre
// 0.626 of the way from the hips to the shoulders; the legs are the remaining 0.322.
constexpr double kHatMassShare = 0.678;
constexpr double kHatCentreShare = 0.626;
constexpr double kLegMassShare = 1.0 - kHatMassShare;
constexpr double kRestTime = 0.5;  // s standing still at both ends of the non-stepping motions
// A pose is reachable when each hip is within 99 % of the leg's length of its planted ankle.
constexpr double kPoseReachMargin = 0.99;

constexpr double kSquatPeriod = 3.0;          // s per squat (nominal)
constexpr double kSquatsDefaultDuration = 2.0 * kRestTime + 3.0 * kSquatPeriod;  // three squats
constexpr double kMinSquatPeriod = 1.5;       // s
constexpr double kSquatDepthPerHeight = 0.24; // hips down 0.42 m for 1.75 m: thighs ~horizontal
constexpr double kSquatTrunkFlexion = 0.6;    // rad
constexpr double kSquatArmFlexion = 1.45;     // rad: the arms forwards, just below the horizontal
constexpr double kSquatElbowBend = 0.15;      // rad

constexpr double kBendDefaultDuration = 8.0;        // s; the key times below are for it
constexpr double kBendKneeDropPerHeight = 0.03;     // pelvis down 5 cm: knees bent ~25 deg
constexpr double kBendWristHeightPerHeight = 0.06;  // 0.1 m: the fingers (0.108 H) reach the floor
constexpr double kBendElbowBend = 0.1;              // rad, arms almost straight
constexpr double kBendHeadExtension = 0.5;          // rad: the head lifted to look ahead

constexpr double kArmsDefaultDuration = 11.0;  // s; the key times below are for it
constexpr double kArmsRaisedAbduction = 2.9;   // rad (166 deg): the hands above the head
constexpr double kArmsRaisedFlexion = 0.1;     // rad, a little in front of the body
constexpr double kArmsRaisedElbowBend = 0.15;  // rad
constexpr double kWaveAbduction = 1.5;         // rad: the upper arm out sideways
constexpr double kWaveExternalRotation = 1.3;  // rad: the forearm upright
constexpr double kWaveElbowBend = 1.4;         // rad, the middle of the wave
constexpr double kWaveAmplitude = 0.35;        // rad of elbow swing either way
constexpr double kWaveFrequency = 1.5;         // Hz
constexpr double kWaveFadeTime = 0.4;          // s for the wave to start and to die away

constexpr double kRandomKeyInterval = 2.0;  // s between random poses (nominal)
constexpr double kRandomDefaultDuration = 6.0 * kRandomKeyInterval;  // five random poses
constexpr double kRandomCrouchPerHeight = 0.08;  // up to 0.14 m of knee bend

// A motion as a pose over time, before sampling.
struct Clip {
  double duration = 0.0;
  std::function<BodyPose(double)> pose;  // for t in [0, duration]
  Stance end;                            // where the body stands at the end
};

struct Keyframe {
  double time;
  BodyPose pose;
};

double uniformIn(std::mt19937& random, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(random);
}

void requireDuration(const std::string& name, double duration, double minimum) {
  if (duration < minimum) {
    throw std::invalid_argument(name + " needs at least " + std::to_string(minimum) + " s, not " +
                                std::to_string(duration) + " s");
  }
}

// The pose between keyframes (sorted by time), eased by smoothstep from each to the next, so the
// body is at rest on every keyframe; before the first and after the last, those.
BodyPose keyframedPose(const std::vector<Keyframe>& keys, double t) {
  if (t <= keys.front().time) return keys.front().pose;
  for (size_t i = 1; i < keys.size(); ++i) {
    if (t <= keys[i].time) {
      const Keyframe& from = keys[i - 1];
      const Keyframe& to = keys[i];
      return blended(from.pose, to.pose, smoothstep((t - from.time) / (to.time - from.time)));
    }
  }
  return keys.back().pose;
}

// The pose with its legs set to keep the feet where they stand at `stance`.
BodyPose withFeetAt(BodyPose pose, const Stance& stance, const BodyProportions& body) {
  placeFeet(pose, body, {standingAnkle(stance, body, kLeftSide), standingAnkle(stance, body, kRightSide)},
            {stance.heading, stance.heading});
  return pose;
}

// How far (m, along the heading, negative = backwards) the pelvis moves to keep the centre of
// mass above the feet when the trunk leans forwards by `trunk_flexion`: the HAT's centre moves
// forwards by kHatCentreShare x trunk x sin(flexion) relative to the pelvis; the legs' centre
// moves about half as far as the pelvis (the feet stay put).
double balancingPelvisShift(double trunk_flexion, const BodyProportions& body) {
  return -kHatMassShare * kHatCentreShare * body.trunk_length * std::sin(trunk_flexion) /
         (kHatMassShare + kLegMassShare / 2.0);
}

// The highest pelvis (not above standing) from which both legs reach the ankles of `stance`
// with margin, for the pose's pelvis position across the floor and heading.
double highestReachingPelvis(const BodyPose& pose, const Stance& stance, const BodyProportions& body) {
  double height = body.standingPelvisHeight();
  const double reach = kPoseReachMargin * body.legLength();
  for (int side : {kLeftSide, kRightSide}) {
    const Eigen::Vector3d hip = hipJoint(pose, body, side);
    const Eigen::Vector3d ankle = standingAnkle(stance, body, side);
    const double horizontal = std::hypot(hip.x() - ankle.x(), hip.y() - ankle.y());
    height = std::min(height, ankle.z() + std::sqrt(std::max(0.0, reach * reach - horizontal * horizontal)));
  }
  return height;
}

// Moves the pelvis along the stance's heading.
void shiftPelvis(BodyPose& pose, const Stance& stance, double forwards) {
  const Eigen::Vector2d shift = forwards * forwardOf(stance.heading);
  pose.pelvis.x() += shift.x();
  pose.pelvis.y() += shift.y();
}

// A clip of keyframed upper-body and pelvis motion on feet planted at `start`.
Clip plantedClip(double duration, const Stance& start, const BodyProportions& body, std::vector<Keyframe> keys,
                 std::function<void(BodyPose&, double)> overlay = nullptr) {
  Clip clip;
  clip.duration = duration;
  clip.end = start;
  clip.pose = [keys = std::move(keys), overlay = std::move(overlay), start, body](double t) {
    BodyPose pose = keyframedPose(keys, t);
    if (overlay) overlay(pose, t);
    return withFeetAt(pose, start, body);
  };
  return clip;
}

// --- The motions -----------------------------------------------------------------------------

double stepPeriodFor(double speed, const BodyProportions& body) {
  const double step_length = kStepLengthPerHeight * body.height() * std::sqrt(speed / kReferenceSpeed);
  return step_length / speed;
}

Clip gaitClip(SteppingGaitParams params, double duration, const BodyProportions& body) {
  params.start_time = kGaitStartTime;
  params.end_time = duration;
  const SteppingGait gait(std::move(params), body);
  Clip clip;
  clip.duration = duration;
  clip.end = gait.endStance();
  clip.pose = [gait](double t) { return gait.poseAt(t); };
  return clip;
}

void requireWalkingSpeed(const std::string& name, double speed) {
  if (!(speed >= kMinWalkingSpeed && speed <= kMaxWalkingSpeed)) {
    throw std::invalid_argument(name + ": walking speed " + std::to_string(speed) + " m/s is not in [" +
                                std::to_string(kMinWalkingSpeed) + ", " + std::to_string(kMaxWalkingSpeed) + "]");
  }
}

// Steps, feet, arms and trunk of a walk at options.walking_speed.
void setWalkingStyle(const ProceduralOptions& options, SteppingGaitParams* params) {
  params->step_period = stepPeriodFor(options.walking_speed, options.proportions);
  params->narrowing = kWalkNarrowing;
  params->heel_strike = kWalkHeelStrikePerHeight * options.proportions.height();
  params->heel_rise = kWalkHeelRisePerHeight * options.proportions.height();
  params->arm_swing = kWalkArmSwing;
  params->trunk_lean = kWalkTrunkLean;
}

double walkCircleDefaultDuration(const ProceduralOptions& options) {
  return 2.0 * M_PI * options.circle_radius / options.walking_speed + kWalkStartStopTime;
}

Clip walkCircle(const ProceduralOptions& options, double duration, const Stance& start) {
  const double speed = options.walking_speed, radius = options.circle_radius;
  requireWalkingSpeed("walk_circle", speed);
  if (!(radius >= kMinCircleRadius && radius <= kMaxCircleRadius)) {
    throw std::invalid_argument("walk_circle: circle radius " + std::to_string(radius) + " m is not in [" +
                                std::to_string(kMinCircleRadius) + ", " + std::to_string(kMaxCircleRadius) + "]");
  }
  requireDuration("walk_circle", duration, kWalkStartStopTime + kCruiseRampTime);
  // Counter-clockwise: the circle's centre is on the walker's left.
  const Eigen::Vector2d centre = start.position + radius * leftOf(start.heading);
  const double start_angle = start.heading - M_PI / 2.0;  // of the start, seen from the centre
  SteppingGaitParams params;
  params.path = [centre, radius, start_angle](double arc_length) {
    const double angle = start_angle + arc_length / radius;
    Stance stance;
    stance.position = centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    stance.heading = angle + M_PI / 2.0;
    return stance;
  };
  const double move_time = duration - (2.0 * kGaitStartTime + kGaitSettleTime);
  params.profile = CruiseProfile(speed, move_time, kCruiseRampTime);
  setWalkingStyle(options, &params);
  return gaitClip(std::move(params), duration, options.proportions);
}

double walkLineDefaultDuration(const ProceduralOptions& options) {
  return kWalkLineDefaultLength / options.walking_speed + kWalkStartStopTime;
}

// Straight ahead from `start` for `duration`, covering the cruise profile's distance (as
// walk_circle's).
Clip walkLine(const ProceduralOptions& options, double duration, const Stance& start) {
  const double speed = options.walking_speed;
  requireWalkingSpeed("walk_line", speed);
  requireDuration("walk_line", duration, kWalkStartStopTime + kCruiseRampTime);
  const double move_time = duration - (2.0 * kGaitStartTime + kGaitSettleTime);
  SteppingGaitParams params;
  params.profile = CruiseProfile(speed, move_time, kCruiseRampTime);
  params.path = [start](double distance) {
    Stance stance = start;
    stance.position += distance * forwardOf(start.heading);
    return stance;
  };
  setWalkingStyle(options, &params);
  return gaitClip(std::move(params), duration, options.proportions);
}

// walk_line's start: half its distance behind the origin, facing +x.
Stance lineStart(const ProceduralOptions& options, double duration) {
  const double move_time = duration - (2.0 * kGaitStartTime + kGaitSettleTime);
  Stance stance;
  stance.position.x() = -CruiseProfile(options.walking_speed, move_time, kCruiseRampTime).totalDistance() / 2.0;
  return stance;
}

double turnDefaultDuration(double angle) {
  return angle / kTurnRate + kCruiseRampTime + 2.0 * kGaitStartTime + kGaitSettleTime;
}

Clip turnInPlace(const ProceduralOptions& options, double duration, double angle, const Stance& start) {
  requireDuration("turn_in_place", duration, 2.0 * kGaitStartTime + kGaitSettleTime + 2.0 * kCruiseRampTime);
  SteppingGaitParams params;
  params.path = [start](double turned) {
    Stance stance = start;
    stance.heading += turned;
    return stance;
  };
  const double move_time = duration - (2.0 * kGaitStartTime + kGaitSettleTime);
  params.profile = CruiseProfile(angle / (move_time - kCruiseRampTime), move_time, kCruiseRampTime);
  params.step_period = kTurnStepPeriod;
  return gaitClip(std::move(params), duration, options.proportions);
}

Clip squats(const ProceduralOptions& options, double duration, const Stance& start) {
  const BodyProportions& body = options.proportions;
  const double active = duration - 2.0 * kRestTime;
  requireDuration("squats", duration, 2.0 * kRestTime + kMinSquatPeriod);
  const int count = std::max(1, static_cast<int>(std::lround(active / kSquatPeriod)));
  const double period = active / count;

  const BodyPose standing = standingPose(start, body);
  BodyPose bottom = standing;
  bottom.pelvis.z() -= kSquatDepthPerHeight * body.height();
  bottom.trunk_flexion = kSquatTrunkFlexion;
  bottom.head_flexion = -kSquatTrunkFlexion / 2.0;  // the gaze stays ahead
  shiftPelvis(bottom, start, balancingPelvisShift(kSquatTrunkFlexion, body));
  for (LimbAngles& arm : bottom.arms) {
    arm.flexion = kSquatArmFlexion;
    arm.bend = kSquatElbowBend;
  }
  std::vector<Keyframe> keys = {{0.0, standing}, {kRestTime, standing}};
  for (int i = 0; i < count; ++i) {
    keys.push_back({kRestTime + (i + 0.5) * period, bottom});
    keys.push_back({kRestTime + (i + 1.0) * period, standing});
  }
  keys.push_back({duration, standing});
  return plantedClip(duration, start, body, std::move(keys));
}

Clip bendToFloor(const ProceduralOptions& options, double duration, const Stance& start) {
  const BodyProportions& body = options.proportions;
  requireDuration("bend_to_floor", duration, kBendDefaultDuration / 2.0);
  const BodyPose standing = standingPose(start, body);
  BodyPose bottom = standing;
  bottom.pelvis.z() -= kBendKneeDropPerHeight * body.height();
  // The arms hang plumb; the trunk bends until the wrists are at the wanted height.
  const double arm_reach = std::sqrt(body.upper_arm * body.upper_arm + body.forearm * body.forearm +
                                     2.0 * body.upper_arm * body.forearm * std::cos(kBendElbowBend));
  const double shoulder_height = kBendWristHeightPerHeight * body.height() + arm_reach;
  const double flexion =
      std::acos(std::clamp((shoulder_height - bottom.pelvis.z()) / body.trunk_length, -1.0, 1.0));
  bottom.trunk_flexion = flexion;
  bottom.head_flexion = -kBendHeadExtension;
  shiftPelvis(bottom, start, balancingPelvisShift(flexion, body));
  for (LimbAngles& arm : bottom.arms) {
    arm.flexion = flexion;
    arm.bend = kBendElbowBend;
  }
  // At the default duration: rest 0.5 s, down 2.5 s, hold 1 s, up 2.5 s, rest 1.5 s.
  const double scale = duration / kBendDefaultDuration;
  std::vector<Keyframe> keys = {{0.0, standing},      {0.5 * scale, standing}, {3.0 * scale, bottom},
                                {4.0 * scale, bottom}, {6.5 * scale, standing}, {duration, standing}};
  return plantedClip(duration, start, body, std::move(keys));
}

Clip arms(const ProceduralOptions& options, double duration, const Stance& start) {
  const BodyProportions& body = options.proportions;
  requireDuration("arms", duration, kArmsDefaultDuration / 2.0);
  const BodyPose standing = standingPose(start, body);
  BodyPose raised = standing;
  for (LimbAngles& arm : raised.arms) {
    arm.abduction = kArmsRaisedAbduction;
    arm.flexion = kArmsRaisedFlexion;
    arm.bend = kArmsRaisedElbowBend;
  }
  BodyPose waving = standing;
  LimbAngles& wave_arm = waving.arms[kRightSide];
  wave_arm.abduction = kWaveAbduction;
  wave_arm.internal_rotation = -kWaveExternalRotation;
  wave_arm.bend = kWaveElbowBend;

  // At the default duration: rest 0.5 s, both arms up 2 s, hold 0.5 s, down 2 s, the right arm
  // out 1 s, waving 3.5 s, down 1 s, rest 0.5 s.
  const double scale = duration / kArmsDefaultDuration;
  const double wave_start = 6.0 * scale, wave_end = 9.5 * scale;
  std::vector<Keyframe> keys = {{0.0, standing},          {0.5 * scale, standing}, {2.5 * scale, raised},
                                {3.0 * scale, raised},    {5.0 * scale, standing}, {wave_start, waving},
                                {wave_end, waving},       {10.5 * scale, standing}, {duration, standing}};
  // The wave swings the elbow, fading in and out so that it starts and ends at rest.
  auto wave = [wave_start, wave_end](BodyPose& pose, double t) {
    const double fade = smoothstep((t - wave_start) / kWaveFadeTime) * smoothstep((wave_end - t) / kWaveFadeTime);
    pose.arms[kRightSide].bend += kWaveAmplitude * fade * std::sin(2.0 * M_PI * kWaveFrequency * (t - wave_start));
  };
  return plantedClip(duration, start, body, std::move(keys), wave);
}

// A random arm within the shoulder's and elbow's range of motion. Flexion and abduction are
// drawn until the upper arm points no more than 35 deg behind the trunk's frontal plane
// (horizontal extension is limited); its direction is (sin f cos a, side * sin a, -cos f cos a).
LimbAngles randomArm(std::mt19937& random) {
  auto uniform = [&random](double low, double high) { return uniformIn(random, low, high); };
  const double most_behind = -std::sin(35.0 * M_PI / 180.0);
  LimbAngles arm;
  do {
    arm.flexion = uniform(-0.5, 2.8);    // 30 deg back to 160 deg forwards-up
    arm.abduction = uniform(0.05, 2.6);  // out to 150 deg
  } while (std::sin(arm.flexion) * std::cos(arm.abduction) < most_behind);
  arm.internal_rotation = uniform(-0.8, 0.4);
  arm.bend = uniform(0.05, 2.3);  // up to 130 deg
  return arm;
}

BodyPose randomPose(std::mt19937& random, const Stance& stance, const BodyProportions& body) {
  auto uniform = [&random](double low, double high) { return uniformIn(random, low, high); };
  BodyPose pose = standingPose(stance, body);
  pose.heading = stance.heading + uniform(-0.35, 0.35);  // pelvis turned over the planted feet
  pose.trunk_flexion = uniform(-0.15, 0.9);              // 9 deg back to 52 deg forwards
  pose.trunk_twist = uniform(-0.4, 0.4);
  pose.head_flexion = uniform(-0.35, 0.5);
  pose.head_tilt = uniform(-0.3, 0.3);
  for (LimbAngles& arm : pose.arms) arm = randomArm(random);
  // The weight shifts a little about the balanced position.
  shiftPelvis(pose, stance, balancingPelvisShift(pose.trunk_flexion, body) + uniform(-0.03, 0.03));
  const Eigen::Vector2d sideways = uniform(-0.05, 0.05) * leftOf(stance.heading);
  pose.pelvis.x() += sideways.x();
  pose.pelvis.y() += sideways.y();
  pose.pelvis.z() = highestReachingPelvis(pose, stance, body) - uniform(0.0, kRandomCrouchPerHeight * body.height());
  return pose;
}

Clip randomPoses(const ProceduralOptions& options, double duration, const Stance& start) {
  const BodyProportions& body = options.proportions;
  requireDuration("random_poses", duration, 1.5 * kRandomKeyInterval);  // two intervals at least
  const int intervals = static_cast<int>(std::lround(duration / kRandomKeyInterval));
  std::mt19937 random(options.seed);
  const BodyPose standing = standingPose(start, body);
  std::vector<Keyframe> keys = {{0.0, standing}};
  for (int i = 1; i < intervals; ++i) keys.push_back({duration * i / intervals, randomPose(random, start, body)});
  keys.push_back({duration, standing});
  return plantedClip(duration, start, body, std::move(keys));
}

// The time rounded to the frame grid of `rate`: clips end on a frame, so the last frame is the
// final rest pose, and the demo's parts begin on frames.
double onFrameGrid(double t, double rate) { return std::round(t * rate) / rate; }

// walk_circle's start: on the circle around the origin, facing along it counter-clockwise.
Stance circleStart(const ProceduralOptions& options) {
  Stance stance;
  stance.position = Eigen::Vector2d(options.circle_radius, 0.0);
  stance.heading = M_PI / 2.0;
  return stance;
}

constexpr double kDemoSquatsDuration = 2.0 * kRestTime + 2.0 * kSquatPeriod;  // two squats

// The demo's parts, each starting where the previous one ended.
std::vector<std::pair<std::string, Clip>> demoClips(const ProceduralOptions& options) {
  const std::vector<double> defaults = {walkCircleDefaultDuration(options), turnDefaultDuration(kDemoTurnAngle),
                                        kDemoSquatsDuration, kArmsDefaultDuration};
  double total = 0.0;
  for (double duration : defaults) total += duration;
  const double scale = options.duration > 0.0 ? options.duration / total : 1.0;

  // The parts' boundaries (not their durations) are put on the frame grid, so the whole lasts
  // its duration rounded to the grid.
  std::vector<double> durations;
  double end_before = 0.0, unrounded_end = 0.0;
  for (double duration : defaults) {
    unrounded_end += scale * duration;
    const double end = onFrameGrid(unrounded_end, options.rate);
    durations.push_back(end - end_before);
    end_before = end;
  }
  std::vector<std::pair<std::string, Clip>> parts;
  parts.emplace_back("walk_circle", walkCircle(options, durations[0], circleStart(options)));
  // A full turn to the left and on until facing +x, where the rigs' frontal sensor stands (three
  // quarters more after one lap), so that the squats and arms are seen from the front by it.
  const Stance walked = parts.back().second.end;
  const double towards_frontal_sensor = 0.0;
  double beyond_full_turn = std::remainder(towards_frontal_sensor - walked.heading, 2.0 * M_PI);
  if (beyond_full_turn < 0.0) beyond_full_turn += 2.0 * M_PI;
  parts.emplace_back("turn_in_place",
                     turnInPlace(options, durations[1], 2.0 * M_PI + beyond_full_turn, walked));
  parts.emplace_back("squats", squats(options, durations[2], parts.back().second.end));
  parts.emplace_back("arms", arms(options, durations[3], parts.back().second.end));
  return parts;
}

// The clips one after the other (each begins where the previous one ended).
Clip sequence(const std::vector<Clip>& clips) {
  std::vector<std::pair<double, Clip>> parts;  // start time, clip
  double start = 0.0;
  for (const Clip& clip : clips) {
    parts.emplace_back(start, clip);
    start += clip.duration;
  }
  Clip whole;
  whole.duration = start;
  whole.end = parts.back().second.end;
  whole.pose = [parts](double t) {
    for (const auto& [part_start, clip] : parts) {
      if (t <= part_start + clip.duration) return clip.pose(std::max(0.0, t - part_start));
    }
    return parts.back().second.pose(parts.back().second.duration);
  };
  return whole;
}

Clip demo(const ProceduralOptions& options) {
  std::vector<Clip> clips;
  for (auto& part : demoClips(options)) clips.push_back(std::move(part.second));
  return sequence(clips);
}

// visit: in from (-kVisitWalk, 0) to the origin facing +x, standing there, a half turn to the
// left, and back out to where it came from.
Clip visit(const ProceduralOptions& options) {
  const double walk = onFrameGrid(kVisitWalk / options.walking_speed + kWalkStartStopTime, options.rate);
  const double turn = onFrameGrid(turnDefaultDuration(M_PI), options.rate);
  const double stand = onFrameGrid(options.duration > 0.0 ? options.duration - 2.0 * walk - turn
                                                          : kVisitDefaultStand, options.rate);
  requireDuration("visit", 2.0 * walk + turn + stand, 2.0 * walk + turn + kMinVisitStand);
  Stance outside;
  outside.position.x() = -kVisitWalk;
  const Clip in = walkLine(options, walk, outside);
  const BodyPose standing = standingPose(in.end, options.proportions);
  const Clip still = plantedClip(stand, in.end, options.proportions, {{0.0, standing}, {stand, standing}});
  const Clip round = turnInPlace(options, turn, M_PI, still.end);
  return sequence({in, still, round, walkLine(options, walk, round.end)});
}

void validate(const ProceduralOptions& options) {
  if (!(options.rate > 0.0) || !std::isfinite(options.rate)) {
    throw std::invalid_argument("procedural motion: rate " + std::to_string(options.rate) + " Hz must be positive");
  }
  if (!(options.duration >= 0.0) || !std::isfinite(options.duration)) {
    throw std::invalid_argument("procedural motion: duration " + std::to_string(options.duration) +
                                " s must be 0 (the default) or positive");
  }
  const BodyProportions& body = options.proportions;
  for (double length : {body.ankle_height, body.shank, body.thigh, body.trunk_length, body.neck_to_head,
                        body.head_centre_to_top, body.upper_arm, body.forearm, body.shoulder_width, body.hip_width}) {
    if (!(length > 0.0) || !std::isfinite(length)) {
      throw std::invalid_argument("procedural motion: every body proportion must be a positive length");
    }
  }
}

Clip clipNamed(const std::string& name, const ProceduralOptions& options) {
  const Stance origin;  // at the origin, facing +x
  auto duration_or = [&options](double fallback) {
    return onFrameGrid(options.duration > 0.0 ? options.duration : fallback, options.rate);
  };
  if (name == "walk_circle") {
    return walkCircle(options, duration_or(walkCircleDefaultDuration(options)), circleStart(options));
  }
  if (name == "turn_in_place") {
    return turnInPlace(options, duration_or(turnDefaultDuration(2.0 * M_PI)), 2.0 * M_PI, origin);
  }
  if (name == "squats") return squats(options, duration_or(kSquatsDefaultDuration), origin);
  if (name == "arms") return arms(options, duration_or(kArmsDefaultDuration), origin);
  if (name == "bend_to_floor") return bendToFloor(options, duration_or(kBendDefaultDuration), origin);
  if (name == "random_poses") return randomPoses(options, duration_or(kRandomDefaultDuration), origin);
  if (name == "demo") return demo(options);
  if (name == "walk_line") {
    const double duration = duration_or(walkLineDefaultDuration(options));
    return walkLine(options, duration, lineStart(options, duration));
  }
  if (name == "visit") return visit(options);
  std::string known;
  for (const std::string& motion : kMotionNames) known += (known.empty() ? "" : ", ") + motion;
  throw std::invalid_argument("unknown procedural motion '" + name + "'; known: " + known);
}
}  // namespace

const std::vector<std::string>& proceduralMotionNames() { return kMotionNames; }

Motion makeProceduralMotion(const std::string& name, const ProceduralOptions& options) {
  validate(options);
  const Clip clip = clipNamed(name, options);
  Motion motion;
  motion.name = name;
  motion.frame_period = 1.0 / options.rate;
  const long last_frame = std::lround(clip.duration * options.rate);
  motion.frames.reserve(last_frame + 1);
  for (long frame = 0; frame <= last_frame; ++frame) {
    const double t = std::min(frame / options.rate, clip.duration);
    motion.frames.push_back(skeletonOf(clip.pose(t), options.proportions));
  }
  return motion;
}

std::vector<MotionSegment> demoSegments(const ProceduralOptions& options) {
  validate(options);
  std::vector<MotionSegment> segments;
  double start = 0.0;
  for (const auto& [name, clip] : demoClips(options)) {
    MotionSegment segment;
    segment.name = name;
    segment.start = start;
    segment.duration = clip.duration;
    segments.push_back(segment);
    start += clip.duration;
  }
  return segments;
}

}  // namespace skeleton_fusion::sim
