#include "skeleton_fusion/core/fusion_engine.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "skeleton_fusion/core/number_text.h"

namespace skeleton_fusion::core {

namespace {

// Stamps to the millisecond.
std::string describe(double value) { return numberText(value, 12); }

}  // namespace

std::string FusionParams::validationError() const {
  std::ostringstream error;
  if (window < 1) {
    error << "window " << window << " must be at least 1 frame";
  } else if (lag < 0 || lag >= window) {
    error << "lag " << lag << " must be in 0.." << window - 1 << " (below window " << window << ")";
  } else if (!(observation.sigma > 0.0)) {
    error << "observation sigma " << observation.sigma << " must be positive";
  } else if (!(observation.mu >= 0.0 && observation.mu <= 1.0)) {
    error << "observation mu " << observation.mu << " (an expected normalised XOR) must be in 0..1";
  } else if (!(sigma_scale > 0.0)) {
    error << "sigma_scale " << sigma_scale << " must be positive";
  } else if (!(sensor_jitter_at_2m >= 0.0)) {
    error << "sensor_jitter_at_2m " << sensor_jitter_at_2m << " m must not be negative";
  } else if (!(dynamic_noise_floor >= 0.0)) {
    error << "dynamic_noise_floor " << dynamic_noise_floor << " m must not be negative";
  } else if (!(kalman.gate > 0.0)) {
    error << "gate " << kalman.gate << " must be positive";
  } else if (!(kalman.measurement_noise > 0.0) || !(kalman.position_process_noise >= 0.0) ||
             !(kalman.velocity_process_noise >= 0.0) || !(kalman.reference_step > 0.0)) {
    error << "Kalman noises (measurement " << kalman.measurement_noise << ", position "
          << kalman.position_process_noise << ", velocity " << kalman.velocity_process_noise
          << ", step " << kalman.reference_step << ") must be positive";
  } else if (!(kalman.velocity_decay >= 0.0 && kalman.velocity_decay <= 1.0)) {
    error << "velocity_decay " << kalman.velocity_decay << " must be in 0..1";
  } else if (render_width < 8) {
    error << "render_width " << render_width << " must be at least 8 pixels";
  } else if (!(max_gap > 0.0) || !(max_jump_back > 0.0)) {
    error << "max_gap " << max_gap << " and max_jump_back " << max_jump_back
          << " must be positive";
  } else if (!(max_coast >= 0.0) || !std::isfinite(max_coast)) {
    error << "max_coast " << max_coast << " s must not be negative";
  } else if (!(labelling.back_view_angle >= 90.0 && labelling.back_view_angle <= 180.0)) {
    error << "back_view_angle " << labelling.back_view_angle << " degrees must be in 90..180";
  } else if (!(labelling.labelling_cost >= 0.0) || !std::isfinite(labelling.labelling_cost)) {
    error << "labelling_cost " << labelling.labelling_cost << " must not be negative";
  } else if (!(labelling.knee_flexion >= 0.0) || !std::isfinite(labelling.knee_flexion)) {
    error << "knee_flexion " << labelling.knee_flexion << " m must not be negative";
  } else if (!(labelling.trunk_lean >= 0.0) || !std::isfinite(labelling.trunk_lean)) {
    error << "trunk_lean " << labelling.trunk_lean << " m must not be negative";
  } else if (!(labelling.side_on_angle >= 0.0 && labelling.side_on_angle <= 90.0)) {
    error << "side_on_angle " << labelling.side_on_angle << " degrees must be in 0..90";
  } else if (!(labelling.relabel_votes >= 0.0) || !std::isfinite(labelling.relabel_votes)) {
    error << "relabel_votes " << labelling.relabel_votes << " must not be negative";
  } else if (!(labelling.relabel_decay >= 0.0 && labelling.relabel_decay <= 1.0)) {
    error << "relabel_decay " << labelling.relabel_decay << " must be in 0..1";
  } else if (!(tracking.association_gate > 0.0 && tracking.association_gate <= 5.0)) {
    error << "tracking/association_gate " << tracking.association_gate << " m must be in (0, 5]";
  } else if (tracking.min_sensors_to_start < 0 || tracking.min_sensors_to_start > 64) {
    error << "tracking/min_sensors_to_start " << tracking.min_sensors_to_start
          << " must be in 0..64 (0: a majority of the sensors that see the place)";
  } else if (tracking.start_frames < 1 || tracking.start_frames > 1000) {
    error << "tracking/start_frames " << tracking.start_frames << " must be in 1..1000";
  } else if (!(tracking.track_max_coast >= 0.0 && tracking.track_max_coast <= 3600.0)) {
    error << "tracking/track_max_coast " << tracking.track_max_coast << " s must be in 0..3600";
  } else if (tracking.max_tracks < 1 || tracking.max_tracks > 64) {
    error << "tracking/max_tracks " << tracking.max_tracks << " must be in 1..64";
  }
  for (int joint = 0; joint < kJointCount && error.tellp() == 0; ++joint) {
    if (!(joint_speed_sigmas[joint] > 0.0) || !std::isfinite(joint_speed_sigmas[joint])) {
      error << "sigma of joint " << jointName(joint) << " is " << joint_speed_sigmas[joint]
            << " m/s; it must be positive";
    }
  }
  return error.str();
}

void addStats(const FusionStats& from, FusionStats* to) {
  to->frames += from.frames;
  to->dropped_stale += from.dropped_stale;
  to->resets += from.resets;
  to->reinitialisations += from.reinitialisations;
  to->coasting_stops += from.coasting_stops;
  to->input.invalid_joints += from.input.invalid_joints;
  to->input.clamped_confidences += from.input.clamped_confidences;
  to->input.rejected_masks += from.input.rejected_masks;
  to->input.rejected_skeletons += from.input.rejected_skeletons;
  to->input.empty_masks += from.input.empty_masks;
  to->labelling.back_views += from.labelling.back_views;
  to->labelling.bent_knee_views += from.labelling.bent_knee_views;
  to->labelling.relabellings += from.labelling.relabellings;
  to->gate.accepted += from.gate.accepted;
  to->gate.rejected += from.gate.rejected;
  for (size_t kind = 0; kind < from.wins.size(); ++kind) to->wins[kind] += from.wins[kind];
}

static const FusionParams& validated(const FusionParams& params) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument("FusionEngine: " + error);
  return params;
}

