#include "skeleton_fusion/calib/joint_refinement.h"

#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include <algorithm>
#include <cmath>

#include "skeleton_fusion/eval/percentile.h"

namespace skeleton_fusion::calib {

namespace {

struct Pair {
  int a, b;
  Eigen::Vector3d pa, pb;
};

// x holds, per free sensor, a rotation vector and a translation applied to its initial pose:
// R = R0 * exp(w), t = t0 + v.
class PoseResiduals {
 public:
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;

  PoseResiduals(const std::vector<Eigen::Isometry3d>& initial, int fixed, const std::vector<Pair>& pairs)
      : initial_(initial), fixed_(fixed), pairs_(pairs) {
    int next = 0;
    for (size_t k = 0; k < initial.size(); ++k) variable_.push_back(static_cast<int>(k) == fixed ? -1 : next++);
    inputs_ = 6 * next;
  }
  int inputs() const { return inputs_; }
  int values() const { return 3 * static_cast<int>(pairs_.size()); }

  std::vector<Eigen::Isometry3d> poses(const Eigen::VectorXd& x) const {
    std::vector<Eigen::Isometry3d> poses = initial_;
    for (size_t k = 0; k < poses.size(); ++k) {
      const int v = variable_[k];
      if (v < 0) continue;
      const Eigen::Vector3d w = x.segment<3>(6 * v);
      const double angle = w.norm();
      const Eigen::Matrix3d delta =
          angle > 0.0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
      poses[k].linear() = initial_[k].linear() * delta;
      poses[k].translation() = initial_[k].translation() + x.segment<3>(6 * v + 3);
    }
    return poses;
  }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    const std::vector<Eigen::Isometry3d> p = poses(x);
    for (size_t k = 0; k < pairs_.size(); ++k) {
      const Pair& pair = pairs_[k];
      f.segment<3>(3 * static_cast<long>(k)) = p[pair.a] * pair.pa - p[pair.b] * pair.pb;
    }
    return 0;
  }

 private:
  std::vector<Eigen::Isometry3d> initial_;
  int fixed_;
  const std::vector<Pair>& pairs_;
  std::vector<int> variable_;
  int inputs_ = 0;
};

double rmsOf(const std::vector<Pair>& pairs, const std::vector<Eigen::Isometry3d>& poses) {
  double sum = 0.0;
  for (const Pair& pair : pairs) sum += (poses[pair.a] * pair.pa - poses[pair.b] * pair.pb).squaredNorm();
  return pairs.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(pairs.size()));
}

std::vector<Eigen::Isometry3d> solve(const std::vector<Eigen::Isometry3d>& initial, int fixed,
                                     const std::vector<Pair>& pairs, int* status) {
  PoseResiduals residuals(initial, fixed, pairs);
  if (residuals.inputs() == 0 || pairs.empty()) return initial;
  Eigen::NumericalDiff<PoseResiduals> numeric(residuals);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<PoseResiduals>, double> solver(numeric);
  solver.parameters.maxfev = 200 * (residuals.inputs() + 1);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(residuals.inputs());
  *status = static_cast<int>(solver.minimize(x));
  return residuals.poses(x);
}

}  // namespace

RefinementResult refinePoses(const std::vector<Eigen::Isometry3d>& initial, int fixed,
                             const std::vector<RefinementEdge>& edges, const RefinementParams& params) {
  std::vector<Pair> pairs;
  std::vector<size_t> edge_of;
  for (size_t e = 0; e < edges.size(); ++e) {
    const auto& points = edges[e].correspondences;
    const size_t stride = std::max<size_t>(
        1, (points.size() + static_cast<size_t>(params.max_correspondences_per_edge) - 1) /
               static_cast<size_t>(std::max<long>(1, params.max_correspondences_per_edge)));
    for (size_t k = 0; k < points.size(); k += stride) {
      pairs.push_back({edges[e].a, edges[e].b, points[k].a, points[k].b});
      edge_of.push_back(e);
    }
  }
  RefinementResult result;
  result.rms_before = rmsOf(pairs, initial);
  result.poses = solve(initial, fixed, pairs, &result.status);

  // Outliers of the joint solution out, and once more.
  std::vector<double> distances;
  for (const Pair& pair : pairs) {
    distances.push_back((result.poses[pair.a] * pair.pa - result.poses[pair.b] * pair.pb).norm());
  }
  const double threshold = std::max(params.outlier_factor * eval::median(distances), params.outlier_floor);
  std::vector<Pair> kept;
  std::vector<size_t> kept_edge;
  result.outliers.assign(edges.size(), 0);
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (distances[k] > threshold) {
      ++result.outliers[edge_of[k]];
      continue;
    }
    kept.push_back(pairs[k]);
    kept_edge.push_back(edge_of[k]);
  }
  result.poses = solve(result.poses, fixed, kept, &result.status);
  result.rms_after = rmsOf(kept, result.poses);
  result.residuals.assign(edges.size(), {});
  for (size_t k = 0; k < kept.size(); ++k) {
    const Pair& pair = kept[k];
    result.residuals[kept_edge[k]].push_back(
        (result.poses[pair.a] * pair.pa - result.poses[pair.b] * pair.pb).norm());
  }
  return result;
}

}  // namespace skeleton_fusion::calib
