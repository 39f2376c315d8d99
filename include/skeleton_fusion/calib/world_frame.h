// The world frame of a calibrated rig, from the people the sensors saw (all in one common
// frame): z up with the floor at z = 0, the origin on the floor below the centre of the area
// the people covered, x towards the reference sensor, as the shipped rig files have it.
//   up: the mean feet-to-head direction of the standing skeletons (at least standing_height
//       times the 95th percentile of the feet-to-head distances, and within standing_angle of
//       the mean, three rounds); when the lowest feet over time (each
//       skeleton's lower foot along it, or the mean of both when they are within feet_level
//       of each other) cover
//       at least min_floor_spread in both horizontal directions, the normal of the plane
//       fitted to them (outliers beyond 3 times the median distance left out) if it agrees
//       with the feet-to-head direction within standing_angle.
//   floor: the median height of those feet minus foot_height (NiTE's foot joint is the ankle).
//   origin: the centre of the box (box_percentile to 1 - box_percentile of the torsos along x
//       and y, three rounds with the axes of the last) the torsos covered on the floor plane.
//   x: the horizontal direction from the origin to the reference sensor; y = z cross x.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::calib {

struct WorldFrameParams {
  double foot_height = 0.07;       // m, NiTE's foot joint above the floor when standing
  double standing_angle = 20.0;    // degrees
  double standing_height = 0.9;    // of the 95th percentile feet-to-head distance: standing
  double min_floor_spread = 0.3;   // m, standard deviation of the floor feet along either axis
  long min_skeletons = 30;         // standing skeletons needed
  double feet_level = 0.05;        // m: feet nearer in height both stand on the floor
  double box_percentile = 0.02;    // of the torsos: the box of the area covered (outliers out)
};

struct WorldFrame {
  Eigen::Isometry3d common_to_world = Eigen::Isometry3d::Identity();
  std::string axes;                   // how the axes were chosen, with the figures
  std::vector<std::string> warnings;  // e.g. too few standing skeletons
  long standing_skeletons = 0;
  long floor_points = 0;
  bool up_from_floor = false;         // the floor plane's normal (else feet-to-head)
  double up_disagreement = 0.0;       // degrees between the two directions (NaN: no floor fit)
};

// `skeletons`: confident joints only, in the common frame; `reference_position`: the reference
// sensor's origin in it. Throws std::invalid_argument when no skeleton has a head and both feet.
WorldFrame worldFrameOf(const std::vector<core::Skeleton>& skeletons,
                        const Eigen::Vector3d& reference_position,
                        const WorldFrameParams& params = WorldFrameParams());

}  // namespace skeleton_fusion::calib
