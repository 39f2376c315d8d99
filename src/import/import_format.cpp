#include "skeleton_fusion/import/import_format.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "skeleton_fusion/config/yaml_checks.h"

namespace skeleton_fusion::import {

namespace {

namespace fs = std::filesystem;

int lineOf(const YAML::Node& node) { return node.Mark().line + 1; }
std::string quoted(const std::string& text) { return "'" + text + "'"; }

// Reads one mapping's keys, each with its reader; an unknown key is refused, naming those known.
class KeyReader {
 public:
  KeyReader(const std::string& path, const std::string& prefix) : path_(path), prefix_(prefix) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& cause) const {
    throw ImportFormatError(path_, at.IsDefined() ? lineOf(at) : 0, prefix_ + key, cause);
  }
  std::string text(const YAML::Node& value, const std::string& key) const {
    if (!value.IsScalar()) fail(value, key, "must be a word or a number, not a list or a map");
    return value.Scalar();
  }
  double number(const YAML::Node& value, const std::string& key, double low, double high) const {
    const std::string word = text(value, key);
    double result = 0.0;
    try {
      size_t used = 0;
      result = std::stod(word, &used);
      if (used != word.size()) throw std::invalid_argument(word);
    } catch (const std::exception&) {
      fail(value, key, quoted(word) + " is not a number");
    }
    if (!std::isfinite(result) || result < low || result > high) {
      std::ostringstream bounds;
      bounds << quoted(word) << " is not within " << low << ".." << high;
      fail(value, key, bounds.str());
    }
    return result;
  }
  int whole(const YAML::Node& value, const std::string& key, int low, int high) const {
    const double result = number(value, key, low, high);
    if (result != std::floor(result)) fail(value, key, quoted(value.Scalar()) + " is not a whole number");
    return static_cast<int>(result);
  }
  bool flag(const YAML::Node& value, const std::string& key) const {
    const std::string word = text(value, key);
    if (word == "true") return true;
    if (word == "false") return false;
    fail(value, key, quoted(word) + " is not true or false");
  }
  std::string choice(const YAML::Node& value, const std::string& key,
                     const std::vector<std::string>& choices) const {
    const std::string word = text(value, key);
    std::string names;
    for (const std::string& option : choices) {
      if (option == word) return word;
      names += (names.empty() ? "" : " | ") + option;
    }
    fail(value, key, quoted(word) + " is not one of " + names);
  }

  // Calls readers[key](value) for each key of `mapping`.
  void read(const YAML::Node& mapping, const std::string& what,
            const std::map<std::string, std::function<void(const YAML::Node&, const std::string&)>>&
                readers) const {
    if (!mapping.IsMap()) fail(mapping, "", what + " must be a mapping of keys");
    for (const auto& entry : mapping) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
      const auto reader = readers.find(key);
      if (reader == readers.end()) {
        std::string known;
        for (const auto& [name, unused] : readers) known += (known.empty() ? "" : ", ") + name;
        fail(entry.first, key, "unknown key (known: " + known + ")");
      }
      reader->second(entry.second, key);
    }
  }

 private:
  std::string path_;
  std::string prefix_;
};

double metresPerUnit(const std::string& unit) {
  if (unit == "mm") return 0.001;
  if (unit == "cm") return 0.01;
  return 1.0;  // "m"
}

double secondsPerTick(const std::string& unit) {
  if (unit == "ms") return 1e-3;
  if (unit == "us") return 1e-6;
  if (unit == "ns") return 1e-9;
  return 1.0;  // "s"
}

