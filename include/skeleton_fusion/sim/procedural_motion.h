// Built-in procedural motions: ground truth for the simulated rig that needs no data file. Each
// is a posed kinematic body (kinematic_body.h), so its bone lengths are the body's proportions
// exactly; the feet stand on the floor (ankles at the ankle height when flat) or step; every
// trajectory is C1 and starts and ends at rest in the relaxed standing pose.
//
//   walk_circle    walks counter-clockwise around the origin on a circle of `circle_radius`
//                  (default 1 m), starting at (radius, 0) facing +y, at `walking_speed` (default
//                  1 m/s). Steps of 0.29 H x sqrt(speed / 1 m/s) (H the height; 0.51 m and
//                  118 steps/min at 1 m/s for 1.75 m: short steps for a tight circle), feet
//                  planted alternately, arms swinging, the pelvis bobbing 3-5 cm. It speeds up
//                  over 1 s, cruises, slows down over 1 s and brings the feet together: it covers
//                  walking_speed x (duration - kWalkStartStopTime) metres. Default duration: one
//                  lap (9.8 s at 1 m/s on 1 m).
//   turn_in_place  a full turn to the left on the spot at the origin, starting facing +x,
//                  stepping every 0.5 s, at up to 60 deg/s (default 9.5 s).
//   squats         deep squats at the origin facing +x, one every ~3 s (the hips 0.24 H = 0.42 m
//                  down, the trunk leaning 34 deg, the arms forwards for balance; default 10 s,
//                  3 squats).
//   arms           both arms raised sideways above the head and lowered, then the right arm
//                  waves (elbow swinging 40 deg at 1.5 Hz) (default 11 s).
//   bend_to_floor  bends forwards until the wrists are 0.06 H above the floor, knees slightly
//                  bent, and straightens up (default 8 s).
//   random_poses   random poses within joint limits, one every ~2 s, each reached and left at
//                  rest, the feet planted (default 12 s; reproducible for a given `seed`).
//   demo           walk_circle (one lap), then a 630 deg turn on the spot (ending facing +x,
//                  the rigs' frontal sensor), 2 squats and arms, each beginning where the
//                  previous ended
//                  (default 38.8 s; see demoSegments()).
//   walk_line      walks straight ahead along +x at `walking_speed`, the walk's middle at the
//                  origin: from (-d / 2, 0) to (d / 2, 0), d = walking_speed x (duration -
//                  kWalkStartStopTime), with walk_circle's steps and ramps (default 6.5 s: 3 m
//                  at 1 m/s). A scene's placement moves and turns it (sim/scene.h).
//   visit          someone coming by: walks 1.5 m in along +x from (-1.5, 0) to the origin,
//                  stands there, turns round to the left and walks back out to (-1.5, 0)
//                  (default 21.5 s, 5 s of it standing; a given duration sets the standing
//                  time, at least 1 s).
//
// Frames: the duration is rounded to whole frame periods, N = round(duration x rate); the motion
// has N + 1 frames, at t = k / rate, the first and the last in the rest pose.
// frame_period = 1 / rate; every confidence 1.
#pragma once

#include <string>
#include <vector>

#include "skeleton_fusion/sim/kinematic_body.h"
#include "skeleton_fusion/sim/motion.h"

namespace skeleton_fusion::sim {

struct ProceduralOptions {
  double duration = 0.0;        // s; 0 = the motion's own (see above)
  double rate = 30.0;           // Hz
  BodyProportions proportions;  // 1.75 m by default
  unsigned seed = 1;            // random_poses
  double walking_speed = 1.0;   // m/s, walk_circle and walk_line (0.5 .. 1.2)
  double circle_radius = 1.0;   // m, walk_circle (0.5 .. 1.5)
};

// Seconds of walk_circle's (and walk_line's) duration not spent cruising: 0.5 s of weight shift before the first
// step, the two 1 s speed ramps (each worth half a second of cruising), 1.5 s for the last steps
// and 0.5 s of settling.
constexpr double kWalkStartStopTime = 3.5;

// The motions' names, in the order above.
const std::vector<std::string>& proceduralMotionNames();

// Throws std::invalid_argument for an unknown name (the message lists the known ones), a
// non-positive rate, a negative duration, one too short for the motion, or a speed or radius out
// of range.
Motion makeProceduralMotion(const std::string& name, const ProceduralOptions& options = ProceduralOptions());

// The parts of the demo motion: which motion runs from `start` (s) for `duration` (s). A given
// options.duration scales every part.
struct MotionSegment {
  std::string name;
  double start = 0.0;
  double duration = 0.0;
};
std::vector<MotionSegment> demoSegments(const ProceduralOptions& options = ProceduralOptions());

}  // namespace skeleton_fusion::sim
