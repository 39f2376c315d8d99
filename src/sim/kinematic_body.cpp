#include "skeleton_fusion/sim/kinematic_body.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace skeleton_fusion::sim {

namespace {
// Drillis & Contini's ratios (Winter, Fig. 4.1), fractions of the standing height.
constexpr double kAnkleRatio = 0.039;
constexpr double kHipRatio = 0.530;
constexpr double kShoulderRatio = 0.818;
constexpr double kEyeRatio = 0.936;
constexpr double kThighRatio = 0.245;
constexpr double kShankRatio = 0.246;
constexpr double kUpperArmRatio = 0.186;
constexpr double kForearmRatio = 0.146;
constexpr double kShoulderBreadthRatio = 0.259;
constexpr double kHipBreadthRatio = 0.191;
// Joint centres inside the outer breadths (see the header).
constexpr double kShoulderJointsInBreadth = 0.8;
constexpr double kHipJointsInBreadth = 0.55;

const Eigen::Vector3d kDown(0.0, 0.0, -1.0);
const Eigen::Vector3d kUp(0.0, 0.0, 1.0);

Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

Eigen::Matrix3d headingRotation(double heading) { return rotationAbout(Eigen::Vector3d::UnitZ(), heading); }

// Orientation of a limb's proximal segment relative to its parent frame (see LimbAngles):
// abduction first, then flexion, then the rotation about the segment's own axis. Mirroring the
// body (y -> -y) flips the sense of the rotations about x and z, hence the side's sign.
Eigen::Matrix3d limbRotation(const LimbAngles& angles, double sign) {
  return rotationAbout(Eigen::Vector3d::UnitY(), -angles.flexion) *
         rotationAbout(Eigen::Vector3d::UnitX(), sign * angles.abduction) *
         rotationAbout(Eigen::Vector3d::UnitZ(), -sign * angles.internal_rotation);
}

Eigen::Matrix3d trunkRotation(const BodyPose& pose) {
  return headingRotation(pose.heading) * rotationAbout(Eigen::Vector3d::UnitY(), pose.trunk_flexion) *
         rotationAbout(Eigen::Vector3d::UnitZ(), pose.trunk_twist);
}

// Angle wrapped into (-pi, pi].
double wrapped(double angle) { return std::remainder(angle, 2.0 * M_PI); }

LimbAngles blendedLimb(const LimbAngles& a, const LimbAngles& b, double weight) {
  LimbAngles result;
  result.flexion = a.flexion + weight * (b.flexion - a.flexion);
  result.abduction = a.abduction + weight * (b.abduction - a.abduction);
  result.internal_rotation = a.internal_rotation + weight * (b.internal_rotation - a.internal_rotation);
  result.bend = a.bend + weight * (b.bend - a.bend);
  return result;
}
}  // namespace

BodyProportions::BodyProportions(double height)
    : ankle_height(kAnkleRatio * height),
      shank(kShankRatio * height),
      thigh(kThighRatio * height),
      trunk_length((kShoulderRatio - kHipRatio) * height),
      neck_to_head((kEyeRatio - kShoulderRatio) * height),
      head_centre_to_top((1.0 - kEyeRatio) * height),
      upper_arm(kUpperArmRatio * height),
      forearm(kForearmRatio * height),
      shoulder_width(kShoulderJointsInBreadth * kShoulderBreadthRatio * height),
      hip_width(kHipJointsInBreadth * kHipBreadthRatio * height) {}

double BodyProportions::height() const {
  return hipHeight() + trunk_length + neck_to_head + head_centre_to_top;
}

double BodyProportions::standingPelvisHeight() const {
  return ankle_height + kStandingLegExtension * legLength();
}

Eigen::Vector2d forwardOf(double heading) { return Eigen::Vector2d(std::cos(heading), std::sin(heading)); }
Eigen::Vector2d leftOf(double heading) { return Eigen::Vector2d(-std::sin(heading), std::cos(heading)); }

Eigen::Vector3d hipJoint(const BodyPose& pose, const BodyProportions& body, int side) {
  return pose.pelvis +
         headingRotation(pose.heading) * Eigen::Vector3d(0.0, sideSign(side) * body.hip_width / 2.0, 0.0);
}

