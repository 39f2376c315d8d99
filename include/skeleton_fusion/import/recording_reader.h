// Reads a tabular skeleton recording (one row per frame, laid out as an ImportFormat says) into
// frames of 15-joint skeletons with stamps, ROS-free. Bad rows are dropped and reported with
// their line, never shifted: each row keeps the stamp of its own place in the file.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"
#include "skeleton_fusion/import/import_format.h"

namespace skeleton_fusion::import {

// A recording that cannot be read at all (as opposed to bad rows): an unreadable file, a
// header without a column the format names, a TRC header that is not one, no way to time the
// rows. what() names the file, the line and the cause.
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How rows get their stamps. Precedence: duration, then rate, then the format's timestamp
// column, then the format's rate.
struct RecordingTiming {
  double start = 1.0;     // s, the stamp of the first row (ros::Time must be above 0)
  double rate = 0.0;      // Hz; > 0: row i (counting bad rows) at start + i / rate
  double duration = 0.0;  // s; > 0: the n rows evenly over it, row i at start + i * duration / (n - 1)
};

enum class BadRowKind {
  kColumnCount,    // not the cells the format expects
  kBadValue,       // a cell that is not a finite number (NaN, text), or an unknown tracking state
  kTimeBackwards,  // a timestamp not after the previous row's
};
std::string badRowKindName(BadRowKind kind);  // "wrong column count", "bad value", "time backwards"

struct BadRow {
  int line = 0;  // 1-based line of the file
  BadRowKind kind = BadRowKind::kColumnCount;
  std::string problem;  // e.g. "has 174 cells, expected 175"
  std::string text;     // the line as written (without its line end)
};

// A step between timestamps over gap_factor x the median step; the row after it is kept.
struct TimeGap {
  int line = 0;          // the row after the gap
  double step = 0.0;     // s, from the previous row kept
  double expected = 0.0; // s, the median step
};

struct ImportedFrame {
  int line = 0;
  double stamp = 0.0;      // s
  core::Skeleton skeleton; // metres, in the output frame (optical frame or MoCap frame)
};

struct Recording {
  std::string input;                  // the file read
  std::vector<ImportedFrame> frames;  // the rows kept, in file order
  std::vector<BadRow> bad_rows;       // the rows dropped
  std::vector<TimeGap> gaps;
  int data_rows = 0;              // rows read (kept + dropped), blank lines not counted
  int first_data_line = 0;        // line of the first row
  int rows_without_skeleton = 0;  // kept rows in which no joint is valid
  std::string timing;             // how the rows were stamped, in words
  std::array<long, core::kJointCount> joint_frames{};  // kept rows in which each joint is valid

  // What a user needs to know, several lines: rows kept, bad rows (the first `quoted` in full,
  // then a count and their lines), gaps, joints never valid.
  std::string summary(size_t quoted = 3) const;
};

// Reads `input` (throws RecordingError, or JointMapError when the joint map names a marker the
// TRC file does not have).
Recording readRecording(const ImportFormat& format, const std::string& input,
                        const RecordingTiming& timing = RecordingTiming());
// The same from the file's text; `origin` names it.
Recording parseRecording(const ImportFormat& format, const std::string& text,
                         const std::string& origin, const RecordingTiming& timing = RecordingTiming());

}  // namespace skeleton_fusion::import
