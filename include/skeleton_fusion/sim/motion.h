// A ground-truth motion: the 15 NiTE joints of one person over time, in the world frame
// (REP-103: x forward, y left, z up; metres), sampled at a fixed rate. What the simulated rig
// watches; it comes from a BVH file (bvh_loader.h) or a built-in procedural motion
// (procedural_motion.h).
#pragma once

#include <string>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::sim {

struct Motion {
  std::string name;
  double frame_period = 1.0 / 30.0;    // s between frames
  std::vector<core::Skeleton> frames;  // every joint valid, confidence 1

  double duration() const { return frames.empty() ? 0.0 : (frames.size() - 1) * frame_period; }
};

// The skeleton at time t (s), interpolated linearly between the two nearest frames; t is
// clamped to [0, duration]. Throws std::invalid_argument for an empty motion.
core::Skeleton skeletonAt(const Motion& motion, double t);

// The motion resampled at `rate` Hz by linear interpolation of each joint between the two
// nearest frames (30 Hz for an Xtion, 20 Hz as in the paper). The first frame is kept; the
// last new frame is the last one not after the motion's end. Throws std::invalid_argument for
// a non-positive rate or an empty motion.
Motion resampled(const Motion& motion, double rate);

// The motion moved horizontally so that the mean torso position over the clip is above the
// world origin (the rig's centre); heights are kept.
Motion centredOnOrigin(const Motion& motion);

}  // namespace skeleton_fusion::sim
