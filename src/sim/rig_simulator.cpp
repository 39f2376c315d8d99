#include "skeleton_fusion/sim/rig_simulator.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace skeleton_fusion::sim {

namespace {

constexpr double kTimeTolerance = 1e-9;  // s: a capture on the scene's end is within it

void requireFrames(const Motion& motion) {
  if (motion.frames.size() < 2) {
    throw std::invalid_argument("RigSimulator: motion '" + motion.name + "' has " +
                                std::to_string(motion.frames.size()) +
                                " frames; it needs at least 2");
  }
}

std::vector<PlacedMotion> alone(const Motion& motion) {
  requireFrames(motion);
  return {PlacedMotion(ScenePerson(), motion)};
}

bool inRange(float z, const SensorConfig& sensor) {
  return z >= sensor.min_range && z <= sensor.max_range;
}

}  // namespace

RigSimulator::RigSimulator(const RigConfig& rig, const NiteErrorParams& errors, const Motion& motion,
                           const SimulatorOptions& options)
    : RigSimulator(rig, errors, alone(motion), options) {}

RigSimulator::RigSimulator(const RigConfig& rig, const NiteErrorParams& errors,
                           std::vector<PlacedMotion> people, const SimulatorOptions& options)
    : rig_(rig), people_(std::move(people)), options_(options), random_(options.seed),
      depth_noise_at_2m_(errors.depth_noise_at_2m),
      edge_flip_probability_(errors.edge_flip_probability) {
  if (people_.empty() || static_cast<int>(people_.size()) > kMaxScenePeople) {
    throw std::invalid_argument("RigSimulator: " + std::to_string(people_.size()) +
                                " people; give 1 to " + std::to_string(kMaxScenePeople));
  }
  for (const PlacedMotion& person : people_) {
    requireFrames(person.motion());
    duration_ = std::max(duration_, person.stop());
  }
  if (rig_.sensors.empty()) throw std::invalid_argument("RigSimulator: the rig has no sensor");
  if (!(options.phase_max >= 0.0 && options.phase_max <= 1.0)) {
    throw std::invalid_argument("RigSimulator: phase_max " + std::to_string(options.phase_max) +
                                " s must be in [0, 1]");
  }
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

std::vector<PersonTruth> RigSimulator::truthAt(double t) const {
  std::vector<PersonTruth> present;
  for (size_t p = 0; p < people_.size(); ++p) {
    const PlacedMotion& person = people_[p];
    if (person.presentAt(t)) present.push_back({static_cast<int>(p), person.skeletonAt(t)});
  }
  return present;
}

core::Skeleton RigSimulator::personTruthAt(int person, double t) const {
  return people_.at(person).skeletonAt(t);
}

std::vector<double> RigSimulator::clockOffsets() const {
  std::vector<double> offsets;
  for (const NiteErrorModel& tracker : trackers_) offsets.push_back(tracker.clockOffset());
  return offsets;
}

long RigSimulator::captureCount() const {
  long count = 0;
  for (size_t k = 0; k < rig_.sensors.size(); ++k) {
    const double span = duration_ - phases_[k];
    if (span >= 0.0) count += static_cast<long>(std::floor(span * rig_.sensors[k].rate + 1e-9)) + 1;
  }
  return count;
}

void RigSimulator::render(const std::vector<PersonTruth>& present, const core::PinholeCamera& camera,
                          DepthImage* depth) {
  if (present.size() <= 1) {
    renderDepth(present.empty() ? std::vector<Capsule>() : bodyCapsules(present[0].skeleton, options_.radii),
                camera, depth);
    return;
  }
  // Each person alone (for how much of them the others hide), then the nearest of them.
  person_depth_.resize(present.size());
  for (size_t i = 0; i < present.size(); ++i) {
    renderDepth(bodyCapsules(present[i].skeleton, options_.radii), camera, &person_depth_[i]);
  }
  *depth = person_depth_[0];
  owner_.assign(depth->depth.size(), -1);
  for (size_t i = 0; i < present.size(); ++i) {
    const std::vector<float>& alone = person_depth_[i].depth;
    for (size_t pixel = 0; pixel < alone.size(); ++pixel) {
      const float z = alone[pixel];
      if (z > 0.0f && (owner_[pixel] < 0 || z < depth->depth[pixel])) {
        depth->depth[pixel] = z;
        owner_[pixel] = static_cast<int8_t>(i);
      }
    }
  }
}

void RigSimulator::segment(const DepthImage& depth, const SensorConfig& sensor,
                           const std::vector<uint16_t>& person_labels, std::vector<uint8_t>* labels) {
  const int width = depth.width, height = depth.height;
  const bool several = person_labels.size() > 1;
  // Each pixel's class: 0 where the sensor measures no body, else 1 + the nearest person (of
  // those present). Then ragged edges: a pixel whose 4-neighbours' class differs from its own
  // takes, with edge_flip_probability, the class of the first such neighbour (one person: the
  // body's edge pixels flip in or out).
  scratch_mask_.assign(static_cast<size_t>(width) * height, 0);
  for (size_t i = 0; i < scratch_mask_.size(); ++i) {
    if (!inRange(depth.depth[i], sensor)) continue;
    scratch_mask_[i] = several ? static_cast<uint8_t>(owner_[i] + 1) : 1;
  }
  labels->assign(scratch_mask_.size(), 0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      const uint8_t own = scratch_mask_[i];
      int neighbour = -1;
      if (x > 0 && scratch_mask_[i - 1] != own) {
        neighbour = scratch_mask_[i - 1];
      } else if (x + 1 < width && scratch_mask_[i + 1] != own) {
        neighbour = scratch_mask_[i + 1];
      } else if (y > 0 && scratch_mask_[i - width] != own) {
        neighbour = scratch_mask_[i - width];
      } else if (y + 1 < height && scratch_mask_[i + width] != own) {
        neighbour = scratch_mask_[i + width];
      }
      uint8_t value = own;
      if (neighbour >= 0 && unit(random_) < edge_flip_probability_) value = static_cast<uint8_t>(neighbour);
      (*labels)[i] = value == 0 ? 0 : static_cast<uint8_t>(std::min<uint16_t>(person_labels[value - 1], 255));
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
  if (earliest > duration_ + kTimeTolerance) return false;
  ++next_index_[sensor];

  const SensorConfig& config = rig_.sensors[sensor];
  const core::PinholeCamera& camera = cameras_[sensor];
  const std::vector<PersonTruth> present = truthAt(earliest);
  DepthImage& depth = options_.depth_images ? capture->depth : scratch_depth_;
  render(present, camera, &depth);

  // How much of each person the others hide: their pixels in front of everyone, of theirs alone.
  std::vector<PersonView> views;
  for (size_t i = 0; i < present.size(); ++i) {
    PersonView view;
    view.person = present[i].person;
    view.truth = present[i].skeleton;
    view.present_from_start = people_[view.person].start() <= 0.0;
    if (present.size() > 1) {
      int alone = 0, visible = 0;
      const std::vector<float>& own = person_depth_[i].depth;
      for (size_t pixel = 0; pixel < own.size(); ++pixel) {
        if (!inRange(own[pixel], config)) continue;
        ++alone;
        visible += owner_[pixel] == static_cast<int>(i) && inRange(depth.depth[pixel], config);
      }
      view.visible_pixels = visible;
      // Nothing of them in the image: nothing of them hidden either.
      view.visible_fraction = alone > 0 ? static_cast<double>(visible) / alone : 1.0;
    }
    views.push_back(view);
  }

  capture->sensor = sensor;
  capture->capture_time = earliest;
  capture->stamp = trackers_[sensor].stamp(earliest);
  NiteFrame frame = trackers_[sensor].observe(earliest, views, depth);
  capture->users = std::move(frame.users);
  capture->person_labels.assign(people_.size(), 0);
  capture->person_visible_fraction.assign(people_.size(), 0.0);
  for (size_t i = 0; i < present.size(); ++i) {
    capture->person_labels[present[i].person] = frame.labels[i];
    capture->person_visible_fraction[present[i].person] = views[i].visible_fraction;
  }
  capture->width = depth.width;
  capture->height = depth.height;
  segment(depth, config, frame.labels, &capture->user_map);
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

core::SensorInput toSensorInput(const SensorCapture& capture, const SensorConfig& sensor, size_t user) {
  core::SensorInput input;
  input.camera = sensor.camera();
  input.name = sensor.name;  // the engine names the sensor in its messages
  input.has_skeleton = user < capture.users.size();
  if (!sensor.masks) {
    // Skeletons alone, as the fusion nodelet takes them: the pose without intrinsics.
    input.camera = core::PinholeCamera(core::CameraIntrinsics(), input.camera.worldToCamera());
  }
  if (input.has_skeleton) {
    const NiteOutput& nite = capture.users[user];
    input.skeleton = core::transformed(nite.skeleton, input.camera.worldToCamera().inverse());
    if (!sensor.masks) return input;
    input.mask = core::maskOfLabel(capture.user_map.data(), capture.width, capture.height,
                                   capture.width, nite.user_id);
    return input;
  }
  if (!sensor.masks) return input;
  input.mask = core::BinaryMask(capture.width, capture.height);
  for (size_t i = 0; i < capture.user_map.size(); ++i) {
    if (capture.user_map[i] != 0) input.mask.pixels[i] = 1;
  }
  return input;
}

}  // namespace skeleton_fusion::sim