core::Skeleton skeletonOf(const BodyPose& pose, const BodyProportions& body) {
  using namespace core;
  const Eigen::Matrix3d pelvis_frame = headingRotation(pose.heading);
  const Eigen::Matrix3d trunk_frame = trunkRotation(pose);

  Skeleton skeleton;
  auto& p = skeleton.positions;
  p[kNeck] = pose.pelvis + trunk_frame * (body.trunk_length * kUp);
  p[kTorso] = pose.pelvis + trunk_frame * (0.5 * body.trunk_length * kUp);
  // The head tilts sideways about the trunk's forward axis: towards +y is a negative rotation.
  const Eigen::Matrix3d head_frame = trunk_frame *
                                     rotationAbout(Eigen::Vector3d::UnitY(), pose.head_flexion) *
                                     rotationAbout(Eigen::Vector3d::UnitX(), -pose.head_tilt);
  p[kHead] = p[kNeck] + head_frame * (body.neck_to_head * kUp);

  const std::array<int, 2> shoulders = {kLeftShoulder, kRightShoulder};
  const std::array<int, 2> elbows = {kLeftElbow, kRightElbow};
  const std::array<int, 2> hands = {kLeftHand, kRightHand};
  const std::array<int, 2> hips = {kLeftHip, kRightHip};
  const std::array<int, 2> knees = {kLeftKnee, kRightKnee};
  const std::array<int, 2> feet = {kLeftFoot, kRightFoot};
  for (int side : {kLeftSide, kRightSide}) {
    const double sign = sideSign(side);
    const LimbAngles& arm = pose.arms[side];
    const LimbAngles& leg = pose.legs[side];

    p[shoulders[side]] = p[kNeck] + trunk_frame * Eigen::Vector3d(0.0, sign * body.shoulder_width / 2.0, 0.0);
    const Eigen::Matrix3d upper_arm_frame = trunk_frame * limbRotation(arm, sign);
    p[elbows[side]] = p[shoulders[side]] + upper_arm_frame * (body.upper_arm * kDown);
    // Elbow flexion swings the forearm towards the upper arm's front (+x).
    p[hands[side]] = p[elbows[side]] + upper_arm_frame * rotationAbout(Eigen::Vector3d::UnitY(), -arm.bend) *
                                           (body.forearm * kDown);

    p[hips[side]] = hipJoint(pose, body, side);
    const Eigen::Matrix3d thigh_frame = pelvis_frame * limbRotation(leg, sign);
    p[knees[side]] = p[hips[side]] + thigh_frame * (body.thigh * kDown);
    // Knee flexion swings the shank towards the thigh's back (-x).
    p[feet[side]] = p[knees[side]] + thigh_frame * rotationAbout(Eigen::Vector3d::UnitY(), leg.bend) *
                                         (body.shank * kDown);
  }
  skeleton.confidences.fill(1.0);
  return skeleton;
}

