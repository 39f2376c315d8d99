#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "skeleton_fusion/sim/kinematic_body.h"
#include "skeleton_fusion/sim/procedural_motion.h"

using namespace skeleton_fusion;
using namespace skeleton_fusion::sim;
using core::Skeleton;

namespace {

struct Bone {
  int parent;
  int child;
  double length;
};

// NiTE's skeleton tree with the lengths the proportions give it.
std::vector<Bone> bonesOf(const BodyProportions& body) {
  using namespace core;
  const double torso_to_hip = std::hypot(body.trunk_length / 2.0, body.hip_width / 2.0);
  return {{kNeck, kHead, body.neck_to_head},
          {kTorso, kNeck, body.trunk_length / 2.0},
          {kNeck, kLeftShoulder, body.shoulder_width / 2.0},
          {kNeck, kRightShoulder, body.shoulder_width / 2.0},
          {kLeftShoulder, kLeftElbow, body.upper_arm},
          {kRightShoulder, kRightElbow, body.upper_arm},
          {kLeftElbow, kLeftHand, body.forearm},
          {kRightElbow, kRightHand, body.forearm},
          {kTorso, kLeftHip, torso_to_hip},
          {kTorso, kRightHip, torso_to_hip},
          {kLeftHip, kRightHip, body.hip_width},
          {kLeftHip, kLeftKnee, body.thigh},
          {kRightHip, kRightKnee, body.thigh},
          {kLeftKnee, kLeftFoot, body.shank},
          {kRightKnee, kRightFoot, body.shank}};
}

Motion motionNamed(const std::string& name, double rate = 30.0) {
  ProceduralOptions options;
  options.rate = rate;
  return makeProceduralMotion(name, options);
}

const Eigen::Vector3d& at(const Motion& motion, size_t frame, int joint) {
  return motion.frames[frame].positions[joint];
}

double horizontalDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

double hipsHeight(const Skeleton& skeleton) {
  return (skeleton.positions[core::kLeftHip].z() + skeleton.positions[core::kRightHip].z()) / 2.0;
}

// (left_shoulder - right_shoulder) x up, as an angle about z.
double facingAngle(const Skeleton& skeleton) {
  const Eigen::Vector3d facing =
      (skeleton.positions[core::kLeftShoulder] - skeleton.positions[core::kRightShoulder]).cross(Eigen::Vector3d::UnitZ());
  return std::atan2(facing.y(), facing.x());
}

// The total change of an angle over the frames, unwrapped.
template <typename AngleOf>
double sweptAngle(const Motion& motion, AngleOf angle_of, size_t first = 0, size_t last = 0) {
  if (last == 0) last = motion.frames.size() - 1;
  double total = 0.0;
  for (size_t frame = first + 1; frame <= last; ++frame) {
    total += std::remainder(angle_of(motion.frames[frame]) - angle_of(motion.frames[frame - 1]), 2.0 * M_PI);
  }
  return total;
}

// Inner angle between the two segments meeting at `middle` (pi = straight).
double innerAngle(const Skeleton& skeleton, int proximal, int middle, int distal) {
  const Eigen::Vector3d a = skeleton.positions[proximal] - skeleton.positions[middle];
  const Eigen::Vector3d b = skeleton.positions[distal] - skeleton.positions[middle];
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

bool isExtremity(int joint) {
  using namespace core;
  return joint == kLeftHand || joint == kRightHand || joint == kLeftFoot || joint == kRightFoot;
}
bool isMiddleJoint(int joint) {
  using namespace core;
  return joint == kLeftElbow || joint == kRightElbow || joint == kLeftKnee || joint == kRightKnee;
}

// Speeds of real people (m/s): swinging feet and hands reach 4-5, the trunk rarely 2.
double speedBound(int joint) {
  if (isExtremity(joint)) return 6.0;
  if (isMiddleJoint(joint)) return 5.0;
  return 3.0;
}
// Accelerations (m/s^2): a swinging foot or a waving hand some 3-5 g, the trunk about 1 g.
double accelerationBound(int joint) { return isExtremity(joint) || isMiddleJoint(joint) ? 80.0 : 15.0; }

// Runs of frames in which an ankle stands flat on the floor (within 2 mm of its standing height).
std::vector<std::pair<size_t, size_t>> flatFootRuns(const Motion& motion, int foot, double ankle_height) {
  std::vector<std::pair<size_t, size_t>> runs;
  bool flat_before = false;
  for (size_t frame = 0; frame < motion.frames.size(); ++frame) {
    const bool flat = at(motion, frame, foot).z() < ankle_height + 0.002;
    if (flat && !flat_before) runs.emplace_back(frame, frame);
    if (flat) runs.back().second = frame;
    flat_before = flat;
  }
  return runs;
}

// The largest horizontal distance a flat foot moves from where it was first flat in its run.
double worstFootSkate(const Motion& motion, double ankle_height) {
  double worst = 0.0;
  for (int foot : {core::kLeftFoot, core::kRightFoot}) {
    for (const auto& [first, last] : flatFootRuns(motion, foot, ankle_height)) {
      for (size_t frame = first; frame <= last; ++frame) {
        worst = std::max(worst, horizontalDistance(at(motion, frame, foot), at(motion, first, foot)));
      }
    }
  }
  return worst;
}

// The largest distance any ankle moves from its first-frame position.
double worstFootDisplacement(const Motion& motion) {
  double worst = 0.0;
  for (int foot : {core::kLeftFoot, core::kRightFoot}) {
    for (size_t frame = 0; frame < motion.frames.size(); ++frame) {
      worst = std::max(worst, (at(motion, frame, foot) - at(motion, 0, foot)).norm());
    }
  }
  return worst;
}

}  // namespace

// --- The body ----------------------------------------------------------------------------------

TEST(BodyProportions, FollowDrillisAndContiniRatios) {
  const BodyProportions body;  // 1.75 m
  EXPECT_NEAR(body.height(), 1.75, 1e-12);
  EXPECT_NEAR(body.ankle_height, 0.039 * 1.75, 1e-12);
  EXPECT_NEAR(body.hipHeight(), 0.530 * 1.75, 1e-12);
  EXPECT_NEAR(body.hipHeight() + body.trunk_length, 0.818 * 1.75, 1e-12);  // shoulders
  EXPECT_NEAR(body.hipHeight() + body.trunk_length + body.neck_to_head, 0.936 * 1.75, 1e-12);
  EXPECT_NEAR(body.thigh, 0.245 * 1.75, 1e-12);
  EXPECT_NEAR(body.shank, 0.246 * 1.75, 1e-12);
  EXPECT_NEAR(body.upper_arm, 0.186 * 1.75, 1e-12);
  EXPECT_NEAR(body.forearm, 0.146 * 1.75, 1e-12);
  EXPECT_NEAR(body.shoulder_width, 0.362, 0.001);
  EXPECT_NEAR(body.hip_width, 0.184, 0.001);
  // Relaxed standing: the knees just unlocked.
  EXPECT_NEAR(body.standingPelvisHeight(), body.hipHeight() - 0.002 * body.legLength(), 1e-12);
}

TEST(BodyProportions, ScaleWithHeightAndFollowOverriddenLengths) {
  const BodyProportions tall(2.0), small(1.5);
  EXPECT_NEAR(tall.height(), 2.0, 1e-12);
  EXPECT_NEAR(small.thigh / tall.thigh, 0.75, 1e-12);
  EXPECT_NEAR(small.shoulder_width / tall.shoulder_width, 0.75, 1e-12);
  BodyProportions long_legs;
  long_legs.thigh += 0.05;
  EXPECT_NEAR(long_legs.height(), 1.80, 1e-12);
  EXPECT_NEAR(long_legs.hipHeight(), BodyProportions().hipHeight() + 0.05, 1e-12);
}

TEST(KinematicBody, StandingPoseStandsUprightOnTheFloorFacingItsHeading) {
  using namespace core;
  const BodyProportions body;
  Stance stance;
  stance.position = Eigen::Vector2d(0.3, -0.2);
  stance.heading = M_PI / 2.0;  // facing +y: the left side is -x
  const Skeleton s = skeletonOf(standingPose(stance, body), body);
  for (int side : {kLeftSide, kRightSide}) {
    const int foot = side == kLeftSide ? kLeftFoot : kRightFoot;
    EXPECT_NEAR((s.positions[foot] - standingAnkle(stance, body, side)).norm(), 0.0, 1e-12);
  }
  EXPECT_NEAR(s.positions[kLeftFoot].x(), 0.3 - body.hip_width / 2.0, 1e-12);
  EXPECT_NEAR(s.positions[kLeftFoot].z(), body.ankle_height, 1e-12);
  EXPECT_NEAR(s.positions[kHead].x(), 0.3, 1e-12);
  EXPECT_NEAR(s.positions[kHead].y(), -0.2, 1e-12);
  EXPECT_NEAR(s.positions[kHead].z(), 0.936 * 1.75 - 0.002 * body.legLength(), 1e-9);
  EXPECT_NEAR(s.positions[kLeftShoulder].x(), 0.3 - body.shoulder_width / 2.0, 1e-12);
  EXPECT_NEAR(facingAngle(s), M_PI / 2.0, 1e-12);
  // Knees a few degrees short of straight, pointing forwards.
  const double knee = M_PI - innerAngle(s, kLeftHip, kLeftKnee, kLeftFoot);
  EXPECT_GT(knee, 2.0 * M_PI / 180.0);
  EXPECT_LT(knee, 10.0 * M_PI / 180.0);
  EXPECT_GT(s.positions[kLeftKnee].y(), s.positions[kLeftFoot].y());
  // Hands hanging beside the thighs, a little away from them.
  EXPECT_LT(s.positions[kLeftHand].z(), s.positions[kLeftHip].z());
  EXPECT_LT(s.positions[kLeftHand].x(), s.positions[kLeftShoulder].x());
  for (int joint = 0; joint < kJointCount; ++joint) EXPECT_DOUBLE_EQ(s.confidences[joint], 1.0);
}

TEST(KinematicBody, AnyAnglesKeepTheBoneLengths) {
  const BodyProportions body;
  const std::vector<Bone> bones = bonesOf(body);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    BodyPose pose;
    pose.pelvis = Eigen::Vector3d(angle(random), angle(random), angle(random));
    pose.heading = angle(random);
    pose.trunk_flexion = angle(random);
    pose.trunk_twist = angle(random);
    pose.head_flexion = angle(random);
    pose.head_tilt = angle(random);
    for (auto* limbs : {&pose.arms, &pose.legs}) {
      for (LimbAngles& limb : *limbs) limb = {angle(random), angle(random), angle(random), angle(random)};
    }
    const Skeleton s = skeletonOf(pose, body);
    for (const Bone& bone : bones) {
      EXPECT_NEAR((s.positions[bone.child] - s.positions[bone.parent]).norm(), bone.length, 1e-12);
    }
  }
}

