#include "skeleton_fusion/core/fusion_engine.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace skeleton_fusion::core {

namespace {

const std::vector<FusionMethod> kMethods = {FusionMethod::kKalman0, FusionMethod::kKalman1,
                                            FusionMethod::kViterbiOnly, FusionMethod::kFull,
                                            FusionMethod::kFullMirror};

bool usesTrellis(FusionMethod method) {
  return method == FusionMethod::kViterbiOnly || method == FusionMethod::kFull ||
         method == FusionMethod::kFullMirror;
}

bool usesKalman1(FusionMethod method) {
  return method == FusionMethod::kKalman1 || method == FusionMethod::kFull ||
         method == FusionMethod::kFullMirror;
}

// The filter is mirrored once the back views' votes against its labelling (one per view and
// frame, less one for each in favour, decaying by kRelabelDecay per frame) exceed this:
// about four frames of one back view against it.
constexpr double kRelabelEvidence = 3.0;
constexpr double kRelabelDecay = 0.8;
// A view is side-on when the torso faces within 60 degrees of square to it.
constexpr double kSideOnCosine = 0.5;

std::string describe(double value) {
  std::ostringstream text;
  text.precision(12);  // a stamp to the millisecond (1797362652.83), not 1.79736e+09
  text << value;
  return text.str();
}

}  // namespace

const std::vector<std::string>& fusionMethodNames() {
  static const std::vector<std::string> names = {"kalman0", "kalman1", "viterbi_only", "full",
                                                 "full_mirror"};
  return names;
}

std::string fusionMethodName(FusionMethod method) {
  return fusionMethodNames()[static_cast<int>(method)];
}

FusionMethod parseFusionMethod(const std::string& name) {
  const std::vector<std::string>& names = fusionMethodNames();
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return kMethods[i];
  }
  std::string accepted;
  for (const std::string& candidate : names) accepted += (accepted.empty() ? "" : ", ") + candidate;
  throw std::invalid_argument("unknown fusion method '" + name + "' (accepted: " + accepted + ")");
}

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
  } else if (!(back_view_angle >= 90.0 && back_view_angle <= 180.0)) {
    error << "back_view_angle " << back_view_angle << " degrees must be in 90..180";
  } else if (!(labelling_cost >= 0.0) || !std::isfinite(labelling_cost)) {
    error << "labelling_cost " << labelling_cost << " must not be negative";
  } else if (!(knee_flexion >= 0.0) || !std::isfinite(knee_flexion)) {
    error << "knee_flexion " << knee_flexion << " m must not be negative";
  }
  for (int joint = 0; joint < kJointCount && error.tellp() == 0; ++joint) {
    if (!(joint_speed_sigmas[joint] > 0.0) || !std::isfinite(joint_speed_sigmas[joint])) {
      error << "sigma of joint " << jointName(joint) << " is " << joint_speed_sigmas[joint]
            << " m/s; it must be positive";
    }
  }
  return error.str();
}

static const FusionParams& validated(const FusionParams& params) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument("FusionEngine: " + error);
  return params;
}

FusionEngine::FusionEngine(const FusionParams& params)
    : params_(validated(params)),
      observation_model_(params.observation),
      dynamic_model_(params.joint_speed_sigmas, params.sigma_scale, params.dynamic_noise_floor),
      kalman0_(0, params.kalman),
      kalman1_(1, params.kalman),
      smoother_(params.window),
      history_(params.window) {}

void FusionEngine::setParams(const FusionParams& params) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument("FusionEngine::setParams: " + error);
  if (params.method != params_.method || params.window != params_.window) {
    throw std::invalid_argument("FusionEngine::setParams: method and window cannot change live");
  }
  params_ = params;
  observation_model_.setParams(params.observation);
  dynamic_model_ = DynamicModel(params.joint_speed_sigmas, params.sigma_scale,
                                params.dynamic_noise_floor);
  kalman0_.setParams(params.kalman);
  kalman1_.setParams(params.kalman);
}

