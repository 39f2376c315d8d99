// How steady one estimator's skeletons are, without any ground truth: jitter (joint
// acceleration) and the spread of bone lengths (a body's bones do not change length). The
// accuracy figures use it for their jitter and bone_std columns; the truth-free figures
// (truth_free_figures.h) use it for bags without ground truth.
//
// - Jitter: the mean magnitude of each joint's acceleration (m/s^2), by second differences
//   over three consecutive skeletons with their real spacing
//   (a = 2 ((p2 - p1) / dt2 - (p1 - p0) / dt1) / (dt1 + dt2), exact for a parabola; for
//   evenly spaced frames |p2 - 2 p1 + p0| / dt^2). Consecutive means added one after the other
//   by add(); breakChain() (the estimator lost the person) starts a new chain. A triple is
//   skipped when a spacing is not in (0, max_gap], and per joint when the joint is invalid in
//   one of the three. Overall: the mean over every joint's samples.
// - Bone length: for each of the 14 core::skeletonBones(), the mean and the standard deviation
//   (population form, divided by n) of its length over the skeletons in which both ends are
//   valid (a bone seen fewer than twice has no spread). Overall: the mean of the bones'
//   spreads; per joint: the mean over the bones that end at that joint.
// A figure without data is NaN.
#pragma once

#include <array>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::eval {

struct SteadinessFigures {
  double jitter = 0.0;  // m/s^2, every joint's samples
  long jitter_samples = 0;
  std::array<double, core::kJointCount> joint_jitter{};  // m/s^2
  std::vector<double> bone_mean;  // m, per core::skeletonBones()
  std::vector<double> bone_std;   // m, per core::skeletonBones()
  std::vector<long> bone_count;   // skeletons with both ends valid, per bone
  double mean_bone_std = 0.0;     // m, over the bones with a spread
  std::array<double, core::kJointCount> joint_bone_std{};  // m
};

class SteadinessAccumulator {
 public:
  // max_gap: s, the largest spacing of consecutive skeletons used for jitter (> 0, finite).
  explicit SteadinessAccumulator(double max_gap = 0.1);

  void add(double stamp, const core::Skeleton& skeleton);
  // The next add() starts a new chain of consecutive skeletons (no jitter triple across).
  void breakChain() { previous_.clear(); }
  // Adds another accumulator's samples (another person of the same row): jitter samples
  // pooled, each bone's spread pooled within the accumulators (the squared deviations from
  // each one's own mean, over the total count), so that two people's different bone lengths
  // are not counted as instability. The chain is not continued across.
  void pool(const SteadinessAccumulator& other);

  SteadinessFigures figures() const;
  double maxGap() const { return max_gap_; }

 private:
  struct BoneLength {  // Welford's update, stable over long runs
    long count = 0;
    double mean = 0.0;  // of this accumulator's own lengths (for the update)
    double sum = 0.0;   // of every length pooled (for the mean length)
    double sum_squared_deviations = 0.0;
    void add(double length);
  };
  struct StampedSkeleton {
    double stamp;
    core::Skeleton skeleton;
  };

  double max_gap_;
  std::array<double, core::kJointCount> acceleration_sum_{};
  std::array<long, core::kJointCount> acceleration_count_{};
  std::vector<StampedSkeleton> previous_;  // the last (up to) two skeletons, oldest first
  std::vector<BoneLength> bones_;          // one per core::skeletonBones()
};

}  // namespace skeleton_fusion::eval