TEST(KinematicBody, MirroredAnglesGiveTheMirroredBody) {
  // Same angles on both sides, heading 0: the body is symmetric about the x-z plane.
  const BodyProportions body;
  BodyPose pose = standingPose(Stance(), body);
  pose.trunk_flexion = 0.4;
  pose.head_flexion = 0.2;
  const LimbAngles arm{0.7, 0.5, 0.3, 1.1}, leg{0.5, 0.2, -0.3, 0.9};
  pose.arms = {arm, arm};
  pose.legs = {leg, leg};
  const Eigen::Vector3d flip_y(1.0, -1.0, 1.0);
  const Skeleton bent = skeletonOf(pose, body);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    const Eigen::Vector3d mirrored = bent.positions[core::mirroredJoint(joint)].cwiseProduct(flip_y);
    EXPECT_NEAR((bent.positions[joint] - mirrored).norm(), 0.0, 1e-12) << core::jointName(joint);
  }
  EXPECT_GT(bent.positions[core::kNeck].x(), 0.1);  // the trunk leans forwards
  // Positive angles move a limb the anatomical way: flexion forwards, abduction outwards.
  pose.trunk_flexion = 0.0;
  const Skeleton s = skeletonOf(pose, body);
  EXPECT_GT(s.positions[core::kLeftElbow].x(), s.positions[core::kLeftShoulder].x() + 0.1);
  EXPECT_GT(s.positions[core::kLeftElbow].y(), s.positions[core::kLeftShoulder].y());
  EXPECT_GT(s.positions[core::kLeftKnee].x(), s.positions[core::kLeftHip].x() + 0.1);
  EXPECT_LT(s.positions[core::kLeftFoot].x(), s.positions[core::kLeftKnee].x());  // knee bends back
}

