// Joint maps (core/joint_map.h) from YAML, ROS-free: config/joint_map_kinect_v2.yaml,
// joint_map_azure_kinect.yaml, joint_map_openni.yaml, the importer's marker maps, and the BVH
// maps of sim/bvh_loader.h (which share the parsing of the 15 joints' sources).
//
// A joint map file:
//   source_joints: [SpineBase, SpineMid, ...]  # the source's joint names in its order (may be
//                                              # left out when the data names them: TRC markers)
//   confidence: min                            # min | mean (core::JointConfidenceRule), default min
//   joints:                                    # each of the 15 joints: a source joint name or a
//     head: [Head]                             # list of them, averaged; [] = the source cannot
//     torso: [SpineMid]                        # give this joint (always confidence 0)
//     ...
// Every one of the 15 joints must be there, each once.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "skeleton_fusion/core/joint_map.h"

namespace skeleton_fusion {

// A bad joint map. what() is "<file>:<line>: <key>: <cause>" ("<file>: ..." when no line
// applies, no "<key>: " when no key does).
class JointMapError : public std::runtime_error {
 public:
  JointMapError(const std::string& file, int line, const std::string& key, const std::string& cause);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 when no line applies
  const std::string& key() const { return key_; }  // e.g. "joints/left_hand"; may be empty
  const std::string& cause() const { return cause_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string cause_;
};

// A map as written, its source names not yet resolved to indices.
struct JointMapSpec {
  struct Source {
    std::string name;
    int line = 0;
  };
  std::string origin;                       // the file (or what else the text came from)
  std::string source_kind = "source joint";  // how messages call the sources ("BVH joint")
  std::string key_prefix;  // of the keys named in errors: "joint_map/" when inline in a format
  std::vector<std::string> source_joints;   // empty when the file does not list them
  std::array<std::vector<Source>, core::kJointCount> sources;
  core::JointConfidenceRule confidence = core::JointConfidenceRule::kMin;
};

// The 15 joints' sources from a YAML mapping of joint name -> name or list of names, with the
// checks every map shares: each key one of the 15 joints (the message lists them) and once,
// each value a name or a list of non-empty names with no name twice, all 15 present.
// `source_kind` names the source joints in messages ("BVH joint", "source joint"); an empty
// list is refused unless allow_unmapped. `key_prefix` (e.g. "joints/") starts the keys named.
std::array<std::vector<JointMapSpec::Source>, core::kJointCount> readJointSources(
    const YAML::Node& mapping, const std::string& origin, const std::string& source_kind,
    bool allow_unmapped, const std::string& key_prefix = "");

// A joint map file's layout (see the top of this file) from a YAML node: a whole file, or a
// format file's inline `joint_map:` (then `key_prefix` is "joint_map/"). Throws JointMapError.
JointMapSpec readJointMapSpec(const YAML::Node& node, const std::string& origin,
                              const std::string& key_prefix = "");

// The map with its names resolved against `source_names` (the data's names, in the data's
// order; `names_origin` says where they come from, e.g. the TRC file), or against the spec's
// own source_joints when source_names is empty. A name neither has is refused (naming the map
// file, its line and where the names came from); so is a spec without source_joints when no
// names are given, and a name twice among the spec's source_joints.
core::JointMap resolveJointMap(const JointMapSpec& spec,
                               const std::vector<std::string>& source_names = {},
                               const std::string& names_origin = "");

// A joint map file that lists its source_joints (Kinect v2, Azure Kinect, openni_tracker).
// Throws JointMapError for an unreadable file, invalid YAML, an unknown key, a wrong type
// (a list where a name belongs, a number for `confidence`), an unknown joint, a joint twice or
// missing, a source name not among source_joints.
core::JointMap loadJointMap(const std::string& path);
// The same from YAML text; `origin` names it in errors.
core::JointMap parseJointMap(const std::string& yaml_text, const std::string& origin);

}  // namespace skeleton_fusion
