#include "skeleton_fusion/calib/world_frame.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "skeleton_fusion/eval/percentile.h"

namespace skeleton_fusion::calib {

namespace {

constexpr double kDegrees = 180.0 / M_PI;

Eigen::Vector3d horizontal(const Eigen::Vector3d& v, const Eigen::Vector3d& up) { return v - v.dot(up) * up; }

// A unit vector perpendicular to up, towards `towards` (any when it is vertical).
Eigen::Vector3d horizontalDirection(const Eigen::Vector3d& towards, const Eigen::Vector3d& up) {
  const Eigen::Vector3d h = horizontal(towards, up);
  return h.norm() > 1e-6 ? h.normalized() : up.unitOrthogonal();
}

}  // namespace

WorldFrame worldFrameOf(const std::vector<core::Skeleton>& skeletons, const Eigen::Vector3d& reference_position,
                        const WorldFrameParams& params) {
  WorldFrame frame;
  using core::kHead;
  using core::kLeftFoot;
  using core::kRightFoot;
  std::vector<Eigen::Vector3d> heads_up;
  std::vector<double> heights;
  for (const core::Skeleton& skeleton : skeletons) {
    if (!skeleton.isValid(kHead) || !skeleton.isValid(kLeftFoot) || !skeleton.isValid(kRightFoot)) continue;
    heads_up.push_back(skeleton.positions[kHead] -
                       0.5 * (skeleton.positions[kLeftFoot] + skeleton.positions[kRightFoot]));
    heights.push_back(heads_up.back().norm());
  }
  // Standing: at nearly full height (a squat or a bend is shorter, and leans).
  std::vector<double> sorted_heights = heights;
  std::sort(sorted_heights.begin(), sorted_heights.end());
  const double full_height = sorted_heights.empty() ? 0.0 : eval::percentile(sorted_heights, 0.95);
  std::vector<Eigen::Vector3d> directions;
  for (size_t k = 0; k < heads_up.size(); ++k) {
    if (heights[k] > 0.5 && heights[k] >= params.standing_height * full_height) {
      directions.push_back(heads_up[k].normalized());
    }
  }
  if (directions.empty()) {
    throw std::invalid_argument("no skeleton with a confident head and both feet: the floor and the "
                                "vertical cannot be found (stand in full view of the sensors)");
  }
  // Feet to head, standing skeletons only (a squat or a bend leans away from the vertical).
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  for (const auto& d : directions) up += d;
  up.normalize();
  const double cos_limit = std::cos(params.standing_angle / kDegrees);
  for (int round = 0; round < 3; ++round) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    frame.standing_skeletons = 0;
    for (const auto& d : directions) {
      if (d.dot(up) < cos_limit) continue;
      sum += d;
      ++frame.standing_skeletons;
    }
    if (frame.standing_skeletons == 0) break;
    up = sum.normalized();
  }
  if (frame.standing_skeletons < params.min_skeletons) {
    frame.warnings.push_back("only " + std::to_string(frame.standing_skeletons) +
                             " standing skeletons with a head and both feet (at least " +
                             std::to_string(params.min_skeletons) +
                             " wanted): the vertical may be off; walk upright in full view");
  }
  const Eigen::Vector3d head_up = up;

