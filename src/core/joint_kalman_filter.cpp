#include "skeleton_fusion/core/joint_kalman_filter.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>

namespace skeleton_fusion::core {

namespace {
Eigen::Matrix3d measurementCovariance(double measurement_noise) {
  return measurement_noise * measurement_noise * Eigen::Matrix3d::Identity();
}
}  // namespace

TransitionModel transitionModel(int order, const KalmanParams& params, double dt) {
  const double steps = dt / params.reference_step;
  TransitionModel model;
  model.A.setZero();
  model.Q.setZero();
  model.A.topLeftCorner<3, 3>().setIdentity();
  const double position_variance =
      params.position_process_noise * params.position_process_noise * steps;
  model.Q.topLeftCorner<3, 3>() = position_variance * Eigen::Matrix3d::Identity();
  if (order == 1) {
    model.A.topRightCorner<3, 3>() = dt * Eigen::Matrix3d::Identity();
    model.A.bottomRightCorner<3, 3>() =
        std::pow(params.velocity_decay, steps) * Eigen::Matrix3d::Identity();
    const double velocity_variance =
        params.velocity_process_noise * params.velocity_process_noise * steps;
    model.Q.bottomRightCorner<3, 3>() = velocity_variance * Eigen::Matrix3d::Identity();
  }
  return model;
}

JointKalmanFilter::JointKalmanFilter(int order, const KalmanParams& params)
    : order_(order), params_(params) {
  if (order != 0 && order != 1) {
    throw std::invalid_argument("JointKalmanFilter: order " + std::to_string(order) +
                                " is not 0 or 1");
  }
}

void JointKalmanFilter::initialize(const Eigen::Vector3d& position) {
  state_.setZero();
  state_.head<3>() = position;
  covariance_.setZero();
  covariance_.topLeftCorner<3, 3>() = measurementCovariance(params_.measurement_noise);
  if (order_ == 1) {
    covariance_.bottomRightCorner<3, 3>() = params_.velocity_process_noise *
                                            params_.velocity_process_noise *
                                            Eigen::Matrix3d::Identity();
  }
  initialized_ = true;
}

void JointKalmanFilter::predict(double dt) {
  const TransitionModel model = transitionModel(order_, params_, dt);
  state_ = model.A * state_;
  covariance_ = model.A * covariance_ * model.A.transpose() + model.Q;
}

double JointKalmanFilter::mahalanobisSquared(const Eigen::Vector3d& measurement,
                                             double measurement_noise) const {
  const Eigen::Vector3d residual = measurement - state_.head<3>();
  const Eigen::Matrix3d innovation_covariance =
      covariance_.topLeftCorner<3, 3>() + measurementCovariance(measurement_noise);
  return residual.dot(innovation_covariance.ldlt().solve(residual));
}

bool JointKalmanFilter::update(const Eigen::Vector3d& measurement, double measurement_noise) {
  const Eigen::Matrix3d R = measurementCovariance(measurement_noise);
  const Eigen::Vector3d residual = measurement - state_.head<3>();
  const Eigen::Matrix3d S = covariance_.topLeftCorner<3, 3>() + R;
  // One decomposition of S for the gate (as mahalanobisSquared computes it) and the gain.
  const Eigen::LDLT<Eigen::Matrix3d> S_decomposition(S);
  if (residual.dot(S_decomposition.solve(residual)) > params_.gate * params_.gate) return false;
  // K = P H^T S^-1, with H = [I3 0]: P H^T is the left 6x3 block of P.
  const Eigen::Matrix<double, 6, 3> gain =
      S_decomposition.solve(covariance_.leftCols<3>().transpose()).transpose();
  state_ += gain * residual;
  Matrix6d I_minus_KH = Matrix6d::Identity();
  I_minus_KH.leftCols<3>() -= gain;
  covariance_ = I_minus_KH * covariance_ * I_minus_KH.transpose() + gain * R * gain.transpose();
  return true;
}

}  // namespace skeleton_fusion::core
