#include "skeleton_fusion/core/fusion_param_keys.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace skeleton_fusion::core {

const std::vector<FusionNumberKey>& fusionNumberKeys() {
  using P = FusionParams;
  // The ranges only keep a value representable (an int that fits, a finite double); what makes
  // a value usable is FusionParams::validationError(), checked on the whole.
  constexpr double kBig = 1e9;
  static const std::vector<FusionNumberKey> keys = {
      {"window", true, 1, 1000, [](P* p, double v) { p->window = static_cast<int>(v); }},
      {"lag", true, 0, 1000, [](P* p, double v) { p->lag = static_cast<int>(v); }},
      {"mu", false, -kBig, kBig, [](P* p, double v) { p->observation.mu = v; }},
      {"sigma", false, -kBig, kBig, [](P* p, double v) { p->observation.sigma = v; }},
      {"sigma_scale", false, -kBig, kBig, [](P* p, double v) { p->sigma_scale = v; }},
      {"dynamic_noise_floor", false, -kBig, kBig, [](P* p, double v) { p->dynamic_noise_floor = v; }},
      {"sensor_jitter_at_2m", false, -kBig, kBig, [](P* p, double v) { p->sensor_jitter_at_2m = v; }},
      {"render_width", true, 1, 100000, [](P* p, double v) { p->render_width = static_cast<int>(v); }},
      {"max_gap", false, -kBig, kBig, [](P* p, double v) { p->max_gap = v; }},
      {"max_jump_back", false, -kBig, kBig, [](P* p, double v) { p->max_jump_back = v; }},
      {"max_coast", false, -kBig, kBig, [](P* p, double v) { p->max_coast = v; }},
      {"measurement_depth_exponent", false, -kBig, kBig,
       [](P* p, double v) { p->measurement_depth_exponent = v; }},
      {"inferred_noise_scale", false, -kBig, kBig, [](P* p, double v) { p->inferred_noise_scale = v; }},
      {"back_view_angle", false, -kBig, kBig, [](P* p, double v) { p->labelling.back_view_angle = v; }},
      {"labelling_cost", false, -kBig, kBig, [](P* p, double v) { p->labelling.labelling_cost = v; }},
      {"knee_flexion", false, -kBig, kBig, [](P* p, double v) { p->labelling.knee_flexion = v; }},
      {"side_on_angle", false, -kBig, kBig, [](P* p, double v) { p->labelling.side_on_angle = v; }},
      {"relabel_votes", false, -kBig, kBig, [](P* p, double v) { p->labelling.relabel_votes = v; }},
      {"knees_of_consensus", false, -kBig, kBig, [](P* p, double v) { p->labelling.knees_of_consensus = v; }},
      {"relabel_decay", false, -kBig, kBig, [](P* p, double v) { p->labelling.relabel_decay = v; }},
      {"kalman/reference_step", false, -kBig, kBig, [](P* p, double v) { p->kalman.reference_step = v; }},
      {"kalman/position_process_noise", false, -kBig, kBig,
       [](P* p, double v) { p->kalman.position_process_noise = v; }},
      {"kalman/velocity_process_noise", false, -kBig, kBig,
       [](P* p, double v) { p->kalman.velocity_process_noise = v; }},
      {"kalman/measurement_noise", false, -kBig, kBig,
       [](P* p, double v) { p->kalman.measurement_noise = v; }},
      {"kalman/velocity_decay", false, -kBig, kBig, [](P* p, double v) { p->kalman.velocity_decay = v; }},
      {"kalman/gate", false, -kBig, kBig, [](P* p, double v) { p->kalman.gate = v; }},
      {"tracking/association_gate", false, -kBig, kBig,
       [](P* p, double v) { p->tracking.association_gate = v; }},
      {"tracking/min_sensors_to_start", true, 0, 1000,
       [](P* p, double v) { p->tracking.min_sensors_to_start = static_cast<int>(v); }},
      {"tracking/start_frames", true, 0, 100000,
       [](P* p, double v) { p->tracking.start_frames = static_cast<int>(v); }},
      {"tracking/track_max_coast", false, -kBig, kBig,
       [](P* p, double v) { p->tracking.track_max_coast = v; }},
      {"tracking/max_tracks", true, 0, 1000,
       [](P* p, double v) { p->tracking.max_tracks = static_cast<int>(v); }},
  };
  return keys;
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
  } else if (value < key.min || value > key.max) {
    problem << key.key << " is " << value << "; it must lie within " << key.min << ".." << key.max;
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
