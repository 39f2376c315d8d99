#include "skeleton_fusion/config/yaml_checks.h"

#include <cctype>
#include <cmath>
#include <map>

namespace skeleton_fusion {

namespace {

std::optional<DuplicateKey> findDuplicateKeyUnder(const YAML::Node& node, const std::string& prefix) {
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) {
      if (auto found = findDuplicateKeyUnder(item, prefix)) return found;
    }
  } else if (node.IsMap()) {
    std::map<std::string, int> lines;  // key -> its first line
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
      const int line = entry.first.Mark().line + 1;
      const auto [first, inserted] = lines.emplace(key, line);
      if (!inserted) return DuplicateKey{prefix + key, line, first->second};
      if (auto found = findDuplicateKeyUnder(entry.second, prefix + key + "/")) return found;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<DuplicateKey> findDuplicateKey(const YAML::Node& node) {
  return findDuplicateKeyUnder(node, "");
}

std::string describe(const DuplicateKey& duplicate) {
  return "key '" + duplicate.key + "' is given twice (lines " + std::to_string(duplicate.first_line) +
         " and " + std::to_string(duplicate.line) + "): delete one of them";
}

std::string yamlTypeName(const YAML::Node& node) {
  if (!node.IsDefined()) return "missing";
  if (node.IsNull()) return "empty (null)";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  double number = 0.0;
  if (YAML::convert<double>::decode(node, number) && std::isfinite(number)) {
    return "a number (" + node.Scalar() + ")";
  }
  // At most 40 characters, anything unprintable as '?': a binary file makes a long "string".
  std::string text;
  for (const char c : node.Scalar().substr(0, 40)) text += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  return "a string ('" + text + (node.Scalar().size() > 40 ? "...')" : "')");
}

std::string yamlPlace(const YAML::Node& node) {
  return "line " + std::to_string(node.Mark().line + 1) + ", column " +
         std::to_string(node.Mark().column + 1);
}

}  // namespace skeleton_fusion