void FusionEngine::reinitialise() {
  kalman0_.reset();
  kalman1_.reset();
  smoother_.reset();
  history_newest_ = -1;
  has_last_output_ = false;
  has_last_skeleton_stamp_ = false;
  relabel_evidence_ = 0.0;
}

void FusionEngine::reset() {
  reinitialise();
  has_last_stamp_ = false;
}

void FusionEngine::sanitise(const std::vector<SensorInput>& inputs,
                            std::vector<std::string>* warnings) {
  sensors_.resize(inputs.size());
  for (size_t k = 0; k < inputs.size(); ++k) {
    const SensorInput& input = inputs[k];
    SensorState& state = sensors_[k];
    const std::string sensor =
        (input.name.empty() ? "sensor " + std::to_string(k) : "sensor " + input.name) + ": ";
    const std::string camera_error = input.camera.intrinsics().validationError();
    state.mask_usable = false;
    if (!camera_error.empty()) {
      if (!input.mask.empty()) {
        warnings->push_back(sensor + "camera " + camera_error + "; its mask is ignored");
        ++stats_.rejected_masks;
      }
    } else if (!input.mask.empty() && (input.mask.width != input.camera.intrinsics().width ||
                                       input.mask.height != input.camera.intrinsics().height)) {
      warnings->push_back(sensor + "mask of " + std::to_string(input.mask.width) + "x" +
                          std::to_string(input.mask.height) + " does not match its camera's " +
                          std::to_string(input.camera.intrinsics().width) + "x" +
                          std::to_string(input.camera.intrinsics().height) +
                          "; the mask is ignored");
      ++stats_.rejected_masks;
    } else {
      state.mask_usable = !input.mask.empty();
    }
    state.has_skeleton = input.has_skeleton;
    if (!state.has_skeleton) continue;
    state.skeleton = input.skeleton;
    Skeleton& skeleton = state.skeleton;
    for (int joint = 0; joint < kJointCount; ++joint) {
      double& confidence = skeleton.confidences[joint];
      if (!skeleton.positions[joint].allFinite()) {
        if (confidence != 0.0) {
          warnings->push_back(sensor + "joint " + jointName(joint) +
                              " is not finite; that joint is ignored");
          ++stats_.invalid_joints;
        }
        confidence = 0.0;
        skeleton.positions[joint].setZero();
      } else if (!(confidence >= 0.0 && confidence <= 1.0)) {
        warnings->push_back(sensor + "confidence " + describe(confidence) + " of joint " +
                            jointName(joint) + " is outside 0..1; clamped");
        ++stats_.clamped_confidences;
        confidence = std::isnan(confidence) ? 0.0 : std::min(1.0, std::max(0.0, confidence));
      }
    }
    if (camera_error.empty() && skeleton.isValid(kTorso) &&
        input.camera.toCamera(skeleton.positions[kTorso]).z() <= 0.0) {
      warnings->push_back(sensor + "skeleton's torso is behind its own camera (depth " +
                          describe(input.camera.toCamera(skeleton.positions[kTorso]).z()) +
                          " m); the skeleton is ignored");
      ++stats_.rejected_skeletons;
      state.has_skeleton = false;
    }
    if (skeleton.validJointCount() == 0) state.has_skeleton = false;
  }
}

void FusionEngine::prepareViews(const std::vector<SensorInput>& inputs) {
  // The views keep their memory from frame to frame: no allocation once warm.
  if (views_.size() < inputs.size()) views_.resize(inputs.size());
  view_count_ = 0;
  for (size_t k = 0; k < inputs.size(); ++k) {
    if (!sensors_[k].mask_usable) continue;
    const BinaryMask& mask = inputs[k].mask;
    const int factor = std::max(1, mask.width / params_.render_width);
    SensorView& view = views_[view_count_++];
    if (factor == 1) {
      view.mask_counts.assign(mask);
    } else {
      downsampleMaskInto(mask, factor, &shrunk_mask_);
      view.mask_counts.assign(shrunk_mask_);
    }
    view.camera = inputs[k].camera.scaledTo(view.mask_counts.width(), view.mask_counts.height());
  }
}

