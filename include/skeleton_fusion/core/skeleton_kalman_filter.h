// One JointKalmanFilter per joint, fed with all sensors' skeletons (paper section 3.6): each
// step predicts, then takes that joint's measurements smallest innovation first, each accepted
// posterior becoming the prior of the next measurement; measurements outside the gate are
// rejected and counted.
#pragma once

#include <array>
#include <vector>

#include "skeleton_fusion/core/dynamic_model.h"
#include "skeleton_fusion/core/joint_kalman_filter.h"
#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

struct GateCounts {
  long accepted = 0;
  long rejected = 0;
};

// NiTE gives 1 to a joint it tracks and 0.5 to one it infers.
constexpr double kTrackedConfidence = 0.75;

// The noise (m, std per axis) of each joint of a sensor's skeleton as a Kalman measurement:
// base_noise * (z / 2 m)^depth_exponent, z the joint's depth in that sensor (at least 0.5 m),
// times inferred_scale for a joint whose confidence is below kTrackedConfidence.
JointNoise measurementNoise(const Skeleton& skeleton, const PinholeCamera& camera, double base_noise,
                            double depth_exponent, double inferred_scale);

class SkeletonKalmanFilter {
 public:
  explicit SkeletonKalmanFilter(int order = 1, const KalmanParams& params = KalmanParams());

  // One time step of dt seconds with the given measurements (invalid joints are skipped).
  // A joint not yet initialised starts at the per-axis median of its valid measurements.
  // `noise` (null: R for every measurement) gives each measurement's joints their own noise
  // (m, std per axis).
  void step(double dt, const std::vector<Skeleton>& measurements,
            const std::vector<JointNoise>* noise = nullptr);
  void reset();
  // Exchanges the left and right joints' filters (state, covariance, estimate): the filter has
  // been following a swapped labelling.
  void mirror();

  // The state after the last step's updates, and the prediction made before them.
  const Skeleton& estimate() const { return estimate_; }
  const Skeleton& prediction() const { return prediction_; }
  // The prediction for a step of dt from the current estimate, without changing the state.
  Skeleton predictAhead(double dt) const;
  // Measurements accepted for each joint in the last step.
  const std::array<int, kJointCount>& acceptedLastStep() const { return accepted_last_step_; }
  const GateCounts& gateCounts() const { return gate_counts_; }
  const JointKalmanFilter& jointFilter(int joint) const { return filters_[joint]; }
  void setParams(const KalmanParams& params);

  // Confidence of a joint that received no accepted measurement decays by this per step.
  static constexpr double kConfidenceDecay = 0.7;

 private:
  std::array<JointKalmanFilter, kJointCount> filters_;
  Skeleton estimate_;
  Skeleton prediction_;
  std::array<int, kJointCount> accepted_last_step_{};
  GateCounts gate_counts_;
};

}  // namespace skeleton_fusion::core
