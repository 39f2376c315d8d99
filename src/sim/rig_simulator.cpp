#include "skeleton_fusion/sim/rig_simulator.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace skeleton_fusion::sim {

RigSimulator::RigSimulator(const RigConfig& rig, const NiteErrorParams& errors,
                           const Motion& motion, const SimulatorOptions& options)
    : rig_(rig), motion_(motion), options_(options), random_(options.seed),
      depth_noise_at_2m_(errors.depth_noise_at_2m),
      edge_flip_probability_(errors.edge_flip_probability) {
  if (motion_.frames.size() < 2) {
    throw std::invalid_argument("RigSimulator: motion '" + motion_.name + "' has " +
                                std::to_string(motion_.frames.size()) +
                                " frames; it needs at least 2");
  }
  if (rig_.sensors.empty()) throw std::invalid_argument("RigSimulator: the rig has no sensor");
  std::uniform_real_distribution<double> phase(0.0, options.phase_max);
  for (size_t k = 0; k < rig_.sensors.size(); ++k) {
    const SensorConfig& sensor = rig_.sensors[k];
    cameras_.push_back(sensor.camera());
    // Each sensor's tracker gets its own stream of random numbers, derived from the seed; the
    // seed itself is the run's, for the bias common to every sensor.
    trackers_.emplace_back(errors, cameras_.back(), sensor.min_range, sensor.max_range,
                           options.seed * 7919u + static_cast<unsigned>(k) * 104729u + 17u,
                           options.seed);
    phases_.push_back(options.phase_max > 0.0 ? phase(random_) : 0.0);
    next_index_.push_back(0);
  }
}

core::Skeleton RigSimulator::truthAt(double t) const { return skeletonAt(motion_, t); }

long RigSimulator::captureCount() const {
  long count = 0;
  for (size_t k = 0; k < rig_.sensors.size(); ++k) {
    const double span = motion_.duration() - phases_[k];
    if (span >= 0.0) count += static_cast<long>(std::floor(span * rig_.sensors[k].rate + 1e-9)) + 1;
  }
  return count;
}

void RigSimulator::segment(const DepthImage& depth, const SensorConfig& sensor,
                           uint16_t user_id, std::vector<uint8_t>* labels) {
  const int width = depth.width, height = depth.height;
  // The body where the sensor measures depth, then ragged edges: a pixel whose 4-neighbours
  // disagree with it flips with edge_flip_probability.
  scratch_mask_.assign(static_cast<size_t>(width) * height, 0);
  for (size_t i = 0; i < scratch_mask_.size(); ++i) {
    const float z = depth.depth[i];
    scratch_mask_[i] = z >= sensor.min_range && z <= sensor.max_range ? 1 : 0;
  }
  labels->assign(scratch_mask_.size(), 0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const uint8_t label = static_cast<uint8_t>(std::min<uint16_t>(user_id, 255));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      bool inside = scratch_mask_[i] != 0;
      const bool edge = (x > 0 && scratch_mask_[i - 1] != scratch_mask_[i]) ||
                        (x + 1 < width && scratch_mask_[i + 1] != scratch_mask_[i]) ||
                        (y > 0 && scratch_mask_[i - width] != scratch_mask_[i]) ||
                        (y + 1 < height && scratch_mask_[i + width] != scratch_mask_[i]);
      if (edge && unit(random_) < edge_flip_probability_) inside = !inside;
      (*labels)[i] = inside ? label : 0;
    }
  }
}

bool RigSimulator::next(SensorCapture* capture) {
  int sensor = -1;
  double earliest = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < rig_.sensors.size(); ++k) {
    const double t = phases_[k] + next_index_[k] / rig_.sensors[k].rate;
    if (t < earliest) {
      earliest = t;
      sensor = static_cast<int>(k);
    }
  }
  if (earliest > motion_.duration() + 1e-9) return false;
  ++next_index_[sensor];

  const SensorConfig& config = rig_.sensors[sensor];
  const core::PinholeCamera& camera = cameras_[sensor];
  const core::Skeleton truth = truthAt(earliest);
  DepthImage& depth = options_.depth_images ? capture->depth : scratch_depth_;
  renderDepth(bodyCapsules(truth, options_.radii), camera, &depth);

  capture->sensor = sensor;
  capture->capture_time = earliest;
  capture->stamp = trackers_[sensor].stamp(earliest);
  capture->nite = trackers_[sensor].observe(earliest, truth, depth);
  capture->width = depth.width;
  capture->height = depth.height;
  segment(depth, config, capture->nite.user_id, &capture->user_map);
  if (options_.depth_images) {
    // Kinect-class depth noise grows with the square of the distance.
    for (float& z : depth.depth) {
      if (z <= 0.0f) continue;
      const double sigma = depth_noise_at_2m_ * (z / 2.0) * (z / 2.0);
      std::normal_distribution<double> noise(0.0, sigma);
      z = static_cast<float>(z + (sigma > 0.0 ? noise(random_) : 0.0));
      if (z < config.min_range || z > config.max_range) z = 0.0f;
    }
  } else {
    capture->depth = DepthImage();
  }
  return true;
}

core::SensorInput toSensorInput(const SensorCapture& capture, const SensorConfig& sensor) {
  core::SensorInput input;
  input.camera = sensor.camera();
  input.name = sensor.name;  // the engine names the sensor in its messages
  input.has_skeleton = capture.nite.tracked;
  if (input.has_skeleton) {
    input.skeleton =
        core::transformed(capture.nite.skeleton, input.camera.worldToCamera().inverse());
  }
  input.mask = core::maskOfLabel(capture.user_map.data(), capture.width, capture.height,
                                 capture.width, capture.nite.user_id);
  return input;
}

}  // namespace skeleton_fusion::sim