static DynamicModel dynamicModelOf(const FusionParams& params) {
  return DynamicModel(params.joint_speed_sigmas, params.sigma_scale, params.dynamic_noise_floor);
}

FusionEngine::FusionEngine(const FusionParams& params)
    : params_(validated(params)),
      spec_(methodSpec(params.method)),
      cues_(params.labelling),
      filter_(std::max(0, spec_.filter_order), params.kalman),
      scorer_(params.observation, dynamicModelOf(params), spec_.hypothesis_noise,
              params.render_width),
      smoother_(params.window, spec_.viterbi) {}

void FusionEngine::setParams(const FusionParams& params) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument("FusionEngine::setParams: " + error);
  if (params.method != params_.method || params.window != params_.window) {
    throw std::invalid_argument("FusionEngine::setParams: method and window cannot change live");
  }
  params_ = params;
  cues_.setParams(params.labelling);
  filter_.setParams(params.kalman);
  scorer_.setParams(params.observation, dynamicModelOf(params), params.render_width);
}

void FusionEngine::reinitialise() {
  filter_.reset();
  smoother_.reset();
  cues_.reset();
  has_last_output_ = false;
  has_last_skeleton_stamp_ = false;
}

void FusionEngine::reset() {
  reinitialise();
  has_last_stamp_ = false;
}

bool FusionEngine::admitStamp(double stamp, double* dt, FusionOutput* output) {
  *dt = 0.0;
  if (!std::isfinite(stamp)) {
    output->warnings.push_back("stamp " + describe(stamp) + " is not finite; frame dropped");
    ++stats_.dropped_stale;
    return false;
  }
  if (has_last_stamp_) {
    if (stamp <= last_stamp_) {
      if (last_stamp_ - stamp <= params_.max_jump_back) {
        output->warnings.push_back("stamp " + describe(stamp) + " s is not after the last one (" +
                                   describe(last_stamp_) + " s); frame dropped");
        ++stats_.dropped_stale;
        return false;
      }
      output->warnings.push_back("stamp " + describe(stamp) + " s jumped back from " +
                                 describe(last_stamp_) + " s; state reset");
      ++stats_.resets;
      reset();
    } else if (stamp - last_stamp_ > params_.max_gap) {
      output->warnings.push_back("gap of " + describe(stamp - last_stamp_) +
                                 " s since the last frame; filters re-initialised");
      ++stats_.reinitialisations;
      reinitialise();
    } else {
      *dt = stamp - last_stamp_;
    }
  }
  has_last_stamp_ = true;
  last_stamp_ = stamp;
  return true;
}

