#include "skeleton_fusion/config/joint_map_file.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace skeleton_fusion {

namespace {

using core::kJointCount;

std::string quoted(const std::string& text) { return "'" + text + "'"; }
int lineOf(const YAML::Node& node) { return node.Mark().line + 1; }

std::string joinedNames(const std::vector<std::string>& names, size_t most = 40) {
  std::string text;
  for (size_t i = 0; i < names.size() && i < most; ++i) text += (i > 0 ? ", " : "") + names[i];
  if (names.size() > most) text += ", ...";
  return text;
}

std::vector<std::string> skeletonJointNames() {
  std::vector<std::string> names;
  for (int joint = 0; joint < kJointCount; ++joint) names.push_back(core::jointName(joint));
  return names;
}

}  // namespace

JointMapError::JointMapError(const std::string& file, int line, const std::string& key,
                             const std::string& cause)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (key.empty() ? std::string() : key + ": ") + cause),
      file_(file),
      line_(line),
      key_(key),
      cause_(cause) {}

std::array<std::vector<JointMapSpec::Source>, kJointCount> readJointSources(
    const YAML::Node& mapping, const std::string& origin, const std::string& source_kind,
    bool allow_unmapped, const std::string& key_prefix) {
  if (!mapping.IsMap()) {
    std::string key = key_prefix;  // "joints/" names the key "joints"
    if (!key.empty() && key.back() == '/') key.pop_back();
    throw JointMapError(origin, mapping.IsDefined() ? lineOf(mapping) : 0, key,
                        "must map each of the 15 skeleton joints to a list of " + source_kind +
                            " names");
  }
  std::array<std::vector<JointMapSpec::Source>, kJointCount> sources;
  std::array<bool, kJointCount> seen{};
  for (const auto& entry : mapping) {
    const YAML::Node& key = entry.first;
    const YAML::Node& value = entry.second;
    const std::string name = key.IsScalar() ? key.Scalar() : std::string();
    const std::string key_name = key_prefix + name;
    const int joint = core::jointIndex(name);
    if (joint < 0) {
      throw JointMapError(origin, lineOf(key), key_name,
                          quoted(name) + " is not one of the 15 skeleton joints (" +
                              joinedNames(skeletonJointNames()) + ")");
    }
    if (seen[joint]) {
      throw JointMapError(origin, lineOf(key), key_name,
                          "skeleton joint " + quoted(name) + " is mapped twice");
    }
    seen[joint] = true;
    std::vector<YAML::Node> items;
    if (value.IsScalar()) {
      items.push_back(value);
    } else if (value.IsSequence()) {
      for (const YAML::Node& item : value) items.push_back(item);
    } else {
      throw JointMapError(origin, lineOf(key), key_name,
                          "skeleton joint " + quoted(name) + " needs a " + source_kind +
                              " name or a list of them");
    }
    if (items.empty() && !allow_unmapped) {
      throw JointMapError(origin, lineOf(key), key_name,
                          "skeleton joint " + quoted(name) + " needs a " + source_kind +
                              " name or a list of them");
    }
    for (const YAML::Node& item : items) {
      if (!item.IsScalar() || item.Scalar().empty()) {
        throw JointMapError(origin, lineOf(item), key_name,
                            "the " + source_kind + "s of " + quoted(name) +
                                " must be names (a list of words, not lists or maps)");
      }
      for (const JointMapSpec::Source& earlier : sources[joint]) {
        if (earlier.name == item.Scalar()) {
          throw JointMapError(origin, lineOf(item), key_name,
                              source_kind + " " + quoted(item.Scalar()) + " is listed twice");
        }
      }
      sources[joint].push_back({item.Scalar(), lineOf(item)});
    }
  }
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (!seen[joint]) {
      throw JointMapError(origin, 0, key_prefix + core::jointName(joint),
                          "no entry for skeleton joint " + quoted(core::jointName(joint)) +
                              (allow_unmapped ? " (write [] for a joint the source cannot give)"
                                              : ""));
    }
  }
  return sources;
}

