// The rigid transform between two frames that were never calibrated to each other (a MoCap
// system's and the rig's world), fitted on corresponding points: the ground truth's joints and
// an estimator's joints at the same instants.
//
// fitRigidTransform: the least-squares rotation and translation (Umeyama 1991 without scale,
// Eigen::umeyama; a reflection is never returned, det R = +1) taking source points onto target
// points, iterated with outlier rejection: after each fit, the pairs whose residual
// |R s + t - d| exceeds outlier_factor times the median residual of all pairs (and
// outlier_floor) are left out of the next fit, until the kept set no longer changes or
// max_iterations fits were made. MoCap targets sit on the body segments, not at the joint
// centres, and a sensor's joints have outliers: one bad joint must not turn the frame.
//
// alignSkeletons: the same over every joint valid in both skeletons of every (truth, estimate)
// pair, tried with both labellings: the truth as it is and with its left and right joints
// exchanged (a sensor's "left" may be the person's right, and a rigid transform cannot mirror);
// the labelling with the smaller RMS residual wins. Exchanging the truth's labels is the same
// as exchanging every estimate's, so one aligned truth serves every row. Then, from the winner,
// frame by frame: a sensor swaps left and right in some frames only (NiTE in back views), and
// such a frame pulls the fit like a dozen outliers at once. So each frame whose estimate,
// with its left and right exchanged, lies nearer the moved truth (core::labelledLike) is
// taken exchanged, and the fit made again, until no frame changes (at most relabel_rounds
// refits). The frames so taken are counted; the scoring still counts them as swapped.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::eval {

struct RigidFitOptions {
  double outlier_factor = 3.0;  // residuals beyond this times the median are outliers (> 1)
  double outlier_floor = 0.01;  // m; a residual within this is never an outlier (>= 0)
  int max_iterations = 20;      // fits at most (>= 1)
  long min_pairs = 10;          // fewer pairs (before or after rejection) are refused (>= 3)
  // m: either point set must spread at least this far (standard deviation) along its second
  // principal axis, or the rotation about the line they lie on is undetermined.
  double min_spread = 0.02;
  // alignSkeletons: refits with each frame in its nearer labelling (0: none; >= 0).
  int relabel_rounds = 5;

  // Empty when usable, else what is wrong, naming the value.
  std::string validationError() const;
};

struct RigidFit {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  // target = transform * source
  double rms = 0.0;         // m, residual RMS over the pairs kept
  double median = 0.0;      // m, median residual over every pair
  long pairs_used = 0;      // kept in the last fit
  long pairs_total = 0;
  int iterations = 0;       // fits made
};

// Throws std::invalid_argument for invalid options, point lists of different sizes, fewer than
// min_pairs pairs, or points lying on a line (before or after rejection), saying which.
RigidFit fitRigidTransform(const std::vector<Eigen::Vector3d>& source,
                           const std::vector<Eigen::Vector3d>& target,
                           const RigidFitOptions& options = RigidFitOptions());

struct SkeletonPair {
  core::Skeleton truth;     // in the truth's frame
  core::Skeleton estimate;  // in the estimates' frame, at the same instant
};

struct SkeletonAlignment {
  RigidFit fit;           // truth frame (relabelled when mirrored) -> estimates' frame
  bool mirrored = false;  // the truth's left and right exchanged before the transform
  // m, each labelling's residual RMS before any frame is relabelled; NaN when it could not be
  // fitted.
  double rms_as_is = 0.0;
  double rms_mirrored = 0.0;
  long frames = 0;             // pairs given
  long relabelled_frames = 0;  // of those, taken with the estimate's left and right exchanged
};

// Pairs joint by joint, only joints valid in both (a truth joint of confidence 0 is never
// used). Throws std::invalid_argument as fitRigidTransform (when neither labelling can be
// fitted: the as-is labelling's reason).
SkeletonAlignment alignSkeletons(const std::vector<SkeletonPair>& pairs,
                                 const RigidFitOptions& options = RigidFitOptions());

// The truth in the estimates' frame: relabelled when the alignment is mirrored, then moved.
core::Skeleton alignedTruth(const core::Skeleton& truth, const SkeletonAlignment& alignment);

// Roll, pitch, yaw (rad) with R = Rz(yaw) Ry(pitch) Rx(roll) (ROS's fixed-axis RPY).
Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& rotation);

}  // namespace skeleton_fusion::eval
