// Dynamic model of the paper (eq. 7): a Gaussian per joint around its previous position,
//   cost(l_{t-1} -> l_t) = sum_j |Y_t^j - Y_{t-1}^j|^2 / sigma_j^2,
// with sigma_j the spread of that joint's frame-to-frame displacement on ground truth.
// The package stores sigma_j as a speed (metres per second, per axis) so that one set of values
// serves any frame rate, and (beyond the paper) adds the measurement noise of both hypotheses
// in quadrature: the displacement between two noisy skeletons spreads by the motion and by the
// noise of both ends,
//   sigma_j^2 = (scale * speed_j * dt)^2 + noise_{t-1,j}^2 + noise_{t,j}^2,
// each noise at least noise_floor. Without it, at 30 Hz the jitter of a distant sensor alone
// costs more than any observation difference, and the quietest hypothesis wins whatever the
// masks say.
#pragma once

#include <array>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

using JointSigmas = std::array<double, kJointCount>;
// Per-axis standard deviation of a hypothesis' joint noise (metres).
using JointNoise = std::array<double, kJointCount>;

// Round per-axis RMS joint speeds (m/s) of everyday motion such as walking; a rig should refit
// them on its own MoCap recordings with fitJointSpeedSigmas.
JointSigmas defaultJointSpeedSigmas();

class DynamicModel {
 public:
  static constexpr double kDefaultNoiseFloor = 0.02;  // m

  explicit DynamicModel(const JointSigmas& speed_sigmas = defaultJointSpeedSigmas(),
                        double scale = 1.0, double noise_floor = kDefaultNoiseFloor);

  // Eq. 7 between two skeletons dt seconds apart, both with the floor noise; joints invalid in
  // either are left out.
  double cost(const Skeleton& previous, const Skeleton& next, double dt) const;
  // The same with each hypothesis' own joint noise (raised to the floor where below it).
  double cost(const Skeleton& previous, const JointNoise& previous_noise, const Skeleton& next,
              const JointNoise& next_noise, double dt) const;
  // sigma_j (metres) for a step dt between two hypotheses with the given noises.
  double sigma(int joint, double dt, double previous_noise = 0.0, double next_noise = 0.0) const;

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
