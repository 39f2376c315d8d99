// Checks that every YAML file of the package (fusion parameters, rigs, joint maps, import
// formats, error models, scenes) makes of its document before reading it, so that a malformed
// file is refused the same way whichever it is: a key given twice (yaml-cpp keeps the first
// silently), and a value of the wrong type named by the type found.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

namespace skeleton_fusion {

struct DuplicateKey {
  std::string key;  // "kalman/gate" for a nested key
  int line = 0;     // 1-based: the second occurrence
  int first_line = 0;
};

// The first key given twice in a map of `node`, at any depth; empty when none is.
std::optional<DuplicateKey> findDuplicateKey(const YAML::Node& node);

// "key 'mu' is given twice (lines 1 and 3): delete one of them".
std::string describe(const DuplicateKey& duplicate);

// What the node is, as a user reads their file: "a number (3)", "a string ('abc')", "a list",
// "a map", "empty (null)".
std::string yamlTypeName(const YAML::Node& node);

// "line 12, column 5" of the node (1-based).
std::string yamlPlace(const YAML::Node& node);

}  // namespace skeleton_fusion