TEST(KinematicBody, LegReachingPutsTheAnkleOnTheTarget) {
  const BodyProportions body;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    BodyPose pose;
    pose.pelvis = Eigen::Vector3d(unit(random), unit(random), 0.9);
    pose.heading = 3.0 * unit(random);
    const int side = trial % 2 == 0 ? kLeftSide : kRightSide;
    const Eigen::Vector3d hip = hipJoint(pose, body, side);
    // Targets below the hip, between 30 % and 99 % of the leg's length away.
    Eigen::Vector3d direction(0.6 * unit(random), 0.4 * unit(random), -1.0);
    const double distance = (0.3 + 0.69 * (unit(random) + 1.0) / 2.0) * body.legLength();
    const Eigen::Vector3d target = hip + distance * direction.normalized();
    const double knee_heading = pose.heading + 0.5 * unit(random);
    pose.legs[side] = legReaching(pose, body, side, target, knee_heading);
    EXPECT_GE(pose.legs[side].bend, 0.0);
    const Skeleton s = skeletonOf(pose, body);
    const int knee = side == kLeftSide ? core::kLeftKnee : core::kRightKnee;
    const int foot = side == kLeftSide ? core::kLeftFoot : core::kRightFoot;
    EXPECT_NEAR((s.positions[foot] - target).norm(), 0.0, 1e-9);
    // The knee sticks out of the hip-ankle line towards the wanted direction.
    const Eigen::Vector3d line = (target - hip).normalized();
    Eigen::Vector3d out = s.positions[knee] - hip;
    out -= out.dot(line) * line;
    const Eigen::Vector3d wanted(std::cos(knee_heading), std::sin(knee_heading), 0.0);
    Eigen::Vector3d wanted_out = wanted - wanted.dot(line) * line;
    EXPECT_NEAR(out.normalized().dot(wanted_out.normalized()), 1.0, 1e-9);
  }
}

