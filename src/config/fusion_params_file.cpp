#include "skeleton_fusion/config/fusion_params_file.h"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "skeleton_fusion/config/yaml_checks.h"
#include "skeleton_fusion/core/fusion_param_keys.h"

namespace skeleton_fusion {

namespace {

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

std::string lineOf(const YAML::Node& node) { return "line " + std::to_string(node.Mark().line + 1); }

// Every key of the file must be one the fusion reads: a misspelt key would be ignored silently.
void checkKnownKeys(const YAML::Node& root) {
  std::set<std::string> known(core::fusionOtherKeys().begin(), core::fusionOtherKeys().end());
  for (const core::FusionNumberKey& key : core::fusionNumberKeys()) known.insert(key.key);
  for (const auto& entry : root) {
    const std::string name = entry.first.as<std::string>();
    if (name == "kalman" || name == "tracking") {
      if (!entry.second.IsMap()) {
        throw std::invalid_argument(name + " (" + lineOf(entry.first) + ") must be a map of " + name +
                                    "'s keys, not " + yamlTypeName(entry.second));
      }
      for (const auto& nested : entry.second) {
        const std::string nested_name = name + "/" + nested.first.as<std::string>();
        if (!known.count(nested_name)) {
          throw std::invalid_argument(nested_name + " (" + lineOf(nested.first) + ") is not a fusion parameter");
        }
      }
    } else if (!known.count(name)) {
      throw std::invalid_argument(name + " (" + lineOf(entry.first) + ") is not a fusion parameter");
    }
  }
}

}  // namespace

core::FusionParams loadFusionParamsFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(path + ": cannot be read");
  } catch (const YAML::Exception& error) {
    throw std::invalid_argument(path + ": not YAML: " + error.what());
  }
  core::FusionParams params;
  if (root.IsNull()) return params;  // an empty file keeps every default
  try {
    if (!root.IsMap()) {
      throw std::invalid_argument("the file must be a map of keys to values, not " + yamlTypeName(root));
    }
    if (const auto duplicate = findDuplicateKey(root)) throw std::invalid_argument(describe(*duplicate));
    checkKnownKeys(root);
    for (const core::FusionNumberKey& key : core::fusionNumberKeys()) {
      const YAML::Node node = child(root, key.key);
      if (!node.IsDefined()) continue;
      double value = 0.0;
      if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
        throw std::invalid_argument(std::string(key.key) + " (" + lineOf(node) + ") must be " +
                                    (key.integer ? "an integer" : "a number") + ", not " +
                                    yamlTypeName(node));
      }
      try {
        core::setFusionNumber(key, value, &params);
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(std::string(error.what()) + " (" + lineOf(node) + ")");
      }
    }
    const auto text = [](const YAML::Node& node, const std::string& key) {
      if (!node.IsScalar()) {
        throw std::invalid_argument(key + " (" + lineOf(node) + ") must be a string, not " + yamlTypeName(node));
      }
      return node.Scalar();
    };
    const auto atLine = [](const YAML::Node& node, const std::function<void()>& set) {
      try {
        set();
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(std::string(error.what()) + " (" + lineOf(node) + ")");
      }
    };
    if (const YAML::Node method = root["method"]) {
      atLine(method, [&] { core::setFusionMethod(text(method, "method"), &params); });
    }
    if (const YAML::Node source = root["kalman_hypothesis"]) {
      atLine(source, [&] { core::setKalmanHypothesis(text(source, "kalman_hypothesis"), &params); });
    }
    if (const YAML::Node sigmas = root["joint_speed_sigmas"]) {
      if (!sigmas.IsSequence()) {
        throw std::invalid_argument("joint_speed_sigmas (" + lineOf(sigmas) +
                                    ") must be a list of 15 numbers (m/s), not " + yamlTypeName(sigmas));
      }
      std::vector<double> values;
      for (const YAML::Node& item : sigmas) {
        double value = 0.0;
        if (!item.IsScalar() || !YAML::convert<double>::decode(item, value)) {
          throw std::invalid_argument("joint_speed_sigmas (" + yamlPlace(item) + "): item " +
                                      std::to_string(values.size() + 1) + " is " + yamlTypeName(item) +
                                      "; each must be a number (m/s)");
        }
        values.push_back(value);
      }
      atLine(sigmas, [&] { core::setJointSpeedSigmas(values, &params); });
    }
    core::validateFusionParams(params);
  } catch (const std::exception& error) {
    throw std::invalid_argument(path + ": " + error.what());
  }
  return params;
}

}  // namespace skeleton_fusion
