// How a tabular skeleton recording is laid out (one row per frame), read from a format file
// such as config/import_format_kinect_v2_keraal.yaml; every key is described there and in
// README.md ("Importing recordings"). ROS-free. import/recording_reader.h reads the rows.
#pragma once

#include <Eigen/Core>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "skeleton_fusion/config/joint_map_file.h"

namespace skeleton_fusion::import {

// A bad format file: what() is "<file>:<line>: <key>: <cause>" (no line when none applies).
class ImportFormatError : public std::runtime_error {
 public:
  ImportFormatError(const std::string& file, int line, const std::string& key,
                    const std::string& cause);
};

enum class RecordingKind {
  kTable,  // any table: the keys below say where everything is
  kTrc,    // OpenSim's TRC marker file: header, marker names, Frame# and Time columns, X Y Z
};
enum class Separator {
  kSpaces,     // any run of spaces or tabs; no empty cell
  kComma,      // one comma between cells; a cell may be empty
  kTab,        // one tab between cells; a cell may be empty
  kSemicolon,  // one ';' between cells; a cell may be empty
};
enum class ColumnLayout {
  kStride,  // source joint i's values start at column first + i * stride
  kNames,   // found by the header row's names: a pattern with {joint}, e.g. "{joint}_x"
};
enum class OutputKind {
  kSensor,       // /<sensor>/skeletons in <sensor>_depth_optical_frame (+ /tf_static)
  kGroundTruth,  // /mocap/skeletons in the MoCap frame (no TF)
};

struct ImportFormat {
  std::string path;  // the format file
  RecordingKind kind = RecordingKind::kTable;
  Separator separator = Separator::kSpaces;
  int skip_lines = 0;       // lines skipped at the top, before the header row if any
  bool header_row = false;  // the first line after skip_lines names the columns
  int column_count = 0;     // cells every row must have; 0: the header's, or the layout's end

  ColumnLayout layout = ColumnLayout::kStride;
  // kStride: 0-based columns; x, y, z, confidence are offsets within a joint's columns.
  int first_column = 0;
  int stride = 3;
  int x_offset = 0, y_offset = 1, z_offset = 2;
  int confidence_offset = -1;  // -1: no confidence column
  // kNames: column names with {joint} standing for the source joint's name.
  std::string x_name = "{joint}_x", y_name = "{joint}_y", z_name = "{joint}_z";
  std::string confidence_name;  // empty: no confidence column

  // A confidence column's value -> confidence 0..1 (a tracking state: Kinect v2's 0 1 2,
  // Azure Kinect's 0..3). Empty: the value is the confidence, clamped to 0..1.
  std::map<double, double> confidence_values;
  bool untracked_when_zero = true;           // a joint at (0, 0, 0) is not tracked
  std::vector<std::string> untracked_cells;  // cells meaning "not seen" (e.g. "", "NaN")

  double metres_per_unit = 1.0;  // m, mm (0.001), cm (0.01)
  bool units_from_file = false;  // TRC: the header's Units
  // Output axis i = axes(i, j) * file axis j: a signed permutation (e.g. [-x, -y, z]).
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();

  // The time of each row: a timestamp column, else a rate (the tool's --rate and --duration
  // override both).
  int timestamp_column = -1;        // 0-based; -1: none
  std::string timestamp_name;       // or by the header row's name
  double seconds_per_tick = 1.0;    // s, ms, us, ns
  double rate = 0.0;                // Hz; 0: none
  double gap_factor = 1.5;          // a step over this x the median step is a gap

  JointMapSpec joint_map;  // resolved by the reader (against the TRC file's markers for kTrc)

  OutputKind output = OutputKind::kSensor;
  std::string frame;  // kGroundTruth: the frame_id (default "mocap"); kSensor: unused

  bool hasConfidence() const {
    return layout == ColumnLayout::kStride ? confidence_offset >= 0 : !confidence_name.empty();
  }
  bool hasTimestamp() const { return timestamp_column >= 0 || !timestamp_name.empty(); }
};

// Reads a format file. `joint_map` is a file name (relative to the format file's folder) or an
// inline joint map. Throws ImportFormatError for an unreadable file, invalid YAML, an unknown
// key, a wrong type, an impossible value (the message names the file, line, key and value), and
// JointMapError for a bad joint map.
ImportFormat loadImportFormat(const std::string& path);
// The same from YAML text; `path` names it in errors and is the base of a relative joint_map.
ImportFormat parseImportFormat(const std::string& yaml_text, const std::string& path);

// "sensor", "ground_truth".
std::string outputKindName(OutputKind kind);

}  // namespace skeleton_fusion::import
