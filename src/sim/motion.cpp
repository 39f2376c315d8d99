#include "skeleton_fusion/sim/motion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace skeleton_fusion::sim {

core::Skeleton skeletonAt(const Motion& motion, double t) {
  if (motion.frames.empty()) throw std::invalid_argument("skeletonAt: the motion has no frames");
  const int last = int(motion.frames.size()) - 1;
  double source = std::max(0.0, t / motion.frame_period);
  // A time that lands on a frame up to rounding (e.g. 120 -> 30 Hz) takes that frame as it is.
  if (std::abs(source - std::round(source)) < 1e-9) source = std::round(source);
  const int before = std::min(int(std::floor(source)), last);
  const double weight = source - before;  // of the frame after `before`
  const core::Skeleton& a = motion.frames[before];
  if (weight <= 0.0 || before == last) return a;
  const core::Skeleton& b = motion.frames[before + 1];
  core::Skeleton skeleton;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    skeleton.positions[joint] = (1.0 - weight) * a.positions[joint] + weight * b.positions[joint];
    // An interpolated joint is only as trustworthy as the less trusted of its two ends.
    skeleton.confidences[joint] = std::min(a.confidences[joint], b.confidences[joint]);
  }
  return skeleton;
}

Motion resampled(const Motion& motion, double rate) {
  if (!(rate > 0.0 && std::isfinite(rate))) {
    throw std::invalid_argument("resampled: the rate must be positive, not " +
                                std::to_string(rate));
  }
  if (motion.frames.empty()) throw std::invalid_argument("resampled: the motion has no frames");

  Motion result;
  result.name = motion.name;
  result.frame_period = 1.0 / rate;
  // The tolerance keeps a last frame that lands on the end up to rounding (e.g. 120 -> 30 Hz).
  const int count = int(std::floor(motion.duration() * rate + 1e-9)) + 1;
  result.frames.reserve(count);
  for (int frame = 0; frame < count; ++frame) result.frames.push_back(skeletonAt(motion, frame / rate));
  return result;
}

Motion centredOnOrigin(const Motion& motion) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (const core::Skeleton& skeleton : motion.frames) {
    if (!skeleton.isValid(core::kTorso)) continue;
    sum += skeleton.positions[core::kTorso].head<2>();
    ++count;
  }
  if (count == 0) return motion;
  const Eigen::Vector3d shift(-sum.x() / count, -sum.y() / count, 0.0);
  Motion result = motion;
  for (core::Skeleton& skeleton : result.frames) {
    for (Eigen::Vector3d& position : skeleton.positions) position += shift;
  }
  return result;
}

}  // namespace skeleton_fusion::sim