Skeleton FusionEngine::fallbackSkeleton() const {
  if (has_last_output_) return last_output_;
  Skeleton fallback;
  std::array<int, kJointCount> counts{};
  for (const CleanSensor& sensor : sensors_) {
    if (!sensor.has_skeleton) continue;
    for (int joint = 0; joint < kJointCount; ++joint) {
      if (!sensor.skeleton.isValid(joint)) continue;
      fallback.positions[joint] += sensor.skeleton.positions[joint];
      ++counts[joint];
    }
  }
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (counts[joint] == 0) continue;
    fallback.positions[joint] /= counts[joint];
    fallback.confidences[joint] = kFilledJointConfidence;
  }
  return fallback;
}

FusionOutput FusionEngine::process(double stamp, const std::vector<SensorInput>& inputs) {
  FusionOutput output;
  double dt = 0.0;
  if (!admitStamp(stamp, &dt, &output)) return output;
  ++stats_.frames;

  cleaner_.clean(inputs, &sensors_, &output.warnings);
  stats_.input = cleaner_.counts();
  const bool any_skeleton = std::any_of(sensors_.begin(), sensors_.end(),
                                        [](const CleanSensor& sensor) { return sensor.has_skeleton; });
  if (any_skeleton) {
    has_last_skeleton_stamp_ = true;
    last_skeleton_stamp_ = stamp;
  } else if (!has_last_skeleton_stamp_ ||
             (spec_.coasting_limit && stamp - last_skeleton_stamp_ > params_.max_coast)) {
    if (has_last_skeleton_stamp_) {
      ++stats_.coasting_stops;
      reinitialise();  // clears has_last_skeleton_stamp_: counted once per loss
    }
    return output;  // nobody has seen the person for a while: no estimate
  }

  // The filter's prediction (with labelling cues only) is the labelling the cues judge and the
  // filter keeps.
  const bool filter_started = filter_.estimate().validJointCount() > 0;
  Skeleton prediction;
  if (spec_.labelling_cues) {
    skeleton_pointers_.clear();
    sensor_positions_.clear();
    for (size_t k = 0; k < sensors_.size(); ++k) {
      skeleton_pointers_.push_back(sensors_[k].has_skeleton ? &sensors_[k].skeleton : nullptr);
      sensor_positions_.push_back(inputs[k].camera.position());
    }
    if (filter_started) prediction = filter_.predictAhead(dt);
    cues_.findReferences(skeleton_pointers_, sensor_positions_,
                         filter_started ? &prediction : nullptr);
  }

  // The filter takes the sensor skeletons as they are; the hypotheses are completed.
  const Skeleton fallback = fallbackSkeleton();
  measurements_.clear();
  measurement_noise_.clear();
  sensor_noise_.resize(sensors_.size());
  for (size_t k = 0; k < sensors_.size(); ++k) {
    CleanSensor& sensor = sensors_[k];
    if (!sensor.has_skeleton) continue;
    measurements_.push_back(sensor.skeleton);
    if (spec_.weighted_measurements) {
      measurement_noise_.push_back(measurementNoise(sensor.skeleton, inputs[k].camera,
                                                    params_.kalman.measurement_noise,
                                                    params_.measurement_depth_exponent,
                                                    params_.inferred_noise_scale));
    }
    sensor_noise_[k] =
        sensorJointNoise(sensor.skeleton, inputs[k].camera, params_.sensor_jitter_at_2m);
    sensor.skeleton = completedSkeleton(sensor.skeleton, fallback);
  }
  if (spec_.filter_order >= 0) stepFilter(dt, inputs.size(), filter_started, prediction);
  stats_.labelling = cues_.counts();

  if (spec_.trellis) {
    fuseWithTrellis(stamp, inputs, &output);
  } else {
    output.skeleton = filter_.estimate();
    output.valid = output.skeleton.validJointCount() > 0;
    output.winner_kind = HypothesisKind::kKalman;
    if (output.valid) ++stats_.wins[static_cast<int>(HypothesisKind::kKalman)];
  }
  if (output.valid) {
    last_output_ = output.skeleton;
    has_last_output_ = true;
  }
  return output;
}

