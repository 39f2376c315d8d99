#include "skeleton_fusion/core/fusion_param_keys.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace skeleton_fusion::core {

const std::vector<FusionNumberKey>& fusionNumberKeys() {
  using P = FusionParams;
  // Physical bounds, each far beyond any value that makes sense (the defaults of
  // config/fusion.yaml are well inside), so that a typo (1e12, a sign, a unit) is refused
  // where it is written rather than found later as a fusion that silently does nothing.
  // `true` at the end: the value must be above the minimum.
  static const std::vector<FusionNumberKey> keys = {
      {"window", true, 1, 1000, [](P* p, double v) { p->window = static_cast<int>(v); }},
      {"lag", true, 0, 999, [](P* p, double v) { p->lag = static_cast<int>(v); }},
      {"mu", false, 0, 1, [](P* p, double v) { p->observation.mu = v; }},
      {"sigma", false, 0, 10, [](P* p, double v) { p->observation.sigma = v; }, true},
      {"sigma_scale", false, 0, 100, [](P* p, double v) { p->sigma_scale = v; }, true},
      {"dynamic_noise_floor", false, 0, 1, [](P* p, double v) { p->dynamic_noise_floor = v; }},
      {"sensor_jitter_at_2m", false, 0, 1, [](P* p, double v) { p->sensor_jitter_at_2m = v; }},
      {"render_width", true, 8, 2048, [](P* p, double v) { p->render_width = static_cast<int>(v); }},
      {"max_gap", false, 0, 3600, [](P* p, double v) { p->max_gap = v; }, true},
      {"max_jump_back", false, 0, 86400, [](P* p, double v) { p->max_jump_back = v; }, true},
      {"max_coast", false, 0, 3600, [](P* p, double v) { p->max_coast = v; }},
      {"measurement_depth_exponent", false, 0, 10,
       [](P* p, double v) { p->measurement_depth_exponent = v; }},
      {"inferred_noise_scale", false, 0, 1000, [](P* p, double v) { p->inferred_noise_scale = v; }},
      {"back_view_angle", false, 90, 180, [](P* p, double v) { p->labelling.back_view_angle = v; }},
      {"labelling_cost", false, 0, 1e6, [](P* p, double v) { p->labelling.labelling_cost = v; }},
      {"knee_flexion", false, 0, 1, [](P* p, double v) { p->labelling.knee_flexion = v; }},
      {"trunk_lean", false, 0, 2, [](P* p, double v) { p->labelling.trunk_lean = v; }},
      {"side_on_angle", false, 0, 90, [](P* p, double v) { p->labelling.side_on_angle = v; }},
      {"relabel_votes", false, 0, 1000, [](P* p, double v) { p->labelling.relabel_votes = v; }},
      {"knees_of_consensus", false, 0, 1, [](P* p, double v) { p->labelling.knees_of_consensus = v; }},
      {"relabel_decay", false, 0, 1, [](P* p, double v) { p->labelling.relabel_decay = v; }},
      {"kalman/reference_step", false, 0, 10, [](P* p, double v) { p->kalman.reference_step = v; }, true},
      {"kalman/position_process_noise", false, 0, 10,
       [](P* p, double v) { p->kalman.position_process_noise = v; }},
      {"kalman/velocity_process_noise", false, 0, 100,
       [](P* p, double v) { p->kalman.velocity_process_noise = v; }},
      {"kalman/measurement_noise", false, 0, 10,
       [](P* p, double v) { p->kalman.measurement_noise = v; }, true},
      {"kalman/velocity_decay", false, 0, 1, [](P* p, double v) { p->kalman.velocity_decay = v; }},
      {"kalman/gate", false, 0, 100, [](P* p, double v) { p->kalman.gate = v; }, true},
      {"tracking/association_gate", false, 0, 5,
       [](P* p, double v) { p->tracking.association_gate = v; }, true},
      {"tracking/min_sensors_to_start", true, 0, 64,
       [](P* p, double v) { p->tracking.min_sensors_to_start = static_cast<int>(v); }},
      {"tracking/start_frames", true, 1, 1000,
       [](P* p, double v) { p->tracking.start_frames = static_cast<int>(v); }},
      {"tracking/track_max_coast", false, 0, 3600,
       [](P* p, double v) { p->tracking.track_max_coast = v; }},
      {"tracking/max_tracks", true, 1, 64,
       [](P* p, double v) { p->tracking.max_tracks = static_cast<int>(v); }},
  };
  return keys;
}

const FusionNumberKey& fusionNumberKey(const std::string& name) {
  for (const FusionNumberKey& key : fusionNumberKeys()) {
    if (name == key.key) return key;
  }
  throw std::invalid_argument(name + " is not a numeric fusion parameter");
}

std::string rangeText(const FusionNumberKey& key) {
  std::ostringstream text;
  if (key.integer) {
    text << "an integer in " << key.min << ".." << key.max;
  } else {
    text << key.min << (key.above_min ? " < " : " <= ") << "value <= " << key.max;
  }
  return text.str();
}

const std::vector<std::string>& fusionOtherKeys() {
  static const std::vector<std::string> keys = {"method", "kalman_hypothesis", "joint_speed_sigmas"};
  return keys;
}

void setFusionNumber(const FusionNumberKey& key, double value, FusionParams* params) {
  std::ostringstream problem;
  if (!std::isfinite(value)) {
    problem << key.key << " is " << value << "; it must be a finite number";
  } else if (key.integer && value != std::floor(value)) {
    problem << key.key << " is " << value << "; it must be an integer";
  } else if (value < key.min || value > key.max || (key.above_min && value == key.min)) {
    problem << key.key << " is " << value << "; it must be " << rangeText(key);
  }
  if (!problem.str().empty()) throw std::invalid_argument(problem.str());
  key.set(params, value);
}

void setFusionMethod(const std::string& method, FusionParams* params) {
  params->method = parseFusionMethod(method);
}

void setKalmanHypothesis(const std::string& source, FusionParams* params) {
  if (source != "updated" && source != "predicted") {
    throw std::invalid_argument("kalman_hypothesis is '" + source + "'; expected updated or predicted");
  }
  params->kalman_source = source == "updated" ? KalmanHypothesisSource::kUpdated
                                              : KalmanHypothesisSource::kPredicted;
}

void setJointSpeedSigmas(const std::vector<double>& sigmas, FusionParams* params) {
  if (sigmas.size() != kJointCount) {
    throw std::invalid_argument("joint_speed_sigmas has " + std::to_string(sigmas.size()) +
                                " values; it needs " + std::to_string(kJointCount));
  }
  std::copy(sigmas.begin(), sigmas.end(), params->joint_speed_sigmas.begin());
}

void validateFusionParams(const FusionParams& params) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument(error);
}

}  // namespace skeleton_fusion::core
