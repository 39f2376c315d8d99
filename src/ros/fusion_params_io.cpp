#include "skeleton_fusion/ros/fusion_params_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace skeleton_fusion {

namespace {

struct NumberKey {
  const char* key;  // "kalman/gate" for a nested key
  bool integer;
  std::function<void(core::FusionParams*, double)> set;
};

const std::vector<NumberKey>& numberKeys() {
  using P = core::FusionParams;
  static const std::vector<NumberKey> keys = {
      {"window", true, [](P* p, double v) { p->window = static_cast<int>(v); }},
      {"lag", true, [](P* p, double v) { p->lag = static_cast<int>(v); }},
      {"mu", false, [](P* p, double v) { p->observation.mu = v; }},
      {"sigma", false, [](P* p, double v) { p->observation.sigma = v; }},
      {"sigma_scale", false, [](P* p, double v) { p->sigma_scale = v; }},
      {"dynamic_noise_floor", false, [](P* p, double v) { p->dynamic_noise_floor = v; }},
      {"sensor_jitter_at_2m", false, [](P* p, double v) { p->sensor_jitter_at_2m = v; }},
      {"render_width", true, [](P* p, double v) { p->render_width = static_cast<int>(v); }},
      {"max_gap", false, [](P* p, double v) { p->max_gap = v; }},
      {"max_jump_back", false, [](P* p, double v) { p->max_jump_back = v; }},
      {"max_coast", false, [](P* p, double v) { p->max_coast = v; }},
      {"back_view_angle", false, [](P* p, double v) { p->back_view_angle = v; }},
      {"labelling_cost", false, [](P* p, double v) { p->labelling_cost = v; }},
      {"knee_flexion", false, [](P* p, double v) { p->knee_flexion = v; }},
      {"kalman/reference_step", false, [](P* p, double v) { p->kalman.reference_step = v; }},
      {"kalman/position_process_noise", false,
       [](P* p, double v) { p->kalman.position_process_noise = v; }},
      {"kalman/velocity_process_noise", false,
       [](P* p, double v) { p->kalman.velocity_process_noise = v; }},
      {"kalman/measurement_noise", false, [](P* p, double v) { p->kalman.measurement_noise = v; }},
      {"kalman/velocity_decay", false, [](P* p, double v) { p->kalman.velocity_decay = v; }},
      {"kalman/gate", false, [](P* p, double v) { p->kalman.gate = v; }},
  };
  return keys;
}

// The string and list keys, once read by either source.
void setMethod(core::FusionParams* params, const std::string& method) {
  params->method = core::parseFusionMethod(method);
}

void setKalmanHypothesis(core::FusionParams* params, const std::string& source) {
  if (source != "updated" && source != "predicted") {
    throw std::invalid_argument("kalman_hypothesis is '" + source + "'; expected updated or predicted");
  }
  params->kalman_source = source == "updated" ? core::KalmanHypothesisSource::kUpdated
                                              : core::KalmanHypothesisSource::kPredicted;
}

void setJointSigmas(core::FusionParams* params, const std::vector<double>& sigmas) {
  if (sigmas.size() != core::kJointCount) {
    throw std::invalid_argument("joint_speed_sigmas has " + std::to_string(sigmas.size()) +
                                " values; it needs 15");
  }
  std::copy(sigmas.begin(), sigmas.end(), params->joint_speed_sigmas.begin());
}

void validate(const core::FusionParams& params) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument(error);
}

YAML::Node child(const YAML::Node& root, const std::string& key) {
  YAML::Node node;
  node.reset(root);  // reset() rebinds; operator= would overwrite the tree's contents
  std::stringstream parts(key);
  std::string part;
  while (std::getline(parts, part, '/')) {
    if (!node.IsMap() || !node[part]) return YAML::Node(YAML::NodeType::Undefined);
    node.reset(node[part]);
  }
  return node;
}

}  // namespace

double numberParam(const ros::NodeHandle& pnh, const std::string& key, double fallback) {
  // roscpp reads an int parameter as a double, and a double as a rounded int: read doubles.
  double value = fallback;
  if (pnh.hasParam(key) && !pnh.getParam(key, value)) {
    throw std::invalid_argument("parameter ~" + key + " must be a number");
  }
  return value;
}

core::FusionParams loadFusionParams(const ros::NodeHandle& pnh) {
  core::FusionParams params;
  for (const NumberKey& key : numberKeys()) {
    if (!pnh.hasParam(key.key)) continue;
    const double value = numberParam(pnh, key.key, 0.0);
    if (key.integer && value != std::floor(value)) {
      throw std::invalid_argument(std::string("parameter ~") + key.key + " must be an integer");
    }
    key.set(&params, value);
  }
  std::string text;
  if (pnh.getParam("method", text)) setMethod(&params, text);
  if (pnh.getParam("kalman_hypothesis", text)) setKalmanHypothesis(&params, text);
  if (pnh.hasParam("joint_speed_sigmas")) {
    std::vector<double> sigmas;
    if (!pnh.getParam("joint_speed_sigmas", sigmas)) {
      throw std::invalid_argument("parameter ~joint_speed_sigmas must be a list of 15 numbers");
    }
    setJointSigmas(&params, sigmas);
  }
  validate(params);
  return params;
}

core::FusionParams loadFusionParamsFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& error) {
    throw std::invalid_argument(path + ": " + error.what());
  }
  core::FusionParams params;
  try {
    for (const NumberKey& key : numberKeys()) {
      const YAML::Node node = child(root, key.key);
      if (!node.IsDefined()) continue;
      try {
        key.set(&params, key.integer ? node.as<int>() : node.as<double>());
      } catch (const YAML::Exception&) {
        throw std::invalid_argument(std::string(key.key) + " (line " +
                                    std::to_string(node.Mark().line + 1) + ") must be " +
                                    (key.integer ? "an integer" : "a number"));
      }
    }
    if (root["method"]) setMethod(&params, root["method"].as<std::string>());
    if (root["kalman_hypothesis"]) {
      setKalmanHypothesis(&params, root["kalman_hypothesis"].as<std::string>());
    }
    if (root["joint_speed_sigmas"]) {
      setJointSigmas(&params, root["joint_speed_sigmas"].as<std::vector<double>>());
    }
    validate(params);
  } catch (const std::exception& error) {
    throw std::invalid_argument(path + ": " + error.what());
  }
  return params;
}

}  // namespace skeleton_fusion