JointMapSpec readJointMapSpec(const YAML::Node& node, const std::string& origin,
                              const std::string& key_prefix) {
  if (!node.IsMap()) {
    throw JointMapError(origin, node.IsDefined() ? lineOf(node) : 0, key_prefix,
                        "a joint map is a mapping with the keys source_joints, confidence and "
                        "joints");
  }
  JointMapSpec spec;
  spec.origin = origin;
  spec.key_prefix = key_prefix;
  bool has_joints = false;
  for (const auto& entry : node) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
    const YAML::Node& value = entry.second;
    const std::string key_name = key_prefix + key;
    if (key == "source_joints") {
      if (!value.IsSequence()) {
        throw JointMapError(origin, lineOf(entry.first), key_name,
                            "must be the list of the source's joint names, in its order");
      }
      for (const YAML::Node& item : value) {
        if (!item.IsScalar() || item.Scalar().empty()) {
          throw JointMapError(origin, lineOf(item), key_name,
                              "each source joint must be a name (a word)");
        }
        if (std::find(spec.source_joints.begin(), spec.source_joints.end(), item.Scalar()) !=
            spec.source_joints.end()) {
          throw JointMapError(origin, lineOf(item), key_name,
                              "source joint " + quoted(item.Scalar()) + " is listed twice");
        }
        spec.source_joints.push_back(item.Scalar());
      }
      if (spec.source_joints.empty()) {
        throw JointMapError(origin, lineOf(entry.first), key_name, "lists no joint");
      }
    } else if (key == "confidence") {
      const std::string rule = value.IsScalar() ? value.Scalar() : std::string();
      if (rule == "min") {
        spec.confidence = core::JointConfidenceRule::kMin;
      } else if (rule == "mean") {
        spec.confidence = core::JointConfidenceRule::kMean;
      } else {
        throw JointMapError(origin, lineOf(entry.first), key_name,
                            (value.IsScalar() ? quoted(rule) : std::string("the value")) +
                                " is not min or mean");
      }
    } else if (key == "joints") {
      spec.sources = readJointSources(value, origin, "source joint", true, key_name + "/");
      has_joints = true;
    } else {
      throw JointMapError(origin, lineOf(entry.first), key_name,
                          "unknown key (a joint map has source_joints, confidence and joints)");
    }
  }
  if (!has_joints) {
    throw JointMapError(origin, 0, key_prefix + "joints",
                        "missing: the map of the 15 skeleton joints to source joints");
  }
  return spec;
}

core::JointMap resolveJointMap(const JointMapSpec& spec, const std::vector<std::string>& source_names,
                               const std::string& names_origin) {
  core::JointMap map;
  map.confidence = spec.confidence;
  map.source_joints = source_names.empty() ? spec.source_joints : source_names;
  if (map.source_joints.empty()) {
    throw JointMapError(spec.origin, 0, spec.key_prefix + "source_joints",
                        "missing: the source's joint names, in its order");
  }
  const std::string where =
      source_names.empty() ? std::string("the source_joints") : names_origin;
  for (int joint = 0; joint < kJointCount; ++joint) {
    for (const JointMapSpec::Source& source : spec.sources[joint]) {
      const int index = map.sourceIndex(source.name);
      if (index < 0) {
        throw JointMapError(spec.origin, source.line,
                            spec.key_prefix + "joints/" + core::jointName(joint),
                            spec.source_kind + " " + quoted(source.name) + " (for " +
                                quoted(core::jointName(joint)) + ") is not in " + where + " (" +
                                joinedNames(map.source_joints) + ")");
      }
      map.sources[joint].push_back(index);
    }
  }
  return map;
}

core::JointMap parseJointMap(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw JointMapError(origin, error.mark.line + 1, "", "not valid YAML: " + error.msg);
  }
  return resolveJointMap(readJointMapSpec(root, origin));
}

core::JointMap loadJointMap(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw JointMapError(path, 0, "", "cannot open the joint map file");
  std::ostringstream text;
  text << file.rdbuf();
  return parseJointMap(text.str(), path);
}

}  // namespace skeleton_fusion
