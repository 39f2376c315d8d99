#include "skeleton_fusion/eval/rigid_alignment.h"

#include "skeleton_fusion/eval/percentile.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace skeleton_fusion::eval {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// m: the standard deviation of the points along their second principal axis (0 on a line).
double secondarySpread(const Eigen::Matrix3Xd& points) {
  const Eigen::Matrix3Xd centred = points.colwise() - points.rowwise().mean();
  const Eigen::Matrix3d covariance = centred * centred.transpose() / static_cast<double>(points.cols());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  return std::sqrt(std::max(0.0, solver.eigenvalues()(1)));  // ascending: (1) is the middle one
}

// The kept pairs as matrices; throws when too few or on a line.
void checkedColumns(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                    const std::vector<size_t>& kept, const RigidFitOptions& options,
                    const std::string& when, Eigen::Matrix3Xd* from, Eigen::Matrix3Xd* to) {
  if (static_cast<long>(kept.size()) < options.min_pairs) {
    std::ostringstream error;
    error << "rigid fit: " << kept.size() << " point pairs " << when << ", at least "
          << options.min_pairs << " are needed";
    throw std::invalid_argument(error.str());
  }
  from->resize(3, static_cast<long>(kept.size()));
  to->resize(3, static_cast<long>(kept.size()));
  for (size_t column = 0; column < kept.size(); ++column) {
    from->col(static_cast<long>(column)) = source[kept[column]];
    to->col(static_cast<long>(column)) = target[kept[column]];
  }
  for (const auto& [points, name] : {std::pair<const Eigen::Matrix3Xd*, const char*>{from, "source"},
                                     {to, "target"}}) {
    const double spread = secondarySpread(*points);
    if (spread < options.min_spread) {
      std::ostringstream error;
      error << "rigid fit: the " << kept.size() << " " << name << " points " << when
            << " lie on a line (spread " << spread * 1e3 << " mm across it, at least "
            << options.min_spread * 1e3 << " mm needed): the rotation about it is undetermined";
      throw std::invalid_argument(error.str());
    }
  }
}
}  // namespace

std::string RigidFitOptions::validationError() const {
  std::ostringstream error;
  if (!(outlier_factor > 1.0) || !std::isfinite(outlier_factor)) {
    error << "outlier_factor " << outlier_factor << " must be finite and above 1";
  } else if (!(outlier_floor >= 0.0) || !std::isfinite(outlier_floor)) {
    error << "outlier_floor " << outlier_floor << " m must be finite and not negative";
  } else if (max_iterations < 1) {
    error << "max_iterations " << max_iterations << " must be at least 1";
  } else if (min_pairs < 3) {
    error << "min_pairs " << min_pairs << " must be at least 3";
  } else if (!(min_spread > 0.0) || !std::isfinite(min_spread)) {
    error << "min_spread " << min_spread << " m must be positive";
  }
  return error.str();
}

RigidFit fitRigidTransform(const std::vector<Eigen::Vector3d>& source,
                           const std::vector<Eigen::Vector3d>& target,
                           const RigidFitOptions& options) {
  const std::string invalid = options.validationError();
  if (!invalid.empty()) throw std::invalid_argument("rigid fit: " + invalid);
  if (source.size() != target.size()) {
    throw std::invalid_argument("rigid fit: " + std::to_string(source.size()) +
                                " source points but " + std::to_string(target.size()) +
                                " target points");
  }
  RigidFit fit;
  fit.pairs_total = static_cast<long>(source.size());
  std::vector<size_t> kept(source.size());
  for (size_t pair = 0; pair < kept.size(); ++pair) kept[pair] = pair;
  std::vector<double> residuals(source.size());
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    Eigen::Matrix3Xd from, to;
    checkedColumns(source, target, kept,
                   options, iteration == 1 ? "given" : "left after outlier rejection", &from, &to);
    fit.transform.matrix() = Eigen::umeyama(from, to, false);
    fit.iterations = iteration;
    fit.pairs_used = static_cast<long>(kept.size());
    double squared = 0.0;
    for (const size_t pair : kept) squared += (fit.transform * source[pair] - target[pair]).squaredNorm();
    fit.rms = std::sqrt(squared / static_cast<double>(kept.size()));
    for (size_t pair = 0; pair < source.size(); ++pair) {
      residuals[pair] = (fit.transform * source[pair] - target[pair]).norm();
    }
    fit.median = median(residuals);
    const double threshold = std::max(options.outlier_factor * fit.median, options.outlier_floor);
    std::vector<size_t> inliers;
    for (size_t pair = 0; pair < source.size(); ++pair) {
      if (residuals[pair] <= threshold) inliers.push_back(pair);
    }
    if (inliers == kept) break;
    if (iteration == options.max_iterations) break;  // the fit of the last kept set stands
    kept = std::move(inliers);
  }
  return fit;
}

