// The pose of one sensor in another's optical frame, from the people both saw at once.
//
// 1. Anchors first: only the points whose label NiTE cannot swap (head, neck, torso, shoulder
//    centre, hip centre; core::bodyAnchors), of joints of confidence above min_confidence.
//    RANSAC over frames: a hypothesis is Eigen::umeyama (no scale, det +1) on the anchors of
//    sample_frames random frame pairs, each with a random pairing of one of A's users with
//    one of B's (several people: a wrong pairing never agrees with the other frames); its
//    score is the number of user pairs, over every frame, whose mean anchor distance under it
//    is within inlier_distance (each frame's users matched greedily, nearest first).
// 2. The best hypothesis refitted on its inliers' anchors (eval::fitRigidTransform: Umeyama
//    with outlier rejection), users matched again, three rounds.
// 3. The clock offset: first a grid over +-max_clock_offset (5 clock_steps apart): at each,
//    B interpolated at A's stamps plus the offset, every joint of the matched users (in the
//    labelling of 4.) refitted by Umeyama, the least mean truncated squared residual taken (the
//    refit matters: a steady walk's time offset is nearly a rotation (on a circle) or a
//    translation (on a line) of B's frame; only the limbs' swing tells them apart). Then the
//    pose and the offset together by Gauss-Newton on B's captures as they are, each moved by
//    its velocity (the slope over velocity_half_window captures either side) to A's instant (interpolating would average two noisy captures and pull the
//    offset to half a frame). Then 2. again at that offset.
// 4. Limbs: every joint of each matched user pair, B's skeleton taken in the labelling (as it
//    is or left and right exchanged) nearer A's under the anchor fit; the final fit with
//    outlier rejection on all of them.
// The pair is refused (ok false, `problem` saying why and what to do) when fewer than
// min_frames user pairs agree, or when the anchors A saw lie near a line (a person who did not
// move: the rotation about the vertical is not observable).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "skeleton_fusion/calib/sensor_recording.h"
#include "skeleton_fusion/eval/rigid_alignment.h"

namespace skeleton_fusion::calib {

struct PairwiseParams {
  double min_confidence = 0.5;    // joints at or below (NiTE's inferred ones: 0.5) are left out
  double inlier_distance = 0.12;  // m, mean anchor distance of a user pair that agrees
  int ransac_iterations = 300;
  int sample_frames = 3;          // frame pairs per hypothesis
  unsigned seed = 1;
  double max_clock_offset = 0.15;  // s searched either way
  double clock_step = 0.002;       // s, the grid's step
  int velocity_half_window = 3;    // captures either side of B's whose joints give its velocity
  long min_frames = 30;            // user pairs that agree, at least
  // m: the matched anchors' spread (standard deviation) across their main axis, at least;
  // below it the person stood still (the anchors of a standing person lie on a vertical line).
  double min_spread = 0.10;
  PairingParams pairing;
  eval::RigidFitOptions fit;  // the final fit's outlier rejection

  std::string validationError() const;
};

// The same body point seen by both sensors: `a` in A's optical frame, `b` in B's.
struct Correspondence {
  Eigen::Vector3d a, b;
  int joint = 0;
};

struct PairwiseFit {
  bool ok = false;
  std::string problem;  // when not ok: why, and what to do
  Eigen::Isometry3d b_to_a = Eigen::Isometry3d::Identity();  // A point = b_to_a * B point
  double clock_offset = 0.0;   // s: B's clock reads A's plus this
  long frames_seen = 0;        // frame pairs with someone in both views
  long frames = 0;             // user pairs that agree under the fit
  long mirrored = 0;           // of those, taken with B's left and right exchanged
  double spread = 0.0;         // m, see PairwiseParams::min_spread
  std::vector<Correspondence> correspondences;  // every joint of the agreeing user pairs,
                                                // outliers of the final fit left out
  double median = 0.0, p95 = 0.0;  // m, their residuals under b_to_a
};

PairwiseFit fitSensorPair(const SensorRecording& a, const SensorRecording& b,
                          const PairwiseParams& params = PairwiseParams());

// For each of A's users, the index of B's user it is matched with under `b_to_a` (mean anchor
// distance within `gate`, nearest first, one to one), or -1.
std::vector<int> matchUsers(const std::vector<UserSkeleton>& a, const std::vector<UserSkeleton>& b,
                            const Eigen::Isometry3d& b_to_a, double gate, double min_confidence,
                            std::vector<double>* distances = nullptr);

}  // namespace skeleton_fusion::calib