TEST(KinematicBody, LegReachingStretchesTowardsATargetOutOfReach) {
  const BodyProportions body;
  BodyPose pose;
  pose.pelvis = Eigen::Vector3d(0.0, 0.0, 0.9);
  const Eigen::Vector3d hip = hipJoint(pose, body, kLeftSide);
  const Eigen::Vector3d target = hip + Eigen::Vector3d(0.3, 0.1, -2.0);
  pose.legs[kLeftSide] = legReaching(pose, body, kLeftSide, target, 0.0);
  const Eigen::Vector3d ankle = skeletonOf(pose, body).positions[core::kLeftFoot];
  EXPECT_NEAR((ankle - hip).norm(), body.legLength(), 1e-9);
  EXPECT_NEAR((ankle - hip).normalized().dot((target - hip).normalized()), 1.0, 1e-9);
}

// --- Every motion ------------------------------------------------------------------------------

TEST(ProceduralMotion, ListsItsMotions) {
  const std::vector<std::string> expected = {"walk_circle", "turn_in_place", "squats",      "arms",
                                             "bend_to_floor", "random_poses", "demo",   "walk_line",
                                             "visit"};
  EXPECT_EQ(proceduralMotionNames(), expected);
}

TEST(ProceduralMotion, EveryMotionKeepsItsBonesAndStaysOnTheFloorNearTheOrigin) {
  const BodyProportions body;
  const std::vector<Bone> bones = bonesOf(body);
  for (const std::string& name : proceduralMotionNames()) {
    SCOPED_TRACE(name);
    const Motion motion = motionNamed(name);
    EXPECT_EQ(motion.name, name);
    EXPECT_DOUBLE_EQ(motion.frame_period, 1.0 / 30.0);
    ASSERT_GT(motion.frames.size(), 100u);
    double worst_bone_error = 0.0, lowest_ankle = 1.0, farthest = 0.0;
    for (const Skeleton& frame : motion.frames) {
      for (int joint = 0; joint < core::kJointCount; ++joint) {
        ASSERT_TRUE(frame.positions[joint].allFinite()) << core::jointName(joint);
        ASSERT_DOUBLE_EQ(frame.confidences[joint], 1.0);
        farthest = std::max(farthest, std::hypot(frame.positions[joint].x(), frame.positions[joint].y()));
      }
      for (const Bone& bone : bones) {
        const double length = (frame.positions[bone.child] - frame.positions[bone.parent]).norm();
        worst_bone_error = std::max(worst_bone_error, std::abs(length - bone.length));
      }
      lowest_ankle = std::min({lowest_ankle, frame.positions[core::kLeftFoot].z(), frame.positions[core::kRightFoot].z()});
    }
    EXPECT_LT(worst_bone_error, 0.001);
    EXPECT_GE(lowest_ankle, -0.01);
    EXPECT_GE(lowest_ankle, body.ankle_height - 0.001);  // an ankle never sinks into the floor
    // The rigs' sensors stand 2.5 m from the centre and measure from 0.8 m: a joint within
    // 1.7 m of the centre stays in their range (the demo's arms, raised sideways 1 m out, reach 1.62 m).
    EXPECT_LT(farthest, 1.7);
    // Starts and ends standing at rest.
    const Skeleton standing = skeletonOf(standingPose(Stance(), body), body);
    EXPECT_NEAR(at(motion, 0, core::kHead).z(), standing.positions[core::kHead].z(), 1e-9);
    const size_t last = motion.frames.size() - 1;
    EXPECT_NEAR(at(motion, last, core::kHead).z(), standing.positions[core::kHead].z(), 1e-9);
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      EXPECT_LT((at(motion, 1, joint) - at(motion, 0, joint)).norm(), 0.002) << core::jointName(joint);
      EXPECT_LT((at(motion, last, joint) - at(motion, last - 1, joint)).norm(), 0.002) << core::jointName(joint);
    }
  }
}

TEST(ProceduralMotion, EveryMotionMovesAtHumanSpeedsAndAccelerations) {
  // At 120 Hz the second differences show any break in the velocity (C1) as a spike.
  const double rate = 120.0, dt = 1.0 / rate;
  for (const std::string& name : proceduralMotionNames()) {
    SCOPED_TRACE(name);
    const Motion motion = motionNamed(name, rate);
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      double fastest = 0.0, hardest = 0.0;
      for (size_t frame = 1; frame < motion.frames.size(); ++frame) {
        fastest = std::max(fastest, (at(motion, frame, joint) - at(motion, frame - 1, joint)).norm() / dt);
        if (frame + 1 < motion.frames.size()) {
          const Eigen::Vector3d second =
              at(motion, frame + 1, joint) - 2.0 * at(motion, frame, joint) + at(motion, frame - 1, joint);
          hardest = std::max(hardest, second.norm() / (dt * dt));
        }
      }
      EXPECT_LT(fastest, speedBound(joint)) << core::jointName(joint);
      EXPECT_LT(hardest, accelerationBound(joint)) << core::jointName(joint);
      if (joint == core::kLeftHand || joint == core::kRightHand) {
        EXPECT_GT(fastest, 0.3);  // the hands move in every motion
      }
    }
  }
}

