#include "skeleton_fusion/calib/rig_calibration.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "skeleton_fusion/core/person_association.h"
#include "skeleton_fusion/eval/percentile.h"

namespace skeleton_fusion::calib {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// Captures in which the sensor tracked someone with at least three confident anchors.
long capturesWithSomeone(const SensorRecording& recording, double min_confidence) {
  long count = 0;
  for (const Capture& capture : recording.captures) {
    for (const UserSkeleton& user : capture.users) {
      const core::BodyAnchors anchors = core::bodyAnchors(confidentJoints(user.skeleton, min_confidence));
      if (std::count(anchors.valid.begin(), anchors.valid.end(), true) >= 3) {
        ++count;
        break;
      }
    }
  }
  return count;
}

std::string millimetres(double metres) { return std::to_string(std::lround(metres * 1e3)) + " mm"; }

}  // namespace

PoseError poseError(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  PoseError error;
  error.position = (estimate.translation() - truth.translation()).norm();
  error.angle = Eigen::AngleAxisd(truth.linear().transpose() * estimate.linear()).angle() * 180.0 / M_PI;
  return error;
}

CalibrationResult calibrateRig(const std::vector<SensorRecording>& recordings, const CalibrationParams& params) {
  const int n = static_cast<int>(recordings.size());
  std::vector<std::string> names;
  for (const SensorRecording& recording : recordings) names.push_back(recording.name);
  if (n < 2) {
    throw CalibrationError("calibration needs at least two sensors that saw the person at once; given " +
                           std::to_string(n) + (n == 1 ? " (" + names.front() + ")" : "") +
                           ": record with every sensor of the rig");
  }
  for (int k = 0; k < n; ++k) {
    if (std::find(names.begin(), names.begin() + k, names[k]) != names.begin() + k) {
      throw CalibrationError("sensor " + names[k] + " is given twice");
    }
  }
  const std::string reference = params.reference.empty() ? names.front() : params.reference;
  const auto found = std::find(names.begin(), names.end(), reference);
  if (found == names.end()) {
    throw CalibrationError("the reference sensor " + reference + " is not among the sensors (" + joined(names) + ")");
  }
  const int ref = static_cast<int>(found - names.begin());
  const double min_confidence = params.pairwise.min_confidence;
  for (const SensorRecording& recording : recordings) {
    if (capturesWithSomeone(recording, min_confidence) == 0) {
      throw CalibrationError("sensor " + recording.name + " saw nobody (" +
                             std::to_string(recording.captures.size()) +
                             " captures, none with a tracked person): check that it runs and looks at "
                             "the area you walk, or leave it out (--sensors)");
    }
  }

  // Every pair.
  CalibrationResult result;
  result.reference = reference;
  std::vector<PairwiseFit> fits;
  std::vector<std::pair<int, int>> pair_index;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      PairwiseParams pairwise = params.pairwise;
      pairwise.seed = params.pairwise.seed + static_cast<unsigned>(i * n + j);
      fits.push_back(fitSensorPair(recordings[i], recordings[j], pairwise));
      pair_index.push_back({i, j});
      PairSummary summary;
      summary.a = names[i];
      summary.b = names[j];
      summary.ok = fits.back().ok;
      summary.problem = fits.back().problem;
      summary.frames_seen = fits.back().frames_seen;
      summary.frames = fits.back().frames;
      summary.mirrored = fits.back().mirrored;
      summary.clock_offset = fits.back().clock_offset;
      summary.median = fits.back().median;
      summary.p95 = fits.back().p95;
      result.pairs.push_back(summary);
    }
  }

  // The spanning tree from the reference, the most agreeing views first (Prim).
  std::vector<Eigen::Isometry3d> poses(n, Eigen::Isometry3d::Identity());  // sensor -> common
  std::vector<double> offsets(n, 0.0);
  std::vector<int> parent(n, -1);
  std::vector<char> placed(n, 0);
  placed[ref] = 1;
  for (;;) {
    int best = -1;
    for (size_t e = 0; e < fits.size(); ++e) {
      const auto [i, j] = pair_index[e];
      if (!fits[e].ok || placed[i] == placed[j]) continue;
      if (best < 0 || fits[e].frames > fits[best].frames) best = static_cast<int>(e);
    }
    if (best < 0) break;
    const auto [i, j] = pair_index[best];
    const PairwiseFit& fit = fits[best];
    if (placed[i]) {  // j from i: j's points into i's frame
      poses[j] = poses[i] * fit.b_to_a;
      offsets[j] = offsets[i] + fit.clock_offset;
      parent[j] = i;
      placed[j] = 1;
    } else {
      poses[i] = poses[j] * fit.b_to_a.inverse();
      offsets[i] = offsets[j] - fit.clock_offset;
      parent[i] = j;
      placed[i] = 1;
    }
  }
  std::vector<std::string> unplaced;
  for (int k = 0; k < n; ++k) {
    if (!placed[k]) unplaced.push_back(names[k]);
  }
  if (!unplaced.empty()) {
    std::vector<std::string> placed_names;
    for (int k = 0; k < n; ++k) {
      if (placed[k]) placed_names.push_back(names[k]);
    }
    std::ostringstream error;
    error << "sensor" << (unplaced.size() > 1 ? "s " : " ") << joined(unplaced)
          << " cannot be placed: no usable view of a person in common with the sensors placed from the reference ("
          << joined(placed_names) << ")";
    // Why, pair by pair (the best tried pair of each unplaced sensor).
    for (int k = 0; k < n; ++k) {
      if (placed[k]) continue;
      int best = -1;
      for (size_t e = 0; e < fits.size(); ++e) {
        if (pair_index[e].first != k && pair_index[e].second != k) continue;
        if (fits[e].ok) continue;
        if (best < 0 || fits[e].frames_seen > fits[best].frames_seen) best = static_cast<int>(e);
      }
      if (best >= 0) error << "; " << names[k] << ": " << fits[best].problem;
    }
    error << ". Walk closer to " << (unplaced.size() > 1 ? "them" : "it") << " and stay longer where "
          << (unplaced.size() > 1 ? "they overlap" : "it overlaps") << " a placed sensor";
    throw CalibrationError(error.str());
  }

  // The joint refinement over every usable pair.
  std::vector<RefinementEdge> edges;
  std::vector<size_t> edge_pair;
  for (size_t e = 0; e < fits.size(); ++e) {
    if (!fits[e].ok) continue;
    edges.push_back({pair_index[e].first, pair_index[e].second, fits[e].correspondences});
    edge_pair.push_back(e);
  }
  const RefinementResult refined = refinePoses(poses, ref, edges, params.refinement);
  poses = refined.poses;
  result.rms_before = refined.rms_before;
  result.rms_after = refined.rms_after;
  std::vector<std::vector<double>> residuals(n);
  std::vector<long> pairs(n, 0), correspondences(n, 0);
  for (size_t e = 0; e < edges.size(); ++e) {
    PairSummary& summary = result.pairs[edge_pair[e]];
    summary.refined_median = eval::median(refined.residuals[e]);
    for (const int k : {edges[e].a, edges[e].b}) {
      residuals[k].insert(residuals[k].end(), refined.residuals[e].begin(), refined.residuals[e].end());
      pairs[k] += fits[edge_pair[e]].frames;
      correspondences[k] += static_cast<long>(refined.residuals[e].size());
    }
  }

  // The world frame, from every sensor's skeletons in the common frame.
  std::vector<core::Skeleton> skeletons;
  long total = 0;
  for (const SensorRecording& recording : recordings) {
    for (const Capture& capture : recording.captures) total += static_cast<long>(capture.users.size());
  }
  const long stride = std::max<long>(1, total / 20000);
  long counter = 0;
  for (int k = 0; k < n; ++k) {
    for (const Capture& capture : recordings[k].captures) {
      for (const UserSkeleton& user : capture.users) {
        if (counter++ % stride != 0) continue;
        skeletons.push_back(core::transformed(confidentJoints(user.skeleton, min_confidence), poses[k]));
      }
    }
  }
  WorldFrame world;
  try {
    world = worldFrameOf(skeletons, poses[ref].translation(), params.world);
  } catch (const std::invalid_argument& error) {
    throw CalibrationError(error.what());
  }
  result.axes = world.axes;
  result.warnings = world.warnings;

  for (int k = 0; k < n; ++k) {
    SensorCalibration sensor;
    sensor.name = names[k];
    sensor.optical_to_world = world.common_to_world * poses[k];
    std::sort(residuals[k].begin(), residuals[k].end());
    sensor.residual_median = eval::percentile(residuals[k], 0.5);
    sensor.residual_p95 = eval::percentile(residuals[k], 0.95);
    sensor.pairs = pairs[k];
    sensor.correspondences = correspondences[k];
    sensor.clock_offset = offsets[k];
    sensor.reached_from = parent[k] >= 0 ? names[parent[k]] : "";
    if (sensor.residual_median > params.max_residual_median) {
      result.warnings.push_back("sensor " + sensor.name + ": residual median " + millimetres(sensor.residual_median) +
                                " above " + millimetres(params.max_residual_median) +
                                ": its pose is doubtful; walk closer to it and stay longer where it overlaps "
                                "another sensor");
    }
    result.sensors.push_back(sensor);
  }
  return result;
}

}  // namespace skeleton_fusion::calib
