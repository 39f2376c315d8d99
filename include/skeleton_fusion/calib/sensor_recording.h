// What the calibration reads: each sensor's timestamped skeletons, in the sensor's optical
// frame, several users per capture possible, and the pairing of two sensors' captures.
#pragma once

#include <string>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::calib {

struct UserSkeleton {
  int user_id = 0;  // the sensor's own id (NiTE's), stable while the user is tracked
  core::Skeleton skeleton;
};

struct Capture {
  double stamp = 0.0;               // s, the sensor's clock
  std::vector<UserSkeleton> users;  // may be empty (nobody in view)
};

struct SensorRecording {
  std::string name;
  std::vector<Capture> captures;  // ascending stamps
};

// The skeleton with every joint of confidence at or below `min_confidence` marked invalid
// (confidence 0): with 0.5, NiTE's inferred joints (0.5: hidden, guessed) are left out.
core::Skeleton confidentJoints(const core::Skeleton& skeleton, double min_confidence);

// Skeletons `a` and `b` of one instant: `a` as sensor A captured it, `b` sensor B's users at
// the same instant (interpolated between B's captures around it).
struct FramePair {
  double stamp = 0.0;  // s, A's clock
  std::vector<UserSkeleton> a, b;
};

struct PairingParams {
  double sync_window = 1.0 / 60.0;  // s: a capture of B this near is taken as it is
  double max_gap = 0.1;             // s: B's captures around an instant are interpolated when closer
};

// Every capture of A with someone in it, paired with B at `stamp + offset` (B's clock reads
// A's plus offset): B's users present in both captures around that instant interpolated joint
// by joint (a joint valid in both; the nearer capture's skeleton when its left and right
// labels changed between them), or B's nearest capture within sync_window. Captures with no
// user on either side are left out.
std::vector<FramePair> pairCaptures(const SensorRecording& a, const SensorRecording& b,
                                    double offset, const PairingParams& params);

}  // namespace skeleton_fusion::calib