Eigen::Matrix3d readAxes(const YAML::Node& value, const KeyReader& keys) {
  if (!value.IsSequence() || value.size() != 3) {
    keys.fail(value, "axes", "must be a list of three signed axes of the file, e.g. [-x, -y, z]");
  }
  Eigen::Matrix3d axes = Eigen::Matrix3d::Zero();
  for (int row = 0; row < 3; ++row) {
    std::string word = keys.text(value[row], "axes");
    double sign = 1.0;
    if (!word.empty() && (word[0] == '-' || word[0] == '+')) {
      sign = word[0] == '-' ? -1.0 : 1.0;
      word = word.substr(1);
    }
    const int column = word == "x" ? 0 : word == "y" ? 1 : word == "z" ? 2 : -1;
    if (column < 0) keys.fail(value[row], "axes", quoted(value[row].Scalar()) + " is not x, y or z with an optional sign");
    axes(row, column) = sign;
  }
  if (std::abs(std::abs(axes.determinant()) - 1.0) > 1e-9) {
    keys.fail(value, "axes", "must name each of x, y and z once");
  }
  return axes;
}

// A column given by number (0-based) or, with a header row, by name.
void readColumn(const YAML::Node& value, const std::string& key, const KeyReader& keys, int* column,
                std::string* name) {
  const std::string word = keys.text(value, key);
  if (!word.empty() && word.find_first_not_of("0123456789") == std::string::npos) {
    *column = keys.whole(value, key, 0, 100000);
  } else {
    *name = word;
  }
}

}  // namespace

ImportFormatError::ImportFormatError(const std::string& file, int line, const std::string& key,
                                     const std::string& cause)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (key.empty() ? std::string() : key + ": ") + cause) {}

std::string outputKindName(OutputKind kind) {
  return kind == OutputKind::kSensor ? "sensor" : "ground_truth";
}