namespace {
// The fit of every joint valid in both, the truth mirrored when `mirror`, the estimate of each
// pair f mirrored when relabelled[f].
RigidFit fitPairs(const std::vector<SkeletonPair>& pairs, bool mirror,
                  const std::vector<char>& relabelled, const RigidFitOptions& options) {
  std::vector<Eigen::Vector3d> source, target;
  for (size_t f = 0; f < pairs.size(); ++f) {
    const core::Skeleton truth = mirror ? core::mirrored(pairs[f].truth) : pairs[f].truth;
    const core::Skeleton estimate =
        relabelled[f] ? core::mirrored(pairs[f].estimate) : pairs[f].estimate;
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      if (!truth.isValid(joint) || !estimate.isValid(joint)) continue;
      source.push_back(truth.positions[joint]);
      target.push_back(estimate.positions[joint]);
    }
  }
  return fitRigidTransform(source, target, options);
}
}  // namespace

SkeletonAlignment alignSkeletons(const std::vector<SkeletonPair>& pairs,
                                 const RigidFitOptions& options) {
  if (options.relabel_rounds < 0) {
    throw std::invalid_argument("rigid fit: relabel_rounds " +
                                std::to_string(options.relabel_rounds) + " must not be negative");
  }
  std::vector<char> relabelled(pairs.size(), 0);
  SkeletonAlignment alignment;
  alignment.frames = static_cast<long>(pairs.size());
  std::string as_is_error;
  RigidFit as_is, mirrored;
  bool have_as_is = false, have_mirrored = false;
  try {
    as_is = fitPairs(pairs, false, relabelled, options);
    have_as_is = true;
  } catch (const std::invalid_argument& error) {
    as_is_error = error.what();
  }
  try {
    mirrored = fitPairs(pairs, true, relabelled, options);
    have_mirrored = true;
  } catch (const std::invalid_argument&) {
  }
  if (!have_as_is && !have_mirrored) throw std::invalid_argument(as_is_error);
  alignment.rms_as_is = have_as_is ? as_is.rms : kNaN;
  alignment.rms_mirrored = have_mirrored ? mirrored.rms : kNaN;
  alignment.mirrored = !have_as_is || (have_mirrored && mirrored.rms < as_is.rms);
  alignment.fit = alignment.mirrored ? mirrored : as_is;

  for (int round = 0; round < options.relabel_rounds; ++round) {
    bool changed = false;
    for (size_t f = 0; f < pairs.size(); ++f) {
      const bool relabel = !core::labelledLike(pairs[f].estimate, alignedTruth(pairs[f].truth, alignment));
      changed = changed || relabel != static_cast<bool>(relabelled[f]);
      relabelled[f] = relabel;
    }
    if (!changed) break;
    try {
      alignment.fit = fitPairs(pairs, alignment.mirrored, relabelled, options);
    } catch (const std::invalid_argument&) {
      break;  // the relabelled pairs are degenerate: the fit before stands
    }
  }
  alignment.relabelled_frames = 0;
  for (const char relabel : relabelled) alignment.relabelled_frames += relabel ? 1 : 0;
  return alignment;
}

core::Skeleton alignedTruth(const core::Skeleton& truth, const SkeletonAlignment& alignment) {
  return core::transformed(alignment.mirrored ? core::mirrored(truth) : truth,
                           alignment.fit.transform);
}

Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0)));
}

}  // namespace skeleton_fusion::eval
