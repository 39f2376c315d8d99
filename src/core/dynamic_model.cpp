#include "skeleton_fusion/core/dynamic_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace skeleton_fusion::core {

JointSigmas defaultJointSpeedSigmas() {
  // head, neck, torso, l_shoulder, l_elbow, l_hand, r_shoulder, r_elbow, r_hand,
  // l_hip, l_knee, l_foot, r_hip, r_knee, r_foot
  return {0.35, 0.35, 0.35, 0.40, 0.60, 0.90, 0.40, 0.60, 0.90,
          0.35, 0.55, 0.80, 0.35, 0.55, 0.80};
}

DynamicModel::DynamicModel(const JointSigmas& speed_sigmas, double scale, double noise_floor)
    : speed_sigmas_(speed_sigmas), scale_(scale), noise_floor_(noise_floor) {
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (!(speed_sigmas_[joint] > 0.0) || !std::isfinite(speed_sigmas_[joint])) {
      throw std::invalid_argument("DynamicModel: sigma of joint " + jointName(joint) + " is " +
                                  std::to_string(speed_sigmas_[joint]) +
                                  " m/s; it must be a positive number");
    }
  }
  if (!(noise_floor_ >= 0.0)) {
    throw std::invalid_argument("DynamicModel: noise floor " + std::to_string(noise_floor_) +
                                " m must not be negative");
  }
  if (!(scale_ > 0.0)) {
    throw std::invalid_argument("DynamicModel: sigma scale " + std::to_string(scale_) +
                                " must be positive");
  }
}

namespace {
// sigma_j of the header; a local function so that cost() inlines it (it runs for every joint of
// every transition of the trellis).
inline double combinedSigma(double speed_sigma, double scale, double noise_floor, double dt,
                            double previous_noise, double next_noise) {
  const double motion = scale * speed_sigma * dt;
  const double a = std::max(previous_noise, noise_floor);
  const double b = std::max(next_noise, noise_floor);
  return std::sqrt(motion * motion + a * a + b * b);
}
}  // namespace

double DynamicModel::sigma(int joint, double dt, double previous_noise, double next_noise) const {
  return combinedSigma(speed_sigmas_[joint], scale_, noise_floor_, dt, previous_noise, next_noise);
}

double DynamicModel::cost(const Skeleton& previous, const Skeleton& next, double dt) const {
  JointNoise floor;
  floor.fill(noise_floor_);
  return cost(previous, floor, next, floor, dt);
}

double DynamicModel::cost(const Skeleton& previous, const JointNoise& previous_noise,
                          const Skeleton& next, const JointNoise& next_noise, double dt) const {
  double total = 0.0;
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (!previous.isValid(joint) || !next.isValid(joint)) continue;
    const double s = combinedSigma(speed_sigmas_[joint], scale_, noise_floor_, dt,
                                   previous_noise[joint], next_noise[joint]);
    total += (next.positions[joint] - previous.positions[joint]).squaredNorm() / (s * s);
  }
  return total;
}

JointSigmas fitJointSpeedSigmas(const std::vector<Skeleton>& truth,
                                const std::vector<double>& stamps) {
  if (truth.size() != stamps.size()) {
    throw std::invalid_argument("fitJointSpeedSigmas: " + std::to_string(truth.size()) +
                                " skeletons but " + std::to_string(stamps.size()) + " stamps");
  }
  JointSigmas sigmas;
  for (int joint = 0; joint < kJointCount; ++joint) {
    double sum = 0.0;
    int count = 0;
    for (size_t t = 1; t < truth.size(); ++t) {
      const double dt = stamps[t] - stamps[t - 1];
      if (!(dt > 0.0) || !truth[t].isValid(joint) || !truth[t - 1].isValid(joint)) continue;
      sum += (truth[t].positions[joint] - truth[t - 1].positions[joint]).squaredNorm() /
             (3.0 * dt * dt);
      ++count;
    }
    sigmas[joint] = count > 0 ? std::sqrt(sum / count) : std::numeric_limits<double>::quiet_NaN();
  }
  return sigmas;
}

}  // namespace skeleton_fusion::core