ImportFormat parseImportFormat(const std::string& yaml_text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw ImportFormatError(path, error.mark.line + 1, "", "not valid YAML: " + error.msg);
  }
  if (root.IsNull()) throw ImportFormatError(path, 0, "", "the file is empty; a format file needs at least joint_map and output (see config/import_format_*.yaml)");
  if (const auto duplicate = findDuplicateKey(root)) {
    throw ImportFormatError(path, duplicate->line, duplicate->key, describe(*duplicate));
  }
  ImportFormat format;
  format.path = path;
  const KeyReader keys(path, "");
  bool has_joint_map = false, has_units = false, has_layout_keys = false, has_output = false;
  YAML::Node columns_node;
  keys.read(root, "a format file", {
    {"kind", [&](const YAML::Node& v, const std::string& k) {
       format.kind = keys.choice(v, k, {"table", "trc"}) == "trc" ? RecordingKind::kTrc : RecordingKind::kTable;
     }},
    {"separator", [&](const YAML::Node& v, const std::string& k) {
       const std::string word = keys.choice(v, k, {"spaces", "comma", "tab", "semicolon"});
       format.separator = word == "spaces" ? Separator::kSpaces : word == "comma" ? Separator::kComma
                          : word == "tab" ? Separator::kTab : Separator::kSemicolon;
     }},
    {"skip_lines", [&](const YAML::Node& v, const std::string& k) { format.skip_lines = keys.whole(v, k, 0, 1000000); }},
    {"header_row", [&](const YAML::Node& v, const std::string& k) { format.header_row = keys.flag(v, k); }},
    {"column_count", [&](const YAML::Node& v, const std::string& k) { format.column_count = keys.whole(v, k, 1, 100000); }},
    {"columns", [&](const YAML::Node& v, const std::string&) { columns_node = v; has_layout_keys = true; }},
    {"confidence_values", [&](const YAML::Node& v, const std::string& k) {
       if (!v.IsMap()) keys.fail(v, k, "must map each value of the confidence column to a confidence 0..1");
       for (const auto& entry : v) {
         format.confidence_values[keys.number(entry.first, k, -1e9, 1e9)] = keys.number(entry.second, k, 0.0, 1.0);
       }
     }},
    {"untracked_when_zero", [&](const YAML::Node& v, const std::string& k) { format.untracked_when_zero = keys.flag(v, k); }},
    {"untracked_cells", [&](const YAML::Node& v, const std::string& k) {
       if (!v.IsSequence()) keys.fail(v, k, "must be a list of cell texts, e.g. [\"\", NaN]");
       for (const YAML::Node& item : v) format.untracked_cells.push_back(keys.text(item, k));
     }},
    {"units", [&](const YAML::Node& v, const std::string& k) {
       const std::string unit = keys.choice(v, k, {"m", "cm", "mm", "file"});
       format.units_from_file = unit == "file";
       format.metres_per_unit = metresPerUnit(unit);
       has_units = true;
     }},
    {"axes", [&](const YAML::Node& v, const std::string&) { format.axes = readAxes(v, keys); }},
    {"timestamp", [&](const YAML::Node& v, const std::string&) {
       const KeyReader sub(path, "timestamp/");
       bool has_column = false;
       sub.read(v, "timestamp", {
         {"column", [&](const YAML::Node& c, const std::string& k) {
            readColumn(c, k, sub, &format.timestamp_column, &format.timestamp_name);
            has_column = true;
          }},
         {"unit", [&](const YAML::Node& c, const std::string& k) {
            format.seconds_per_tick = secondsPerTick(sub.choice(c, k, {"s", "ms", "us", "ns"}));
          }},
       });
       if (!has_column) sub.fail(v, "column", "missing: the timestamp's column (a number from 0, or a header name)");
     }},
    {"rate", [&](const YAML::Node& v, const std::string& k) { format.rate = keys.number(v, k, 1e-3, 100000.0); }},
    {"gap_factor", [&](const YAML::Node& v, const std::string& k) { format.gap_factor = keys.number(v, k, 1.0, 1000.0); }},
    {"joint_map", [&](const YAML::Node& v, const std::string& k) {
       if (v.IsMap()) {
         format.joint_map = readJointMapSpec(v, path, "joint_map/");
       } else {
         fs::path map_path = keys.text(v, k);
         if (map_path.is_relative()) map_path = fs::path(path).parent_path() / map_path;
         std::ifstream file(map_path, std::ios::binary);
         if (!file) keys.fail(v, k, "cannot open the joint map file " + map_path.string());
         std::ostringstream text;
         text << file.rdbuf();
         YAML::Node map_root;
         try {
           map_root = YAML::Load(text.str());
         } catch (const YAML::Exception& error) {
           throw JointMapError(map_path.string(), error.mark.line + 1, "", "not valid YAML: " + error.msg);
         }
         format.joint_map = readJointMapSpec(map_root, map_path.string());
       }
       has_joint_map = true;
     }},
    {"output", [&](const YAML::Node& v, const std::string& k) {
       format.output = keys.choice(v, k, {"sensor", "ground_truth"}) == "sensor" ? OutputKind::kSensor : OutputKind::kGroundTruth;
       has_output = true;
     }},
    {"frame", [&](const YAML::Node& v, const std::string& k) { format.frame = keys.text(v, k); }},
  });
  if (!has_joint_map) keys.fail(YAML::Node(), "joint_map", "missing: a joint map file or an inline joint map");
  if (!has_output) keys.fail(YAML::Node(), "output", "missing: sensor or ground_truth");

  if (format.kind == RecordingKind::kTrc) {
    // TRC's own layout: Frame#, Time, then X Y Z per marker; units from the header.
    if (has_layout_keys) keys.fail(columns_node, "columns", "a TRC file's columns are fixed (Frame#, Time, X Y Z per marker)");
    format.separator = Separator::kTab;
    format.layout = ColumnLayout::kStride;
    format.first_column = 2;
    format.stride = 3;
    format.timestamp_column = 1;
    format.seconds_per_tick = 1.0;
    if (!has_units) format.units_from_file = true;
  }
  if (has_layout_keys) {
    const KeyReader sub(path, "columns/");
    bool stride_keys = false, name_keys = false;
    const auto offsetOrName = [&](const YAML::Node& v, const std::string& k, int* offset, std::string* name) {
      const std::string word = sub.text(v, k);
      if (word == "none") {
        *offset = -1;
        name->clear();
      } else if (word.find_first_not_of("0123456789") == std::string::npos) {
        *offset = sub.whole(v, k, 0, 100000);
        stride_keys = true;
      } else {
        if (word.find("{joint}") == std::string::npos) sub.fail(v, k, quoted(word) + " has no {joint} (the source joint's name)");
        *name = word;
        name_keys = true;
      }
    };
    sub.read(columns_node, "columns", {
      {"layout", [&](const YAML::Node& v, const std::string& k) {
         format.layout = sub.choice(v, k, {"stride", "names"}) == "stride" ? ColumnLayout::kStride : ColumnLayout::kNames;
       }},
      {"first", [&](const YAML::Node& v, const std::string& k) { format.first_column = sub.whole(v, k, 0, 100000); stride_keys = true; }},
      {"stride", [&](const YAML::Node& v, const std::string& k) { format.stride = sub.whole(v, k, 1, 10000); stride_keys = true; }},
      {"x", [&](const YAML::Node& v, const std::string& k) { offsetOrName(v, k, &format.x_offset, &format.x_name); }},
      {"y", [&](const YAML::Node& v, const std::string& k) { offsetOrName(v, k, &format.y_offset, &format.y_name); }},
      {"z", [&](const YAML::Node& v, const std::string& k) { offsetOrName(v, k, &format.z_offset, &format.z_name); }},
      {"confidence", [&](const YAML::Node& v, const std::string& k) {
         offsetOrName(v, k, &format.confidence_offset, &format.confidence_name);
       }},
    });
    if (format.layout == ColumnLayout::kStride && name_keys) {
      sub.fail(columns_node, "layout", "stride takes column offsets (numbers), not names with {joint}");
    }
    if (format.layout == ColumnLayout::kNames && stride_keys) {
      sub.fail(columns_node, "layout", "names takes names with {joint}, not column numbers");
    }
    if (format.layout == ColumnLayout::kNames && !format.header_row) {
      keys.fail(columns_node, "header_row", "columns by name need header_row: true");
    }
    if (format.layout == ColumnLayout::kStride) {
      for (const int offset : {format.x_offset, format.y_offset, format.z_offset, format.confidence_offset}) {
        if (offset >= format.stride) sub.fail(columns_node, "stride", "an offset (" + std::to_string(offset) + ") is not below the stride " + std::to_string(format.stride));
      }
      if (format.x_offset < 0 || format.y_offset < 0 || format.z_offset < 0) {
        sub.fail(columns_node, "x", "x, y and z need their columns");
      }
    }
  }
  if (!format.timestamp_name.empty() && !format.header_row) {
    keys.fail(YAML::Node(), "timestamp", "a timestamp column by name needs header_row: true");
  }
  if (format.output == OutputKind::kGroundTruth && format.frame.empty()) format.frame = "mocap";
  if (format.output == OutputKind::kSensor && !format.frame.empty()) {
    keys.fail(YAML::Node(), "frame", "only for output: ground_truth (a sensor's frame is <sensor>_depth_optical_frame)");
  }
  if (format.kind == RecordingKind::kTable) {
    if (format.joint_map.source_joints.empty()) {
      throw JointMapError(format.joint_map.origin, 0, format.joint_map.key_prefix + "source_joints",
                          "missing: a table's joint map must list the source's joints in order");
    }
    resolveJointMap(format.joint_map);  // refuses a name not among them now, not at the first row
  }
  return format;
}

ImportFormat loadImportFormat(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ImportFormatError(path, 0, "", "cannot open the format file");
  std::ostringstream text;
  text << file.rdbuf();
  return parseImportFormat(text.str(), path);
}

}  // namespace skeleton_fusion::import