TEST(ProceduralMotion, FrameCountIsDurationTimesRatePlusOne) {
  EXPECT_EQ(makeProceduralMotion("arms", ProceduralOptions{}).frames.size(), 331u);  // 11 s at 30 Hz
  for (const auto& [name, duration, rate] :
       std::vector<std::tuple<std::string, double, double>>{{"squats", 6.0, 30.0},
                                                            {"arms", 8.0, 20.0},
                                                            {"walk_circle", 12.0, 30.0},
                                                            {"random_poses", 5.0, 120.0},
                                                            {"bend_to_floor", 7.3, 30.0},
                                                            {"turn_in_place", 10.0, 25.0},
                                                            {"demo", 50.0, 30.0}}) {
    SCOPED_TRACE(name);
    ProceduralOptions options;
    options.duration = duration;
    options.rate = rate;
    const Motion motion = makeProceduralMotion(name, options);
    EXPECT_EQ(motion.frames.size(), static_cast<size_t>(std::lround(duration * rate)) + 1);
    EXPECT_DOUBLE_EQ(motion.frame_period, 1.0 / rate);
    EXPECT_NEAR(motion.duration(), duration, 0.5 / rate);
  }
  // Default durations.
  EXPECT_EQ(motionNamed("squats").frames.size(), 301u);
  EXPECT_EQ(motionNamed("walk_circle").frames.size(),
            static_cast<size_t>(std::lround((2.0 * M_PI + kWalkStartStopTime) * 30.0)) + 1);
}

TEST(ProceduralMotion, BodyHeightScalesTheSkeleton) {
  ProceduralOptions small;
  small.proportions = BodyProportions(1.5);
  for (const std::string& name : proceduralMotionNames()) {
    SCOPED_TRACE(name);
    const Motion reference = motionNamed(name);
    const Motion scaled = makeProceduralMotion(name, small);
    EXPECT_NEAR(at(scaled, 0, core::kHead).z() / at(reference, 0, core::kHead).z(), 1.5 / 1.75, 1e-9);
    const double arm = (at(scaled, 0, core::kLeftElbow) - at(scaled, 0, core::kLeftShoulder)).norm();
    EXPECT_NEAR(arm, 0.186 * 1.5, 1e-9);
    double highest_reference = 0.0, highest_scaled = 0.0;
    for (const Skeleton& frame : reference.frames) highest_reference = std::max(highest_reference, frame.positions[core::kHead].z());
    for (const Skeleton& frame : scaled.frames) highest_scaled = std::max(highest_scaled, frame.positions[core::kHead].z());
    EXPECT_NEAR(highest_scaled / highest_reference, 1.5 / 1.75, 0.01);
  }
}

TEST(ProceduralMotion, UnknownNameThrowsListingTheKnownOnes) {
  try {
    makeProceduralMotion("moonwalk");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("moonwalk"), std::string::npos);
    for (const std::string& name : proceduralMotionNames()) EXPECT_NE(message.find(name), std::string::npos) << name;
  }
}

TEST(ProceduralMotion, BadOptionsThrow) {
  ProceduralOptions options;
  options.rate = 0.0;
  EXPECT_THROW(makeProceduralMotion("squats", options), std::invalid_argument);
  options = ProceduralOptions();
  options.duration = -1.0;
  EXPECT_THROW(makeProceduralMotion("squats", options), std::invalid_argument);
  options.duration = 1.0;  // too short for a squat
  EXPECT_THROW(makeProceduralMotion("squats", options), std::invalid_argument);
  options.duration = 3.0;  // too short to start and stop walking
  EXPECT_THROW(makeProceduralMotion("walk_circle", options), std::invalid_argument);
  options = ProceduralOptions();
  options.walking_speed = 3.0;  // running
  EXPECT_THROW(makeProceduralMotion("walk_circle", options), std::invalid_argument);
  options = ProceduralOptions();
  options.circle_radius = 3.0;  // among the sensors
  EXPECT_THROW(makeProceduralMotion("walk_circle", options), std::invalid_argument);
  options = ProceduralOptions();
  options.proportions.forearm = 0.0;
  EXPECT_THROW(makeProceduralMotion("arms", options), std::invalid_argument);
}

// --- Each motion -------------------------------------------------------------------------------