  // The feet on the floor: each skeleton's lower foot when it is clearly the lower (the other
  // swings), else the mean of both (taking the lower of two noisy feet at one height would put
  // the floor too low by half their noise).
  std::vector<Eigen::Vector3d> floor;
  for (const core::Skeleton& skeleton : skeletons) {
    if (!skeleton.isValid(kLeftFoot) || !skeleton.isValid(kRightFoot)) continue;
    const Eigen::Vector3d& l = skeleton.positions[kLeftFoot];
    const Eigen::Vector3d& r = skeleton.positions[kRightFoot];
    const double difference = l.dot(up) - r.dot(up);
    if (std::abs(difference) < params.feet_level) {
      floor.push_back(0.5 * (l + r));
    } else {
      floor.push_back(difference < 0.0 ? l : r);
    }
  }
  frame.up_disagreement = std::numeric_limits<double>::quiet_NaN();
  std::string up_text;
  for (int round = 0; round < 2 && floor.size() >= 10; ++round) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : floor) mean += p;
    mean /= static_cast<double>(floor.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const auto& p : floor) covariance += (p - mean) * (p - mean).transpose();
    covariance /= static_cast<double>(floor.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const double spread = std::sqrt(std::max(0.0, solver.eigenvalues()(1)));
    Eigen::Vector3d normal = solver.eigenvectors().col(0);
    if (normal.dot(head_up) < 0.0) normal = -normal;
    frame.up_disagreement = std::acos(std::clamp(normal.dot(head_up), -1.0, 1.0)) * kDegrees;
    if (spread < params.min_floor_spread || normal.dot(head_up) < cos_limit) {
      frame.up_from_floor = false;
      break;
    }
    frame.up_from_floor = true;
    up = normal;
    // Outliers of the plane out, and once more.
    std::vector<double> distances;
    for (const auto& p : floor) distances.push_back(std::abs((p - mean).dot(normal)));
    const double limit = 3.0 * eval::median(distances);
    std::vector<Eigen::Vector3d> kept;
    for (const auto& p : floor) {
      if (std::abs((p - mean).dot(normal)) <= limit) kept.push_back(p);
    }
    if (kept.size() < 10) break;
    floor = std::move(kept);
  }
  frame.floor_points = static_cast<long>(floor.size());
  std::ostringstream axes;
  axes.precision(3);
  if (frame.up_from_floor) {
    axes << "z: the normal of the floor plane fitted to " << floor.size()
         << " lowest feet (agrees with the mean feet-to-head direction of " << frame.standing_skeletons
         << " standing skeletons within " << frame.up_disagreement << " deg)";
  } else {
    axes << "z: the mean feet-to-head direction of " << frame.standing_skeletons
         << " standing skeletons (the feet did not cover enough floor for a plane fit)";
    frame.warnings.push_back(
        "the feet did not cover enough floor (at least " + std::to_string(std::lround(params.min_floor_spread * 100)) +
        " cm of spread both ways) for a floor plane: the vertical comes from the standing skeletons alone and may be "
        "off by degrees; walk over the whole area, not along one line");
  }
  std::vector<double> floor_heights;
  for (const auto& p : floor) floor_heights.push_back(p.dot(up));
  const double floor_level = eval::median(floor_heights) - params.foot_height;
  axes << "; z = 0: the median of those feet minus the foot joint's height, "
       << params.foot_height * 100.0 << " cm";

  // The origin: the centre of the area the torsos covered, x towards the reference sensor.
  std::vector<Eigen::Vector3d> torsos;
  for (const core::Skeleton& skeleton : skeletons) {
    if (skeleton.isValid(core::kTorso)) torsos.push_back(horizontal(skeleton.positions[core::kTorso], up));
  }
  if (torsos.empty()) throw std::invalid_argument("no torso seen: the area covered is unknown");
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& t : torsos) centre += t;
  centre /= static_cast<double>(torsos.size());
  Eigen::Vector3d x_axis, y_axis;
  for (int round = 0; round < 3; ++round) {
    x_axis = horizontalDirection(reference_position - centre, up);
    y_axis = up.cross(x_axis);
    std::vector<double> xs, ys;
    for (const auto& t : torsos) {
      xs.push_back((t - centre).dot(x_axis));
      ys.push_back((t - centre).dot(y_axis));
    }
    std::sort(xs.begin(), xs.end());
    std::sort(ys.begin(), ys.end());
    centre += 0.5 * (eval::percentile(xs, params.box_percentile) + eval::percentile(xs, 1.0 - params.box_percentile)) * x_axis +
              0.5 * (eval::percentile(ys, params.box_percentile) + eval::percentile(ys, 1.0 - params.box_percentile)) * y_axis;
  }
  x_axis = horizontalDirection(reference_position - centre, up);
  y_axis = up.cross(x_axis);
  axes << "; origin: on the floor below the centre of the box the torsos covered ("
       << params.box_percentile * 100.0 << "th to " << (1.0 - params.box_percentile) * 100.0
       << "th percentile along x and y); x: horizontal, from the origin towards the reference sensor; y = z x x";
  frame.axes = axes.str();
  const Eigen::Vector3d origin = horizontal(centre, up) + floor_level * up;
  Eigen::Matrix3d rotation;
  rotation.row(0) = x_axis.transpose();
  rotation.row(1) = y_axis.transpose();
  rotation.row(2) = up.transpose();
  frame.common_to_world.linear() = rotation;
  frame.common_to_world.translation() = -rotation * origin;
  return frame;
}

}  // namespace skeleton_fusion::calib
