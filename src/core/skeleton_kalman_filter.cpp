#include "skeleton_fusion/core/skeleton_kalman_filter.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace skeleton_fusion::core {

namespace {
Eigen::Vector3d perAxisMedian(std::vector<Eigen::Vector3d> points) {
  Eigen::Vector3d median;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values;
    for (const Eigen::Vector3d& point : points) values.push_back(point[axis]);
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    median[axis] = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  }
  return median;
}
}  // namespace

JointNoise measurementNoise(const Skeleton& skeleton, const PinholeCamera& camera, double base_noise,
                            double depth_exponent, double inferred_scale) {
  JointNoise noise;
  for (int joint = 0; joint < kJointCount; ++joint) {
    const double depth = std::max(0.5, camera.toCamera(skeleton.positions[joint]).z());
    noise[joint] = base_noise * std::pow(depth / 2.0, depth_exponent) *
                   (skeleton.confidences[joint] < kTrackedConfidence ? inferred_scale : 1.0);
  }
  return noise;
}

SkeletonKalmanFilter::SkeletonKalmanFilter(int order, const KalmanParams& params)
    : filters_{} {
  filters_.fill(JointKalmanFilter(order, params));
}

void SkeletonKalmanFilter::setParams(const KalmanParams& params) {
  for (JointKalmanFilter& filter : filters_) filter.setParams(params);
}

void SkeletonKalmanFilter::mirror() {
  for (int joint = 0; joint < kJointCount; ++joint) {
    const int twin = mirroredJoint(joint);
    if (twin > joint) {
      std::swap(filters_[joint], filters_[twin]);
      std::swap(accepted_last_step_[joint], accepted_last_step_[twin]);  // it follows the filter
    }
  }
  estimate_ = mirrored(estimate_);
  prediction_ = mirrored(prediction_);
}

void SkeletonKalmanFilter::reset() {
  for (JointKalmanFilter& filter : filters_) filter.reset();
  estimate_ = Skeleton();
  prediction_ = Skeleton();
  accepted_last_step_.fill(0);
}

Skeleton SkeletonKalmanFilter::predictAhead(double dt) const {
  Skeleton ahead = estimate_;
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (!filters_[joint].initialized()) continue;
    JointKalmanFilter copy = filters_[joint];
    copy.predict(dt);
    ahead.positions[joint] = copy.position();
  }
  return ahead;
}

void SkeletonKalmanFilter::step(double dt, const std::vector<Skeleton>& measurements,
                                const std::vector<JointNoise>* noise) {
  std::vector<std::pair<double, int>> order;  // (innovation distance, measurement index)
  for (int joint = 0; joint < kJointCount; ++joint) {
    JointKalmanFilter& filter = filters_[joint];
    accepted_last_step_[joint] = 0;
    order.clear();
    for (size_t m = 0; m < measurements.size(); ++m) {
      if (measurements[m].isValid(joint)) order.emplace_back(0.0, static_cast<int>(m));
    }

    if (!filter.initialized()) {
      prediction_.confidences[joint] = 0.0;
      if (order.empty()) {
        estimate_.confidences[joint] = 0.0;
        continue;
      }
      std::vector<Eigen::Vector3d> points;
      double best_confidence = 0.0;
      for (const auto& entry : order) {
        points.push_back(measurements[entry.second].positions[joint]);
        best_confidence = std::max(best_confidence, measurements[entry.second].confidences[joint]);
      }
      filter.initialize(perAxisMedian(points));
      prediction_.positions[joint] = filter.position();
      estimate_.positions[joint] = filter.position();
      estimate_.confidences[joint] = best_confidence;
      accepted_last_step_[joint] = static_cast<int>(order.size());
      continue;
    }

    filter.predict(dt);
    prediction_.positions[joint] = filter.position();
    prediction_.confidences[joint] = estimate_.confidences[joint];

    auto noiseOf = [&](int m) {
      return noise != nullptr ? (*noise)[m][joint] : filter.params().measurement_noise;
    };
    for (auto& entry : order) {
      entry.first =
          filter.mahalanobisSquared(measurements[entry.second].positions[joint], noiseOf(entry.second));
    }
    std::sort(order.begin(), order.end());
    double best_confidence = 0.0;
    for (const auto& entry : order) {
      const Skeleton& measurement = measurements[entry.second];
      if (filter.update(measurement.positions[joint], noiseOf(entry.second))) {
        ++accepted_last_step_[joint];
        ++gate_counts_.accepted;
        best_confidence = std::max(best_confidence, measurement.confidences[joint]);
      } else {
        ++gate_counts_.rejected;
      }
    }
    estimate_.positions[joint] = filter.position();
    estimate_.confidences[joint] = accepted_last_step_[joint] > 0
                                       ? best_confidence
                                       : estimate_.confidences[joint] * kConfidenceDecay;
  }
}

}  // namespace skeleton_fusion::core