TEST(ProceduralMotion, WalkCircleGoesAroundTheOriginAtTheWalkingSpeed) {
  for (const auto& [speed, radius, duration] :
       std::vector<std::tuple<double, double, double>>{{1.0, 1.0, 0.0}, {0.8, 1.2, 12.0}, {1.2, 0.8, 10.0}}) {
    SCOPED_TRACE("speed " + std::to_string(speed) + " radius " + std::to_string(radius));
    ProceduralOptions options;
    options.walking_speed = speed;
    options.circle_radius = radius;
    options.duration = duration;
    const Motion motion = makeProceduralMotion("walk_circle", options);
    auto torso_angle = [](const Skeleton& s) { return std::atan2(s.positions[core::kTorso].y(), s.positions[core::kTorso].x()); };
    const double expected = speed * (motion.duration() - kWalkStartStopTime) / radius;
    EXPECT_NEAR(sweptAngle(motion, torso_angle), expected, 0.1 * expected);
    // Cruising (from 2 s in to 4 s before the end): the torso's mean speed along the circle.
    const size_t first = static_cast<size_t>(2.0 / motion.frame_period);
    const size_t last = motion.frames.size() - 1 - static_cast<size_t>(4.0 / motion.frame_period);
    const double mean_speed = sweptAngle(motion, torso_angle, first, last) * radius / ((last - first) * motion.frame_period);
    EXPECT_NEAR(mean_speed, speed, 0.05 * speed);
    for (const Skeleton& frame : motion.frames) {
      EXPECT_NEAR(std::hypot(frame.positions[core::kTorso].x(), frame.positions[core::kTorso].y()), radius, 0.05);
    }
    // Facing along the circle (counter-clockwise) while cruising.
    const Skeleton& middle = motion.frames[(first + last) / 2];
    EXPECT_NEAR(std::remainder(facingAngle(middle) - torso_angle(middle) - M_PI / 2.0, 2.0 * M_PI), 0.0, 0.2);
  }
}

TEST(ProceduralMotion, WalkCirclePlantsTheFeetAlternatelyAndSwingsTheArms) {
  const BodyProportions body;
  const Motion motion = motionNamed("walk_circle", 60.0);
  EXPECT_LT(worstFootSkate(motion, body.ankle_height), 0.02);
  // Walking, not running: a foot is always (nearly) on the floor, and the feet take turns.
  for (const Skeleton& frame : motion.frames) {
    EXPECT_LT(std::min(frame.positions[core::kLeftFoot].z(), frame.positions[core::kRightFoot].z()),
              body.ankle_height + 0.03);
  }
  const auto left = flatFootRuns(motion, core::kLeftFoot, body.ankle_height);
  const auto right = flatFootRuns(motion, core::kRightFoot, body.ankle_height);
  EXPECT_GE(left.size(), 6u);  // one lap of 6.3 m in ~0.5 m steps
  EXPECT_GE(right.size(), 6u);
  EXPECT_LE(std::abs(static_cast<int>(left.size()) - static_cast<int>(right.size())), 1);
  // Strides (one foot's successive footprints) of a real walker at 1 m/s: about a metre.
  for (const auto* runs : {&left, &right}) {
    const int foot = runs == &left ? core::kLeftFoot : core::kRightFoot;
    double longest = 0.0;
    for (size_t i = 1; i < runs->size(); ++i) {
      longest = std::max(longest, horizontalDistance(at(motion, (*runs)[i].first, foot), at(motion, (*runs)[i - 1].first, foot)));
    }
    EXPECT_GT(longest, 0.8);
    EXPECT_LT(longest, 1.3);
  }
  // The arms swing: a hand goes ahead of and behind its shoulder (in the walking direction).
  double ahead = 0.0, behind = 0.0;
  for (const Skeleton& frame : motion.frames) {
    const Eigen::Vector3d facing =
        (frame.positions[core::kLeftShoulder] - frame.positions[core::kRightShoulder]).cross(Eigen::Vector3d::UnitZ()).normalized();
    const double lead = (frame.positions[core::kLeftHand] - frame.positions[core::kLeftShoulder]).dot(facing);
    ahead = std::max(ahead, lead);
    behind = std::min(behind, lead);
  }
  EXPECT_GT(ahead, 0.12);
  EXPECT_LT(behind, -0.08);
}

TEST(ProceduralMotion, TurnInPlaceTurnsOnceAroundOnTheSpot) {
  const BodyProportions body;
  const Motion motion = motionNamed("turn_in_place", 60.0);
  EXPECT_NEAR(sweptAngle(motion, facingAngle), 2.0 * M_PI, 0.05);
  const size_t last = motion.frames.size() - 1;
  EXPECT_LT((at(motion, last, core::kTorso) - at(motion, 0, core::kTorso)).norm(), 0.01);
  EXPECT_NEAR(facingAngle(motion.frames[last]), facingAngle(motion.frames[0]), 1e-6);
  // Slowly, stepping: under 90 deg/s, both feet lifted several times, none skating or wandering.
  double fastest = 0.0;
  for (size_t frame = 1; frame < motion.frames.size(); ++frame) {
    fastest = std::max(fastest, std::abs(std::remainder(facingAngle(motion.frames[frame]) - facingAngle(motion.frames[frame - 1]), 2.0 * M_PI)) / motion.frame_period);
  }
  EXPECT_LT(fastest, M_PI / 2.0);
  EXPECT_GE(flatFootRuns(motion, core::kLeftFoot, body.ankle_height).size(), 5u);
  EXPECT_GE(flatFootRuns(motion, core::kRightFoot, body.ankle_height).size(), 5u);
  EXPECT_LT(worstFootSkate(motion, body.ankle_height), 0.02);
  for (const Skeleton& frame : motion.frames) {
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      EXPECT_LT(horizontalDistance(frame.positions[joint], at(motion, 0, core::kTorso)), 0.7);
    }
  }
}