void FusionEngine::stepFilter(double dt, size_t sensor_count, bool started,
                              const Skeleton& prediction) {
  // A filter starts from a majority of the frame's sensors, not from whichever came first: its
  // first estimate sets the left/right labelling that full_mirror then keeps, and a lone
  // sensor seeing the person's back would start it swapped for good.
  const bool majority_present =
      !measurements_.empty() && 2 * measurements_.size() >= sensor_count;
  const bool has_references = spec_.labelling_cues && !cues_.references().empty();
  if (!started && spec_.majority_start && !majority_present && !has_references) return;
  if (!started && measurements_.empty()) return;

  if (spec_.labelling_cues) {
    // The filter takes each sensor skeleton in the left/right labelling of its own prediction,
    // so that a swapped sensor does not drag it across; it starts in the labelling of a
    // reference when there is one. References that keep contradicting its labelling mirror it.
    Skeleton reference;
    if (started) {
      reference = prediction;
      if (cues_.contradicts(reference)) {
        filter_.mirror();
        reference = mirrored(reference);
      }
    } else if (has_references) {
      reference = cues_.references().front();
    }
    if (reference.validJointCount() > 0) {
      for (size_t m = 0; m < measurements_.size(); ++m) {
        if (labelledLike(measurements_[m], reference)) continue;
        measurements_[m] = mirrored(measurements_[m]);
        if (spec_.weighted_measurements) measurement_noise_[m] = mirroredNoise(measurement_noise_[m]);
      }
    }
  }
  filter_.step(dt, measurements_, spec_.weighted_measurements ? &measurement_noise_ : nullptr);
  stats_.gate = filter_.gateCounts();
}

void FusionEngine::fuseWithTrellis(double stamp, const std::vector<SensorInput>& inputs,
                                   FusionOutput* output) {
  sensor_skeletons_.clear();
  for (size_t k = 0; k < sensors_.size(); ++k) {
    sensor_skeletons_.push_back(SensorSkeleton{
        sensors_[k].has_skeleton ? &sensors_[k].skeleton : nullptr, sensor_noise_[k]});
  }
  HypothesisOptions options;
  options.sensors = spec_.sensor_hypotheses;
  options.mirrored_sensors = spec_.mirrored_hypotheses;
  options.kalman = spec_.kalman_hypothesis && spec_.filter_order >= 0;
  const Skeleton& kalman_skeleton = params_.kalman_source == KalmanHypothesisSource::kUpdated
                                        ? filter_.estimate()
                                        : filter_.prediction();
  // The filter's output is smooth: its noise is the floor (its covariance reflects the
  // paper's large R, not the jitter of its estimate).
  const JointNoise kalman_noise{};
  buildHypotheses(sensor_skeletons_, options.kalman ? &kalman_skeleton : nullptr, kalman_noise,
                  options, &candidates_);
  if (candidates_.empty()) return;  // nothing to choose from: no estimate

  scorer_.prepareViews(inputs, sensors_);
  scorer_.observationCosts(candidates_, spec_.labelling_cues ? &cues_ : nullptr,
                           &observation_costs_);
  smoother_.addFrame(stamp, &candidates_, observation_costs_,
                     [this](const Hypothesis& previous, const Hypothesis& next, double dt) {
                       return scorer_.transitionCost(previous, next, dt);
                     });

  const Hypothesis& winner = *smoother_.bestStateAtLag(0);
  output->valid = true;
  output->skeleton = winner.skeleton;
  output->winner_kind = winner.kind;
  output->winner_sensor = winner.sensor;
  ++stats_.wins[static_cast<int>(winner.kind)];

  if (const Hypothesis* smoothed = smoother_.bestStateAtLag(params_.lag)) {
    output->smoothed_valid = true;
    output->smoothed = smoothed->skeleton;
    output->smoothed_stamp = smoother_.stampAtLag(params_.lag);
  }
}

}  // namespace skeleton_fusion::core