FusionOutput FusionEngine::process(double stamp, const std::vector<SensorInput>& inputs) {
  FusionOutput output;
  if (!std::isfinite(stamp)) {
    output.warnings.push_back("stamp " + describe(stamp) + " is not finite; frame dropped");
    ++stats_.dropped_stale;
    return output;
  }
  double dt = 0.0;
  if (has_last_stamp_) {
    if (stamp <= last_stamp_) {
      if (last_stamp_ - stamp > params_.max_jump_back) {
        output.warnings.push_back("stamp " + describe(stamp) + " s jumped back from " +
                                  describe(last_stamp_) + " s; state reset");
        ++stats_.resets;
        reset();
      } else {
        output.warnings.push_back("stamp " + describe(stamp) + " s is not after the last one (" +
                                  describe(last_stamp_) + " s); frame dropped");
        ++stats_.dropped_stale;
        return output;
      }
    } else if (stamp - last_stamp_ > params_.max_gap) {
      output.warnings.push_back("gap of " + describe(stamp - last_stamp_) +
                                " s since the last frame; filters re-initialised");
      ++stats_.reinitialisations;
      reinitialise();
    } else {
      dt = stamp - last_stamp_;
    }
  }
  has_last_stamp_ = true;
  last_stamp_ = stamp;
  ++stats_.frames;

  sanitise(inputs, &output.warnings);
  bool any_skeleton = false;
  for (const SensorState& sensor : sensors_) any_skeleton = any_skeleton || sensor.has_skeleton;
  if (any_skeleton) {
    has_last_skeleton_stamp_ = true;
    last_skeleton_stamp_ = stamp;
  } else if (!has_last_skeleton_stamp_ || stamp - last_skeleton_stamp_ > params_.max_coast) {
    if (has_last_skeleton_stamp_) {
      ++stats_.coasting_stops;
      reinitialise();  // clears has_last_skeleton_stamp_: counted once per loss
    }
    return output;  // nobody has seen the person for a while: no estimate
  }

  // Joints a sensor did not give are filled from the previous estimate, else from the others.
  Skeleton fallback = last_output_;
  if (!has_last_output_) {
    fallback = Skeleton();
    std::array<int, kJointCount> counts{};
    for (const SensorState& sensor : sensors_) {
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
  }
  // Sensor skeletons whose labelling is known to be true (see FusionParams::back_view_angle
  // and knee_flexion): back views NiTE kept unmirrored, and skeletons whose knees are clearly
  // bent (forward, as knees bend, or else the skeleton is mirrored).
  labelling_references_.clear();
  if (params_.method == FusionMethod::kFullMirror) {
    const double cos_limit = std::cos(params_.back_view_angle * M_PI / 180.0);
    for (size_t k = 0; k < sensors_.size(); ++k) {
      const SensorState& sensor = sensors_[k];
      if (!sensor.has_skeleton || !sensor.skeleton.isValid(kTorso)) continue;
      Eigen::Vector3d to_sensor = inputs[k].camera.position() - sensor.skeleton.positions[kTorso];
      to_sensor.z() = 0.0;
      const Eigen::Vector3d facing = facingDirection(sensor.skeleton);
      if (params_.back_view_angle < 180.0 && to_sensor.norm() > 1e-6 && facing.norm() > 0.5 &&
          facing.dot(to_sensor.normalized()) < cos_limit) {
        labelling_references_.push_back(sensor.skeleton);
        ++stats_.back_views;
        continue;
      }
      // Seen side-on, the depth of the shoulders and hips decides the facing, and NiTE's depth
      // noise can turn it round: the knees are judged in views from the front or the back.
      const bool side_on = to_sensor.norm() > 1e-6 &&
                           std::abs(facing.dot(to_sensor.normalized())) < kSideOnCosine;
      if (params_.knee_flexion > 0.0 && facing.norm() > 0.5 && !side_on) {
        const double flexion = kneeFlexion(sensor.skeleton);
        if (std::abs(flexion) > params_.knee_flexion) {
          labelling_references_.push_back(flexion > 0.0 ? sensor.skeleton : mirrored(sensor.skeleton));
          ++stats_.bent_knee_views;
        }
      }
    }
  }

  measurements_.clear();
  for (size_t k = 0; k < sensors_.size(); ++k) {
    SensorState& sensor = sensors_[k];
    if (!sensor.has_skeleton) continue;
    measurements_.push_back(sensor.skeleton);
    sensor.noise =
        sensorJointNoise(sensor.skeleton, inputs[k].camera, params_.sensor_jitter_at_2m);
    sensor.skeleton = completedSkeleton(sensor.skeleton, fallback);
  }

  // A filter starts from a majority of the frame's sensors, not from whichever came first: its
  // first estimate sets the left/right labelling that full_mirror then keeps, and a lone
  // sensor seeing the person's back would start it swapped for good.
  const bool majority_present =
      !measurements_.empty() && 2 * measurements_.size() >= inputs.size();
  auto started = [](const SkeletonKalmanFilter& filter) {
    return filter.estimate().validJointCount() > 0;
  };
  if (params_.method == FusionMethod::kKalman0) {
    if (started(kalman0_) || majority_present) kalman0_.step(dt, measurements_);
    stats_.gate.accepted = kalman0_.gateCounts().accepted;
    stats_.gate.rejected = kalman0_.gateCounts().rejected;
  } else if (usesKalman1(params_.method) &&
             (started(kalman1_) || majority_present || !labelling_references_.empty())) {
    if (params_.method == FusionMethod::kFullMirror) {
      // With mirrored hypotheses the filter, too, takes each sensor skeleton in the left/right
      // labelling of its own prediction, so that a swapped sensor does not drag it across; it
      // starts in the labelling of a back view when there is one. Back views that keep
      // contradicting its labelling mirror it.
      Skeleton reference;
      if (started(kalman1_)) {
        reference = kalman1_.predictAhead(dt);
        double vote = 0.0;
        for (const Skeleton& known : labelling_references_) {
          vote += labelledLike(known, reference) ? -1.0 : 1.0;
        }
        relabel_evidence_ = std::max(0.0, kRelabelDecay * relabel_evidence_ + vote);
        if (relabel_evidence_ > kRelabelEvidence) {
          kalman1_.mirror();
          reference = mirrored(reference);
          relabel_evidence_ = 0.0;
          ++stats_.relabellings;
        }
      } else if (!labelling_references_.empty()) {
        reference = labelling_references_.front();
      }
      if (reference.validJointCount() > 0) {
        for (Skeleton& measurement : measurements_) measurement = orientedLike(measurement, reference);
      }
    }
    kalman1_.step(dt, measurements_);
    stats_.gate.accepted = kalman1_.gateCounts().accepted;
    stats_.gate.rejected = kalman1_.gateCounts().rejected;
  }

  if (!usesTrellis(params_.method)) {
    const SkeletonKalmanFilter& filter =
        params_.method == FusionMethod::kKalman0 ? kalman0_ : kalman1_;
    output.skeleton = filter.estimate();
    output.valid = output.skeleton.validJointCount() > 0;
    output.winner_kind = HypothesisKind::kKalman;
    if (output.valid) ++stats_.wins[static_cast<int>(HypothesisKind::kKalman)];
  } else {
    output = fuseWithTrellis(stamp, inputs, std::move(output));
  }
  if (output.valid) {
    last_output_ = output.skeleton;
    has_last_output_ = true;
  }
  return output;
}

FusionOutput FusionEngine::fuseWithTrellis(double stamp, const std::vector<SensorInput>& inputs,
                                           FusionOutput output) {
  prepareViews(inputs);

  sensor_skeletons_.clear();
  for (const SensorState& sensor : sensors_) {
    sensor_skeletons_.push_back(
        SensorSkeleton{sensor.has_skeleton ? &sensor.skeleton : nullptr, sensor.noise});
  }
  HypothesisOptions options;
  options.mirrored_sensors = params_.method == FusionMethod::kFullMirror;
  options.kalman = params_.method != FusionMethod::kViterbiOnly;
  const Skeleton& kalman_skeleton = params_.kalman_source == KalmanHypothesisSource::kUpdated
                                        ? kalman1_.estimate()
                                        : kalman1_.prediction();

  // The filter's output is smooth: its noise is the floor (its covariance reflects the
  // paper's large R, not the jitter of its estimate).
  const JointNoise kalman_noise{};
  buildHypotheses(sensor_skeletons_, options.kalman ? &kalman_skeleton : nullptr, kalman_noise,
                  options, &candidates_);
  if (candidates_.empty()) return output;  // nothing to choose from: no estimate
  // The slot after the newest holds the oldest frame of the window, which this one replaces.
  const int slot = (history_newest_ + 1) % params_.window;
  TrellisFrame& frame = history_[slot];
  frame.hypotheses.swap(candidates_);
  frame.stamp = stamp;

  // The body model is left/right symmetric, so a mirrored skeleton covers exactly the pixels
  // of its original: its observation cost is the original's, and the masks alone can never
  // tell a swap (only the dynamic model can).
  observation_costs_.resize(frame.hypotheses.size());
  sensor_costs_.assign(sensors_.size(), 0.0);
  for (size_t l = 0; l < frame.hypotheses.size(); ++l) {
    const Hypothesis& hypothesis = frame.hypotheses[l];
    if (hypothesis.kind == HypothesisKind::kMirroredSensor) {
      observation_costs_[l] = sensor_costs_[hypothesis.sensor];
      continue;
    }
    observation_costs_[l] =
        observation_model_.cost(hypothesis.skeleton, views_.data(), view_count_, &silhouette_);
    if (hypothesis.kind == HypothesisKind::kSensor) {
      sensor_costs_[hypothesis.sensor] = observation_costs_[l];
    }
  }
  // A hypothesis labelled against a skeleton of known labelling pays.
  if (params_.labelling_cost > 0.0) {
    for (size_t l = 0; l < frame.hypotheses.size(); ++l) {
      for (const Skeleton& known : labelling_references_) {
        if (!labelledLike(frame.hypotheses[l].skeleton, known)) {
          observation_costs_[l] += params_.labelling_cost;
        }
      }
    }
  }
  const TrellisFrame* previous =
      smoother_.storedFrames() > 0 ? &history_[history_newest_] : nullptr;
  const double dt = previous != nullptr ? stamp - previous->stamp : 0.0;
  smoother_.addFrame(observation_costs_, [&](int from, int to) {
    const Hypothesis& a = previous->hypotheses[from];
    const Hypothesis& b = frame.hypotheses[to];
    return dynamic_model_.cost(a.skeleton, a.noise, b.skeleton, b.noise, dt);
  });
  history_newest_ = slot;

  const Hypothesis& winner = frame.hypotheses[smoother_.bestCurrent()];
  output.valid = true;
  output.skeleton = winner.skeleton;
  output.winner_kind = winner.kind;
  output.winner_sensor = winner.sensor;
  ++stats_.wins[static_cast<int>(winner.kind)];

  const int smoothed_index = smoother_.bestAtLag(params_.lag);
  if (smoothed_index >= 0) {
    const TrellisFrame& lagged =
        history_[(history_newest_ - params_.lag + params_.window) % params_.window];
    output.smoothed_valid = true;
    output.smoothed = lagged.hypotheses[smoothed_index].skeleton;
    output.smoothed_stamp = lagged.stamp;
  }
  return output;
}

}  // namespace skeleton_fusion::core