TEST(ProceduralMotion, SquatsGoDeepWithArmsForwardAndFeetPlanted) {
  const Motion motion = motionNamed("squats");
  const double standing = hipsHeight(motion.frames[0]);
  size_t deepest = 0;
  int descents = 0;
  bool down = false;
  for (size_t frame = 0; frame < motion.frames.size(); ++frame) {
    const double height = hipsHeight(motion.frames[frame]);
    if (height < hipsHeight(motion.frames[deepest])) deepest = frame;
    if (!down && height < standing - 0.3) ++descents;
    down = height < standing - 0.3 ? true : (height > standing - 0.1 ? false : down);
  }
  EXPECT_LT(hipsHeight(motion.frames[deepest]), standing - 0.3);
  EXPECT_EQ(descents, 3);
  const Skeleton& bottom = motion.frames[deepest];
  for (int hand : {core::kLeftHand, core::kRightHand}) {
    EXPECT_GT(bottom.positions[hand].x(), bottom.positions[core::kNeck].x() + 0.3);  // arms forwards
  }
  EXPECT_LT(bottom.positions[core::kLeftHip].x(), 0.0);  // the hips go back
  const double knee = M_PI - innerAngle(bottom, core::kLeftHip, core::kLeftKnee, core::kLeftFoot);
  EXPECT_GT(knee, 90.0 * M_PI / 180.0);
  EXPECT_LT(knee, 140.0 * M_PI / 180.0);
  EXPECT_LT(worstFootDisplacement(motion), 1e-6);
}

TEST(ProceduralMotion, BendToFloorReachesTheFloorWithKneesSlightlyBent) {
  const Motion motion = motionNamed("bend_to_floor");
  size_t deepest = 0;
  for (size_t frame = 0; frame < motion.frames.size(); ++frame) {
    if (at(motion, frame, core::kLeftHand).z() < at(motion, deepest, core::kLeftHand).z()) deepest = frame;
  }
  const Skeleton& bottom = motion.frames[deepest];
  EXPECT_LT(bottom.positions[core::kLeftHand].z(), 0.15);
  EXPECT_LT(bottom.positions[core::kRightHand].z(), 0.15);
  EXPECT_GT(bottom.positions[core::kLeftHand].x(), bottom.positions[core::kLeftFoot].x());  // in front of the feet
  const double knee = M_PI - innerAngle(bottom, core::kLeftHip, core::kLeftKnee, core::kLeftFoot);
  EXPECT_GT(knee, 10.0 * M_PI / 180.0);
  EXPECT_LT(knee, 40.0 * M_PI / 180.0);
  EXPECT_LT(worstFootDisplacement(motion), 1e-6);
}

TEST(ProceduralMotion, ArmsRiseAboveTheHeadThenOneArmWaves) {
  const Motion motion = motionNamed("arms");
  bool both_above = false;
  for (const Skeleton& frame : motion.frames) {
    const double head = frame.positions[core::kHead].z();
    both_above = both_above || (frame.positions[core::kLeftHand].z() > head + 0.2 &&
                                frame.positions[core::kRightHand].z() > head + 0.2);
  }
  EXPECT_TRUE(both_above);
  // In the second half the right hand swings to and fro at shoulder height; the left rests.
  int reversals = 0;
  double previous_step = 0.0;
  for (size_t frame = motion.frames.size() / 2 + 1; frame < motion.frames.size(); ++frame) {
    const double step = at(motion, frame, core::kRightHand).y() - at(motion, frame - 1, core::kRightHand).y();
    if (std::abs(step) > 1e-4) {
      if (step * previous_step < 0.0) ++reversals;
      previous_step = step;
    }
    EXPECT_LT(at(motion, frame, core::kLeftHand).z(), at(motion, frame, core::kLeftShoulder).z() - 0.4);
  }
  EXPECT_GE(reversals, 8);  // 1.5 Hz for 3.5 s
  double highest_wave = 0.0;
  for (size_t frame = motion.frames.size() / 2; frame < motion.frames.size(); ++frame) {
    highest_wave = std::max(highest_wave, at(motion, frame, core::kRightHand).z() - at(motion, frame, core::kRightShoulder).z());
  }
  EXPECT_GT(highest_wave, 0.15);
  EXPECT_LT(worstFootDisplacement(motion), 1e-6);
}