LimbAngles legReaching(const BodyPose& pose, const BodyProportions& body, int side,
                       const Eigen::Vector3d& ankle, double knee_heading) {
  const double sign = sideSign(side);
  const double l1 = body.thigh, l2 = body.shank;
  const Eigen::Matrix3d pelvis_frame = headingRotation(pose.heading);
  // In the pelvis frame: the target, moved along its direction into the leg's reach.
  Eigen::Vector3d target = pelvis_frame.transpose() * (ankle - hipJoint(pose, body, side));
  const double distance = std::clamp(target.norm(), std::abs(l1 - l2) + 1e-9, l1 + l2);
  const Eigen::Vector3d along = target.norm() > 0.0 ? Eigen::Vector3d(target.normalized()) : kDown;
  target = distance * along;

  // The knee: in the plane of the hip, the target and the wanted knee direction (the two-bone
  // triangle's apex), on the side the knee points to.
  const Eigen::Vector3d pointing(std::cos(knee_heading - pose.heading), std::sin(knee_heading - pose.heading), 0.0);
  Eigen::Vector3d outwards = pointing - pointing.dot(along) * along;
  if (outwards.norm() < 1e-9) outwards = Eigen::Vector3d::UnitX() - along.x() * along;  // leg along the pointing
  outwards.normalize();
  const double to_foot_of_apex = (l1 * l1 - l2 * l2 + distance * distance) / (2.0 * distance);
  const double apex_height = std::sqrt(std::max(0.0, l1 * l1 - to_foot_of_apex * to_foot_of_apex));
  const Eigen::Vector3d knee = to_foot_of_apex * along + apex_height * outwards;

  // Hip angles from the thigh's direction (sin f cos a, sign sin a, -cos f cos a).
  LimbAngles leg;
  const Eigen::Vector3d thigh = knee.normalized();
  leg.abduction = std::asin(std::clamp(sign * thigh.y(), -1.0, 1.0));
  leg.flexion = std::atan2(thigh.x(), -thigh.z());
  const double cos_inner = (l1 * l1 + l2 * l2 - distance * distance) / (2.0 * l1 * l2);
  leg.bend = M_PI - std::acos(std::clamp(cos_inner, -1.0, 1.0));
  // The rotation about the thigh's axis that bends the shank towards the target: the knee bends
  // the shank away from the thigh frame's x axis, so that axis is -(shank + cos(bend) thigh) /
  // sin(bend); it is cos(r) e1 - sign sin(r) e2 with e1, e2 the unrotated frame's x and y.
  const double sin_bend = std::sin(leg.bend);
  if (sin_bend < 1e-9) {
    leg.internal_rotation = -sign * wrapped(knee_heading - pose.heading);  // straight: any will do
    return leg;
  }
  const Eigen::Vector3d shank = (target - knee).normalized();
  const Eigen::Vector3d x_axis = -(shank + std::cos(leg.bend) * thigh) / sin_bend;
  LimbAngles unrotated = leg;
  unrotated.internal_rotation = 0.0;
  const Eigen::Matrix3d hip_frame = limbRotation(unrotated, sign);
  leg.internal_rotation = std::atan2(-sign * x_axis.dot(hip_frame.col(1)), x_axis.dot(hip_frame.col(0)));
  return leg;
}

void placeFeet(BodyPose& pose, const BodyProportions& body, const std::array<Eigen::Vector3d, 2>& ankles,
               const std::array<double, 2>& foot_yaws) {
  for (int side : {kLeftSide, kRightSide}) {
    pose.legs[side] = legReaching(pose, body, side, ankles[side], foot_yaws[side]);  // knee over the toes
  }
}

Eigen::Vector3d standingAnkle(const Stance& stance, const BodyProportions& body, int side) {
  const Eigen::Vector2d ground = stance.position + sideSign(side) * body.hip_width / 2.0 * leftOf(stance.heading);
  return Eigen::Vector3d(ground.x(), ground.y(), body.ankle_height);
}

BodyPose standingPose(const Stance& stance, const BodyProportions& body) {
  BodyPose pose;
  pose.pelvis = Eigen::Vector3d(stance.position.x(), stance.position.y(), body.standingPelvisHeight());
  pose.heading = stance.heading;
  for (LimbAngles& arm : pose.arms) {
    arm.abduction = kRestingArmAbduction;
    arm.bend = kRestingElbowBend;
  }
  placeFeet(pose, body, {standingAnkle(stance, body, kLeftSide), standingAnkle(stance, body, kRightSide)},
            {stance.heading, stance.heading});
  return pose;
}

BodyPose blended(const BodyPose& a, const BodyPose& b, double weight) {
  BodyPose result;
  result.pelvis = a.pelvis + weight * (b.pelvis - a.pelvis);
  result.heading = a.heading + weight * (b.heading - a.heading);
  result.trunk_flexion = a.trunk_flexion + weight * (b.trunk_flexion - a.trunk_flexion);
  result.trunk_twist = a.trunk_twist + weight * (b.trunk_twist - a.trunk_twist);
  result.head_flexion = a.head_flexion + weight * (b.head_flexion - a.head_flexion);
  result.head_tilt = a.head_tilt + weight * (b.head_tilt - a.head_tilt);
  for (int side : {kLeftSide, kRightSide}) {
    result.arms[side] = blendedLimb(a.arms[side], b.arms[side], weight);
    result.legs[side] = blendedLimb(a.legs[side], b.legs[side], weight);
  }
  return result;
}

}  // namespace skeleton_fusion::sim
