// Every sensor's pose refined together over every overlapping pair (Eigen's unsupported
// Levenberg-Marquardt, numerical Jacobian): the sum over the pairs' correspondences of
// |pose_a * p_a - pose_b * p_b|^2, one sensor held fixed (it defines the common frame). Then
// the correspondences beyond max(outlier_factor * median, outlier_floor) are left out and the
// fit is made once more.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "skeleton_fusion/calib/pairwise_fit.h"

namespace skeleton_fusion::calib {

struct RefinementEdge {
  int a = 0, b = 0;                           // sensor indices
  std::vector<Correspondence> correspondences;  // point in a's frame, point in b's
};

struct RefinementParams {
  long max_correspondences_per_edge = 3000;  // evenly thinned beyond (the cost grows with them)
  double outlier_factor = 3.0;
  double outlier_floor = 0.02;  // m
};

struct RefinementResult {
  std::vector<Eigen::Isometry3d> poses;  // sensor frame -> common frame
  // Per edge, the residual (m) of each correspondence kept in the last fit, and how many were
  // left out as outliers.
  std::vector<std::vector<double>> residuals;
  std::vector<long> outliers;
  double rms_before = 0.0, rms_after = 0.0;  // m, over the kept correspondences
  int status = 0;                            // Eigen's LevenbergMarquardtSpace::Status
};

RefinementResult refinePoses(const std::vector<Eigen::Isometry3d>& initial, int fixed,
                             const std::vector<RefinementEdge>& edges,
                             const RefinementParams& params = RefinementParams());

}  // namespace skeleton_fusion::calib
