// Dynamic model of the paper (eq. 7): a Gaussian per joint around its previous position,
//   cost(l_{t-1} -> l_t) = sum_j |Y_t^j - Y_{t-1}^j|^2 / sigma_j^2,
// with sigma_j the spread of that joint's frame-to-frame displacement on ground truth.
// The package stores sigma_j as a speed (metres per second, per axis) so that one set of values
// serves any frame rate, and (beyond the paper) adds the hypotheses' own measurement noise in
// quadrature: the displacement between two noisy skeletons spreads by the motion and by the
// noise of both ends, so
//   sigma_j(dt) = sqrt( (scale * speed_j * dt)^2 + noise_floor^2 ).
// Without the floor, at 30 Hz the jitter of a sensor skeleton alone costs more than any
// observation difference, and the smoothest hypothesis wins whatever the masks say.
#pragma once

#include <array>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

using JointSigmas = std::array<double, kJointCount>;

// Per-axis RMS joint speeds (m/s) of everyday motion, fitted by fitJointSpeedSigmas on the
// package's synthetic walking, squat and arm sequences; a rig can refit them on its own MoCap.
JointSigmas defaultJointSpeedSigmas();

class DynamicModel {
 public:
  explicit DynamicModel(const JointSigmas& speed_sigmas = defaultJointSpeedSigmas(),
                        double scale = 1.0, double noise_floor = kDefaultNoiseFloor);
  static constexpr double kDefaultNoiseFloor = 0.03;  // m

  // Eq. 7 between two skeletons dt seconds apart; joints invalid in either are left out.
  double cost(const Skeleton& previous, const Skeleton& next, double dt) const;
  // sigma_j for a time step dt (metres).
  double sigma(int joint, double dt) const;

  const JointSigmas& speedSigmas() const { return speed_sigmas_; }
  double scale() const { return scale_; }
  double noiseFloor() const { return noise_floor_; }

 private:
  JointSigmas speed_sigmas_;
  double scale_;
  double noise_floor_;
};

// Fits the per-axis RMS speed of each joint on a ground-truth sequence:
//   speed_j = sqrt( mean_t |p_t - p_{t-1}|^2 / (3 dt_t^2) ).
// Pairs with an invalid joint or a non-positive time step are skipped; a joint with no usable
// pair keeps NaN. Throws std::invalid_argument when the two vectors differ in length.
JointSigmas fitJointSpeedSigmas(const std::vector<Skeleton>& truth,
                                const std::vector<double>& stamps);

}  // namespace skeleton_fusion::core
