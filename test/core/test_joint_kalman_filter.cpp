#include <gtest/gtest.h>

#include "skeleton_fusion/core/joint_kalman_filter.h"

using namespace skeleton_fusion::core;

TEST(JointKalmanFilter, MatricesAtFiftyMillisecondsAreThePapers) {
  const TransitionModel model = transitionModel(1, KalmanParams(), 0.05);
  // A = [[I, I step], [0, 0.8 I]]: with velocity in m/s the coupling is dt = 0.05.
  EXPECT_DOUBLE_EQ(model.A(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(model.A(0, 3), 0.05);
  EXPECT_DOUBLE_EQ(model.A(3, 3), 0.8);
  EXPECT_DOUBLE_EQ(model.A(3, 0), 0.0);
  // Q = diag(100 mm, 100 mm/step)^2 = diag(0.1 m, 2 m/s)^2.
  EXPECT_NEAR(model.Q(0, 0), 0.01, 1e-15);
  EXPECT_NEAR(model.Q(4, 4), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(model.Q(0, 3), 0.0);
  // Twice the step: velocity decays 0.8^2, noise doubles.
  const TransitionModel longer = transitionModel(1, KalmanParams(), 0.1);
  EXPECT_NEAR(longer.A(5, 5), 0.64, 1e-12);
  EXPECT_NEAR(longer.Q(1, 1), 0.02, 1e-15);
  const TransitionModel constant = transitionModel(0, KalmanParams(), 0.05);
  EXPECT_DOUBLE_EQ(constant.A(0, 3), 0.0);
  EXPECT_DOUBLE_EQ(constant.A(3, 3), 0.0);
  EXPECT_DOUBLE_EQ(constant.Q(3, 3), 0.0);
}

TEST(JointKalmanFilter, PredictAndUpdateAsComputedByHand) {
  JointKalmanFilter filter(1);
  filter.initialize(Eigen::Vector3d::Zero());  // P = diag(0.04, 4)
  filter.predict(0.05);
  // P_pp = 0.04 + 0.05^2 * 4 + 0.01 = 0.06; P_pv = 0.05 * 0.8 * 4 = 0.16; P_vv = 0.64*4 + 4.
  EXPECT_NEAR(filter.covariance()(0, 0), 0.06, 1e-12);
  EXPECT_NEAR(filter.covariance()(0, 3), 0.16, 1e-12);
  EXPECT_NEAR(filter.covariance()(3, 3), 6.56, 1e-12);
  // S = 0.06 + 0.04 = 0.1; r = 0.1 -> r^2/S = 0.1.
  EXPECT_NEAR(filter.mahalanobisSquared(Eigen::Vector3d(0.1, 0, 0)), 0.1, 1e-12);
  ASSERT_TRUE(filter.update(Eigen::Vector3d(0.1, 0, 0)));
  // K = (0.06, 0.16) / 0.1 = (0.6, 1.6).
  EXPECT_NEAR(filter.position().x(), 0.06, 1e-12);
  EXPECT_NEAR(filter.velocity().x(), 0.16, 1e-12);
  EXPECT_NEAR(filter.position().y(), 0.0, 1e-12);
  // Joseph form: (1 - 0.6)^2 0.06 + 0.6^2 0.04 = 0.024 = (1 - K) P.
  EXPECT_NEAR(filter.covariance()(0, 0), 0.024, 1e-12);
  // P_vv = 6.56 - 1.6 * 0.16 = 6.304.
  EXPECT_NEAR(filter.covariance()(3, 3), 6.304, 1e-12);
}

TEST(JointKalmanFilter, GateRejectsFarMeasurements) {
  JointKalmanFilter filter(1);
  filter.initialize(Eigen::Vector3d::Zero());
  filter.predict(0.05);
  // r = 1 m: r^2 / S = 1 / 0.1 = 10 > g^2 = 4.
  EXPECT_FALSE(filter.update(Eigen::Vector3d(1.0, 0, 0)));
  EXPECT_DOUBLE_EQ(filter.position().x(), 0.0);
  EXPECT_NEAR(filter.covariance()(0, 0), 0.06, 1e-12);
  // With g = 3.5 (g^2 = 12.25) the same measurement passes.
  KalmanParams wide;
  wide.gate = 3.5;
  filter.setParams(wide);
  EXPECT_TRUE(filter.update(Eigen::Vector3d(1.0, 0, 0)));
}

TEST(JointKalmanFilter, OrderZeroIsAConstantPositionAverager) {
  JointKalmanFilter filter(0);
  filter.initialize(Eigen::Vector3d(1, 1, 1));
  filter.predict(0.05);  // P = 0.04 + 0.01
  EXPECT_NEAR(filter.covariance()(0, 0), 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(filter.covariance()(3, 3), 0.0);
  ASSERT_TRUE(filter.update(Eigen::Vector3d(1.2, 1, 1)));
  // K = 0.05 / 0.09.
  EXPECT_NEAR(filter.position().x(), 1.0 + 0.2 * 0.05 / 0.09, 1e-12);
  EXPECT_DOUBLE_EQ(filter.velocity().x(), 0.0);
  EXPECT_THROW(JointKalmanFilter(2), std::invalid_argument);
}

TEST(JointKalmanFilter, AMeasurementsOwnNoiseActsAsItsR) {
  KalmanParams params;
  params.measurement_noise = 0.2;
  JointKalmanFilter with_argument(1, params), with_params(1, params);
  with_argument.initialize(Eigen::Vector3d(1.0, 2.0, 0.5));
  with_params.initialize(Eigen::Vector3d(1.0, 2.0, 0.5));
  with_argument.predict(0.05);
  with_params.predict(0.05);
  KalmanParams own = params;
  own.measurement_noise = 0.05;
  with_params.setParams(own);
  const Eigen::Vector3d measurement(1.05, 1.98, 0.52);
  EXPECT_DOUBLE_EQ(with_argument.mahalanobisSquared(measurement, 0.05),
                   with_params.mahalanobisSquared(measurement));
  ASSERT_TRUE(with_argument.update(measurement, 0.05));
  ASSERT_TRUE(with_params.update(measurement));
  EXPECT_TRUE(with_argument.state().isApprox(with_params.state(), 1e-12));
  EXPECT_TRUE(with_argument.covariance().isApprox(with_params.covariance(), 1e-12));
}