TEST(ProceduralMotion, RandomPosesAreReproducibleSeededAndWithinJointLimits) {
  ProceduralOptions options;
  const Motion a = makeProceduralMotion("random_poses", options);
  const Motion b = makeProceduralMotion("random_poses", options);
  options.seed = 2;
  const Motion c = makeProceduralMotion("random_poses", options);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  ASSERT_EQ(a.frames.size(), c.frames.size());
  double difference = 0.0;
  for (size_t frame = 0; frame < a.frames.size(); ++frame) {
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      ASSERT_EQ(at(a, frame, joint), at(b, frame, joint));
      difference = std::max(difference, (at(a, frame, joint) - at(c, frame, joint)).norm());
    }
  }
  EXPECT_GT(difference, 0.2);
  // Varied poses: the hands travel; the elbows and knees bend within their ranges.
  for (const Motion* motion : {&a, &c}) {
    double hand_travel = 0.0;
    for (const Skeleton& frame : motion->frames) {
      hand_travel = std::max(hand_travel, (frame.positions[core::kRightHand] - motion->frames[0].positions[core::kRightHand]).norm());
      for (const auto& [upper, middle, lower] : {std::tuple{core::kLeftShoulder, core::kLeftElbow, core::kLeftHand},
                                                 std::tuple{core::kRightShoulder, core::kRightElbow, core::kRightHand},
                                                 std::tuple{core::kLeftHip, core::kLeftKnee, core::kLeftFoot},
                                                 std::tuple{core::kRightHip, core::kRightKnee, core::kRightFoot}}) {
        EXPECT_GT(innerAngle(frame, upper, middle, lower), 45.0 * M_PI / 180.0);  // at most 135 deg of flexion
      }
    }
    EXPECT_GT(hand_travel, 0.4);
    EXPECT_LT(worstFootDisplacement(*motion), 1e-6);
  }
}

TEST(ProceduralMotion, DemoChainsItsPartsWithoutJumps) {
  const ProceduralOptions options;
  const std::vector<MotionSegment> segments = demoSegments(options);
  ASSERT_EQ(segments.size(), 4u);
  EXPECT_EQ(segments[0].name, "walk_circle");
  EXPECT_EQ(segments[1].name, "turn_in_place");
  EXPECT_EQ(segments[2].name, "squats");
  EXPECT_EQ(segments[3].name, "arms");
  const Motion motion = makeProceduralMotion("demo", options);
  EXPECT_NEAR(motion.duration(), segments.back().start + segments.back().duration, 0.5 / options.rate);
  const double dt = motion.frame_period;
  for (size_t i = 1; i < segments.size(); ++i) {
    SCOPED_TRACE(segments[i].name);
    EXPECT_NEAR(segments[i].start, segments[i - 1].start + segments[i - 1].duration, 1e-9);
    const size_t boundary = static_cast<size_t>(std::lround(segments[i].start / dt));
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      const Eigen::Vector3d before = (at(motion, boundary, joint) - at(motion, boundary - 1, joint)) / dt;
      const Eigen::Vector3d after = (at(motion, boundary + 1, joint) - at(motion, boundary, joint)) / dt;
      EXPECT_LT(before.norm(), 0.05) << core::jointName(joint);  // at rest on both sides
      EXPECT_LT(after.norm(), 0.05) << core::jointName(joint);
      EXPECT_LT((after - before).norm(), 0.05) << core::jointName(joint);
    }
  }
  // The turn leaves the walker facing +x (the rigs' frontal sensor) for the squats and the arms.
  const size_t squats_start = static_cast<size_t>(std::lround(segments[2].start / dt));
  const Skeleton& turned = motion.frames[squats_start];
  EXPECT_NEAR(std::remainder(facingAngle(turned), 2.0 * M_PI), 0.0, 0.05);
  // A given duration stretches every part alike; the walk then ends elsewhere on the circle, and
  // the turn still ends facing +x.
  ProceduralOptions longer;
  longer.duration = 1.5 * (segments.back().start + segments.back().duration);
  const std::vector<MotionSegment> stretched = demoSegments(longer);
  for (size_t i = 0; i < segments.size(); ++i) {
    EXPECT_NEAR(stretched[i].duration, 1.5 * segments[i].duration, 1.0 / options.rate);  // both on frames
  }
  const Motion slower = makeProceduralMotion("demo", longer);
  const Skeleton& slower_turned = slower.frames[static_cast<size_t>(std::lround(stretched[2].start / dt))];
  EXPECT_NEAR(std::remainder(facingAngle(slower_turned), 2.0 * M_PI), 0.0, 0.05);
  EXPECT_GT((slower_turned.positions[core::kTorso] - turned.positions[core::kTorso]).norm(), 0.3);
}
