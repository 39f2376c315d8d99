// One joint's Kalman filter with measurement rejection (paper section 3.6), in metres and
// seconds. State (x y z vx vy vz). The paper gives its matrices at a 20 Hz step in millimetres:
//   A = [[I3, I3], [0, 0.8 I3]] (velocity in mm per step), Q = diag(100^2 I3, 100^2 I3),
//   R = 200^2 I3.
// Here they are derived from the real time step dt so that at dt = 50 ms they are the paper's
// in SI units: A = [[I3, dt I3], [0, 0.8^(dt/0.05) I3]], Q = diag(0.1^2, 2.0^2) * dt/0.05,
// R = 0.2^2 I3 (0.1 m per step of 0.05 s is 2 m/s).
// Order 0 (the paper's "averager" baseline) is the same filter with the velocity held at zero:
// A = [[I3, 0], [0, 0]], no velocity noise.
#pragma once

#include <Eigen/Core>

namespace skeleton_fusion::core {

struct KalmanParams {
  double reference_step = 0.05;         // s; the values below hold for a step this long
  double position_process_noise = 0.1;  // m, std of Q's position block per reference step
  double velocity_process_noise = 2.0;  // m/s, std of Q's velocity block per reference step
  double measurement_noise = 0.2;       // m, std of R per axis
  double velocity_decay = 0.8;          // fraction of the velocity kept per reference step
  double gate = 2.0;                    // reject when r^T S^-1 r > gate^2 (1, 2 or 3 sigmas)
};

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct TransitionModel {
  Matrix6d A;  // state transition
  Matrix6d Q;  // process noise covariance
};

// A and Q for a step of dt seconds; order 0 or 1.
TransitionModel transitionModel(int order, const KalmanParams& params, double dt);

class JointKalmanFilter {
 public:
  // order: 0 (constant position) or 1 (constant velocity with decay). Throws on other values.
  JointKalmanFilter(int order = 1, const KalmanParams& params = KalmanParams());

  // Starts at `position`, zero velocity, P = diag(R, velocity noise^2).
  void initialize(const Eigen::Vector3d& position);
  bool initialized() const { return initialized_; }
  void reset() { initialized_ = false; }

  void predict(double dt);
  // r^T S^-1 r for a measurement against the current state.
  double mahalanobisSquared(const Eigen::Vector3d& measurement) const {
    return mahalanobisSquared(measurement, params_.measurement_noise);
  }
  // Gated update (Joseph form). Returns true when accepted; the posterior becomes the state.
  bool update(const Eigen::Vector3d& measurement) {
    return update(measurement, params_.measurement_noise);
  }
  // The same for a measurement whose noise (m, std per axis) is its own rather than R's.
  double mahalanobisSquared(const Eigen::Vector3d& measurement, double measurement_noise) const;
  bool update(const Eigen::Vector3d& measurement, double measurement_noise);

  Eigen::Vector3d position() const { return state_.head<3>(); }
  Eigen::Vector3d velocity() const { return state_.tail<3>(); }
  const Vector6d& state() const { return state_; }
  const Matrix6d& covariance() const { return covariance_; }
  int order() const { return order_; }
  const KalmanParams& params() const { return params_; }
  void setParams(const KalmanParams& params) { params_ = params; }

 private:
  int order_;
  KalmanParams params_;
  bool initialized_ = false;
  Vector6d state_ = Vector6d::Zero();
  Matrix6d covariance_ = Matrix6d::Identity();
};

}  // namespace skeleton_fusion::core
