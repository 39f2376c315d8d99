// Every sensor's pose from the skeletons alone (no checkerboard, no measured rig): a person
// walks around the rig and each pair of sensors that saw them at once gives a pairwise fit
// (pairwise_fit.h); a spanning tree over the pairs (the most agreeing views first) from the
// reference sensor gives every sensor a first pose and its clock offset, also a sensor that
// never overlaps the reference; the joint refinement (joint_refinement.h) fits them all over
// every usable pair; the world frame (world_frame.h) puts z up, the floor at 0 and x towards
// the reference.
//
// Bad input is refused with CalibrationError naming the sensor and what to do: fewer than two
// sensors, a sensor that saw nobody, a sensor no usable pair reaches (too few common views,
// or a person who never moved while two sensors saw them), groups of sensors with no view in
// common. A sensor whose residual is above max_residual_median gets a warning.
#pragma once

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

#include "skeleton_fusion/calib/joint_refinement.h"
#include "skeleton_fusion/calib/pairwise_fit.h"
#include "skeleton_fusion/calib/sensor_recording.h"
#include "skeleton_fusion/calib/world_frame.h"

namespace skeleton_fusion::calib {

class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CalibrationParams {
  std::string reference;               // empty: the first sensor
  PairwiseParams pairwise;
  RefinementParams refinement;
  WorldFrameParams world;
  double max_residual_median = 0.06;   // m: above, the sensor is named in a warning
};

struct SensorCalibration {
  std::string name;
  Eigen::Isometry3d optical_to_world = Eigen::Isometry3d::Identity();
  double residual_median = 0.0, residual_p95 = 0.0;  // m, of its correspondences after refinement
  long pairs = 0;            // views of a person it shares with other sensors (agreeing user pairs)
  long correspondences = 0;  // joints of those in the refinement
  double clock_offset = 0.0;  // s: its clock reads the reference's plus this
  std::string reached_from;   // its parent in the spanning tree (empty: the reference)
};

struct PairSummary {
  std::string a, b;
  bool ok = false;
  std::string problem;
  long frames_seen = 0, frames = 0, mirrored = 0;
  double clock_offset = 0.0;          // s, b's clock minus a's
  double median = 0.0, p95 = 0.0;     // m, after the pairwise fit
  double refined_median = 0.0;        // m, after the joint refinement (0 when unused)
};

struct CalibrationResult {
  std::string reference;
  std::vector<SensorCalibration> sensors;  // in the order given
  std::vector<PairSummary> pairs;
  std::string axes;                        // how the world axes were chosen
  std::vector<std::string> warnings;
  double rms_before = 0.0, rms_after = 0.0;  // m, of the joint refinement
};

// How far a pose is from another: its origin's distance (m) and the angle (degrees) of the
// rotation between them.
struct PoseError {
  double position = 0.0;
  double angle = 0.0;
};
PoseError poseError(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth);

CalibrationResult calibrateRig(const std::vector<SensorRecording>& recordings,
                               const CalibrationParams& params = CalibrationParams());

}  // namespace skeleton_fusion::calib
