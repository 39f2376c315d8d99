#include "skeleton_fusion/import/recording_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>

#include "skeleton_fusion/core/joint_map.h"
#include "skeleton_fusion/core/number_text.h"

namespace skeleton_fusion::import {

namespace {

using core::kJointCount;

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

struct Line {
  int number = 0;  // 1-based
  std::string_view text;  // without its line end (LF, CRLF)
};

std::vector<Line> splitLines(const std::string& text) {
  std::vector<Line> lines;
  size_t begin = 0;
  int number = 1;
  while (begin < text.size()) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + begin, end - begin);
    while (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({number++, line});
    begin = end + 1;
  }
  return lines;
}

bool isBlank(std::string_view line) {
  return line.find_first_not_of(" \t\v\f\r") == std::string_view::npos;
}

std::string_view trimmed(std::string_view cell) {
  const size_t first = cell.find_first_not_of(" \t\r\"");
  if (first == std::string_view::npos) return {};
  const size_t last = cell.find_last_not_of(" \t\r\"");
  return cell.substr(first, last - first + 1);
}

std::vector<std::string_view> splitCells(std::string_view line, Separator separator) {
  std::vector<std::string_view> cells;
  if (separator == Separator::kSpaces) {
    size_t at = 0;
    while (true) {
      at = line.find_first_not_of(" \t", at);
      if (at == std::string_view::npos) break;
      const size_t end = std::min(line.find_first_of(" \t", at), line.size());
      cells.push_back(line.substr(at, end - at));
      at = end;
    }
    return cells;
  }
  const char mark = separator == Separator::kComma ? ',' : separator == Separator::kTab ? '\t' : ';';
  size_t at = 0;
  while (true) {
    const size_t end = line.find(mark, at);
    cells.push_back(trimmed(line.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at)));
    if (end == std::string_view::npos) break;
    at = end + 1;
  }
  return cells;
}

// A finite number filling the whole cell, or nullopt.
std::optional<double> numberIn(std::string_view cell) {
  const char* first = cell.data();
  const char* last = first + cell.size();
  if (first != last && *first == '+') ++first;
  double value = 0.0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (first == last || end != last || error != std::errc() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// m; a joint farther from the file's origin is no capture's (a wrong unit, a damaged row).
constexpr double kMaxCoordinate = 1000.0;
// Hz; a TRC DataRate or CameraRate above is no capture's.
constexpr double kMaxTrcRate = 100000.0;

std::string shortLine(std::string_view text) {
  return text.size() <= 120 ? std::string(text) : std::string(text.substr(0, 117)) + "...";
}

// The columns of each source joint's values, -1 where there is none.
struct JointColumns {
  int x = -1, y = -1, z = -1, confidence = -1;
};

std::string substituted(const std::string& pattern, const std::string& joint) {
  std::string name = pattern;
  const size_t at = name.find("{joint}");
  if (at != std::string::npos) name.replace(at, 7, joint);
  return name;
}

// A TRC file's header: marker names, units, the line of the first data row.
struct TrcHeader {
  std::vector<std::string> markers;
  double metres_per_unit = 1.0;
  size_t data_start = 0;  // index into the lines
};

TrcHeader readTrcHeader(const std::vector<Line>& lines, size_t start, const std::string& origin) {
  const auto fail = [&](size_t index, const std::string& cause) -> RecordingError {
    const int number = index < lines.size() ? lines[index].number : 0;
    return RecordingError(origin + ":" + std::to_string(number) + ": " + cause +
                          " (a TRC file starts: PathFileType, a line of header names, their "
                          "values with Units, Frame# Time and the marker names, X1 Y1 Z1 ...)");
  };
  const auto cells = [&](size_t index) {
    const std::string_view text = lines[index].text;
    return splitCells(text, text.find('\t') != std::string_view::npos ? Separator::kTab : Separator::kSpaces);
  };
  if (lines.size() < start + 5) throw fail(lines.size(), "the file ends within the TRC header");
  if (lines[start].text.rfind("PathFileType", 0) != 0) throw fail(start, "no PathFileType line");
  const auto names = cells(start + 1), values = cells(start + 2);
  TrcHeader header;
  int marker_count = -1;
  bool has_units = false;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string_view value = i < values.size() ? values[i] : std::string_view();
    if (names[i] == "Units") {
      if (value == "mm") header.metres_per_unit = 0.001;
      else if (value == "cm") header.metres_per_unit = 0.01;
      else if (value == "m") header.metres_per_unit = 1.0;
      else throw fail(start + 2, "Units " + quoted(value) + " is not mm, cm or m");
      has_units = true;
    } else if (names[i] == "DataRate" || names[i] == "CameraRate" || names[i] == "OrigDataRate") {
      const std::optional<double> rate = numberIn(value);
      if (!rate || !(*rate > 0.0) || *rate > kMaxTrcRate) {
        throw fail(start + 2, std::string(names[i]) + " " + quoted(value) +
                                  " is not a rate in (0, 100000] Hz");
      }
    } else if (names[i] == "NumFrames" || names[i] == "OrigNumFrames") {
      const std::optional<double> count = numberIn(value);
      if (!count || *count < 0 || *count > 1e9 || *count != std::floor(*count)) {
        throw fail(start + 2, std::string(names[i]) + " " + quoted(value) + " is not a frame count (0..1e9)");
      }
    } else if (names[i] == "NumMarkers") {
      const std::optional<double> count = numberIn(value);
      if (!count || *count < 1 || *count != std::floor(*count)) throw fail(start + 2, "NumMarkers " + quoted(value) + " is not a count");
      marker_count = static_cast<int>(*count);
    }
  }
  if (!has_units) throw fail(start + 1, "no Units in the header");
  // The marker names line: Frame#, Time, then each name over its three columns.
  const std::string_view names_text = lines[start + 3].text;
  const auto marker_cells = splitCells(names_text, names_text.find('\t') != std::string_view::npos ? Separator::kTab : Separator::kSpaces);
  if (marker_cells.size() < 3 || marker_cells[0] != "Frame#") throw fail(start + 3, "no Frame# Time line of marker names");
  const bool tabbed = names_text.find('\t') != std::string_view::npos;
  for (size_t i = 2; i < marker_cells.size(); i += tabbed ? 3 : 1) {
    if (!marker_cells[i].empty()) header.markers.emplace_back(marker_cells[i]);
    if (marker_count >= 0 && static_cast<int>(header.markers.size()) == marker_count) break;
  }
  if (marker_count >= 0 && static_cast<int>(header.markers.size()) != marker_count) {
    throw fail(start + 3, "names " + std::to_string(header.markers.size()) + " markers, NumMarkers says " + std::to_string(marker_count));
  }
  header.data_start = start + 5;  // after the X1 Y1 Z1 line
  return header;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// A row read, before its stamp.
struct ParsedRow {
  int line = 0;
  int index = 0;  // among the data rows, from 0
  std::optional<double> time;  // the timestamp cell (ticks)
  core::Skeleton skeleton;
};

}  // namespace

std::string badRowKindName(BadRowKind kind) {
  switch (kind) {
    case BadRowKind::kColumnCount: return "wrong column count";
    case BadRowKind::kBadValue: return "bad value";
    case BadRowKind::kTimeBackwards: return "time backwards";
  }
  return "?";
}

Recording parseRecording(const ImportFormat& format, const std::string& text,
                         const std::string& origin, const RecordingTiming& timing) {
  Recording recording;
  recording.input = origin;
  const std::vector<Line> lines = splitLines(text);
  size_t next = std::min<size_t>(format.skip_lines, lines.size());

  // Source joint names and the joint map over them.
  core::JointMap map;
  double metres_per_unit = format.metres_per_unit;
  Separator separator = format.separator;
  std::vector<std::string> header;
  int header_line = 0;
  if (format.kind == RecordingKind::kTrc) {
    const TrcHeader trc = readTrcHeader(lines, next, origin);
    if (format.units_from_file) metres_per_unit = trc.metres_per_unit;
    map = resolveJointMap(format.joint_map, trc.markers, origin + " (its markers)");
    next = trc.data_start;
    // Tab-separated, but a file without tabs is split on spaces (its first row decides).
    size_t first_row = next;
    while (first_row < lines.size() && isBlank(lines[first_row].text)) ++first_row;
    if (first_row < lines.size() && lines[first_row].text.find('\t') == std::string_view::npos) {
      separator = Separator::kSpaces;
    }
  } else {
    map = resolveJointMap(format.joint_map);
  }
  if (format.header_row) {
    while (next < lines.size() && isBlank(lines[next].text)) ++next;
    if (next >= lines.size()) throw RecordingError(origin + ": no header row (after " + std::to_string(format.skip_lines) + " skipped lines)");
    for (const std::string_view cell : splitCells(lines[next].text, separator)) header.emplace_back(trimmed(cell));
    header_line = lines[next].number;
    ++next;
  }
  const auto headerColumn = [&](const std::string& name) {
    const auto found = std::find(header.begin(), header.end(), name);
    if (found == header.end()) {
      throw RecordingError(origin + ":" + std::to_string(header_line) + ": the header row has no column " +
                           quoted(name) + " (format " + format.path + ")");
    }
    return static_cast<int>(found - header.begin());
  };

  // Every source joint's columns.
  std::vector<JointColumns> columns(map.source_joints.size());
  int last_column = -1;
  for (size_t source = 0; source < columns.size(); ++source) {
    JointColumns& c = columns[source];
    if (format.layout == ColumnLayout::kStride) {
      const int base = format.first_column + static_cast<int>(source) * format.stride;
      c.x = base + format.x_offset;
      c.y = base + format.y_offset;
      c.z = base + format.z_offset;
      if (format.confidence_offset >= 0) c.confidence = base + format.confidence_offset;
    } else {
      const std::string& name = map.source_joints[source];
      c.x = headerColumn(substituted(format.x_name, name));
      c.y = headerColumn(substituted(format.y_name, name));
      c.z = headerColumn(substituted(format.z_name, name));
      if (!format.confidence_name.empty()) c.confidence = headerColumn(substituted(format.confidence_name, name));
    }
    last_column = std::max({last_column, c.x, c.y, c.z, c.confidence});
  }
  int timestamp_column = format.timestamp_column;
  if (!format.timestamp_name.empty()) timestamp_column = headerColumn(format.timestamp_name);
  last_column = std::max(last_column, timestamp_column);
  const size_t expected_cells = format.column_count > 0 ? format.column_count
                                : !header.empty()       ? header.size()
                                                        : static_cast<size_t>(last_column + 1);
  if (static_cast<int>(expected_cells) <= last_column) {
    throw RecordingError(format.path + ": column_count " + std::to_string(expected_cells) +
                         " leaves out column " + std::to_string(last_column) + " that the layout uses");
  }

  const bool use_timestamps = !(timing.duration > 0.0) && !(timing.rate > 0.0) && timestamp_column >= 0;
  if (!(timing.duration > 0.0) && !(timing.rate > 0.0) && !use_timestamps && !(format.rate > 0.0)) {
    throw RecordingError(origin + ": the format " + format.path +
                         " gives neither a timestamp column nor a rate: give --rate HZ or --duration S");
  }

  // The rows.
  std::vector<ParsedRow> rows;
  std::vector<Eigen::Vector3d> positions(map.source_joints.size());
  std::vector<double> confidences(map.source_joints.size());
  const auto untracked = [&](std::string_view cell) {
    return std::find(format.untracked_cells.begin(), format.untracked_cells.end(), cell) != format.untracked_cells.end();
  };
  for (; next < lines.size(); ++next) {
    const Line& line = lines[next];
    if (isBlank(line.text)) continue;
    const int index = recording.data_rows++;
    if (recording.first_data_line == 0) recording.first_data_line = line.number;
    std::vector<std::string_view> cells = splitCells(line.text, separator);
    while (cells.size() > expected_cells && cells.back().empty()) cells.pop_back();  // trailing separators
    const auto bad = [&](BadRowKind kind, const std::string& problem) {
      recording.bad_rows.push_back({line.number, kind, problem, std::string(line.text)});
    };
    if (cells.size() != expected_cells) {
      bad(BadRowKind::kColumnCount, "has " + std::to_string(cells.size()) + " cells, expected " + std::to_string(expected_cells));
      continue;
    }
    std::string problem;
    const auto cellName = [&](int column) {
      return "column " + std::to_string(column + 1) + (header.empty() ? std::string() : " (" + header[column] + ")");
    };
    // The value of a cell: a number, nullopt for an untracked cell; sets `problem` otherwise.
    const auto value = [&](int column) -> std::optional<double> {
      const std::string_view cell = cells[column];
      if (untracked(cell)) return std::nullopt;
      const std::optional<double> number = numberIn(cell);
      if (!number && problem.empty()) problem = cellName(column) + " " + quoted(cell) + " is not a finite number";
      return number;
    };
    ParsedRow row;
    row.line = line.number;
    row.index = index;
    for (size_t source = 0; source < columns.size() && problem.empty(); ++source) {
      const JointColumns& c = columns[source];
      const std::optional<double> x = value(c.x), y = value(c.y), z = value(c.z);
      double confidence = x && y && z ? 1.0 : 0.0;
      if (c.confidence >= 0) {
        const std::optional<double> state = value(c.confidence);
        if (!state) {
          confidence = 0.0;
        } else if (!format.confidence_values.empty()) {
          const auto found = format.confidence_values.find(*state);
          if (found == format.confidence_values.end()) {
            if (problem.empty()) problem = cellName(c.confidence) + " " + quoted(cells[c.confidence]) + " is not one of the confidence_values";
          } else {
            confidence = std::min(confidence, found->second);
          }
        } else {
          confidence = std::min(confidence, std::clamp(*state, 0.0, 1.0));
        }
      }
      Eigen::Vector3d file_position(x.value_or(0.0), y.value_or(0.0), z.value_or(0.0));
      for (int axis = 0; axis < 3 && problem.empty(); ++axis) {
        if (std::abs(metres_per_unit * file_position[axis]) > kMaxCoordinate) {
          const int column = axis == 0 ? c.x : axis == 1 ? c.y : c.z;
          problem = cellName(column) + " " + quoted(cells[column]) + " is " +
                    std::to_string(metres_per_unit * file_position[axis]) +
                    " m from the origin, beyond the 1000 m of any capture (a unit or a damaged row?)";
        }
      }
      if (format.untracked_when_zero && file_position.isZero(0.0)) confidence = 0.0;
      positions[source] = format.axes * (metres_per_unit * file_position);
      confidences[source] = confidence;
    }
    if (problem.empty() && use_timestamps) {
      const std::string_view cell = cells[timestamp_column];
      row.time = numberIn(cell);
      if (!row.time) problem = cellName(timestamp_column) + " (the timestamp) " + quoted(cell) + " is not a finite number";
    }
    if (!problem.empty()) {
      bad(BadRowKind::kBadValue, problem);
      continue;
    }
    row.skeleton = core::applyJointMap(map, positions, confidences);
    rows.push_back(std::move(row));
  }

  // The stamps.
  const int n = recording.data_rows;
  std::vector<double> steps;
  std::optional<double> first_time, previous_time;
  if (timing.duration > 0.0) {
    recording.timing = "the " + std::to_string(n) + " rows evenly over --duration " + core::numberText(timing.duration) + " s";
  } else if (timing.rate > 0.0) {
    recording.timing = "--rate " + core::numberText(timing.rate) + " Hz";
  } else if (use_timestamps) {
    recording.timing = "the timestamps of column " + std::to_string(timestamp_column + 1) +
                       (header.empty() ? std::string() : " (" + header[timestamp_column] + ")");
  } else {
    recording.timing = "the format's rate " + core::numberText(format.rate) + " Hz";
  }
  for (ParsedRow& row : rows) {
    ImportedFrame frame;
    frame.line = row.line;
    frame.skeleton = row.skeleton;
    if (timing.duration > 0.0) {
      frame.stamp = timing.start + (n > 1 ? row.index * timing.duration / (n - 1) : 0.0);
    } else if (timing.rate > 0.0) {
      frame.stamp = timing.start + row.index / timing.rate;
    } else if (use_timestamps) {
      const double time = *row.time;
      if (previous_time && !(time > *previous_time)) {
        recording.bad_rows.push_back({row.line, BadRowKind::kTimeBackwards,
                                      "timestamp " + core::numberText(time, 12) + " is not after the previous row's " +
                                          core::numberText(*previous_time, 12),
                                      std::string(lines[row.line - 1].text)});
        continue;
      }
      if (!first_time) first_time = time;
      if (previous_time) steps.push_back((time - *previous_time) * format.seconds_per_tick);
      previous_time = time;
      frame.stamp = timing.start + (time - *first_time) * format.seconds_per_tick;
    } else {
      frame.stamp = timing.start + row.index / format.rate;
    }
    recording.frames.push_back(std::move(frame));
  }
  std::sort(recording.bad_rows.begin(), recording.bad_rows.end(),
            [](const BadRow& a, const BadRow& b) { return a.line < b.line; });
  if (steps.size() >= 2) {
    const double expected = median(steps);
    for (size_t i = 1; i < recording.frames.size(); ++i) {
      const double step = recording.frames[i].stamp - recording.frames[i - 1].stamp;
      if (step > format.gap_factor * expected) recording.gaps.push_back({recording.frames[i].line, step, expected});
    }
  }
  for (const ImportedFrame& frame : recording.frames) {
    const int valid = frame.skeleton.validJointCount();
    if (valid == 0) ++recording.rows_without_skeleton;
    for (int joint = 0; joint < kJointCount; ++joint) recording.joint_frames[joint] += frame.skeleton.isValid(joint) ? 1 : 0;
  }
  return recording;
}

Recording readRecording(const ImportFormat& format, const std::string& input, const RecordingTiming& timing) {
  std::ifstream file(input, std::ios::binary);
  if (!file) throw RecordingError(input + ": cannot open the recording");
  std::ostringstream text;
  text << file.rdbuf();
  return parseRecording(format, text.str(), input, timing);
}

std::string Recording::summary(size_t quoted_rows) const {
  std::ostringstream out;
  out << input << ": " << data_rows << " rows";
  if (data_rows > 0) out << " from line " << first_data_line;
  out << ", " << frames.size() << " imported (stamped by " << timing << ")";
  if (!frames.empty()) {
    out << ", " << core::numberText(frames.front().stamp, 9) << " .. " << core::numberText(frames.back().stamp, 9) << " s";
  }
  out << "\n";
  if (bad_rows.empty()) {
    out << "bad rows: none\n";
  } else {
    std::array<int, 3> counts{};
    for (const BadRow& row : bad_rows) ++counts[static_cast<int>(row.kind)];
    out << "bad rows: " << bad_rows.size() << " dropped (" << counts[0] << " " << badRowKindName(BadRowKind::kColumnCount)
        << ", " << counts[1] << " " << badRowKindName(BadRowKind::kBadValue) << ", " << counts[2] << " "
        << badRowKindName(BadRowKind::kTimeBackwards) << "); the other rows keep their own stamps\n";
    for (size_t i = 0; i < bad_rows.size() && i < quoted_rows; ++i) {
      out << "  line " << bad_rows[i].line << ": " << badRowKindName(bad_rows[i].kind) << ": " << bad_rows[i].problem
          << ": \"" << shortLine(bad_rows[i].text) << "\"\n";
    }
    if (bad_rows.size() > quoted_rows) {
      out << "  and " << bad_rows.size() - quoted_rows << " more, lines";
      for (size_t i = quoted_rows; i < bad_rows.size() && i < quoted_rows + 20; ++i) out << " " << bad_rows[i].line;
      if (bad_rows.size() > quoted_rows + 20) out << " ...";
      out << "\n";
    }
  }
  if (!gaps.empty()) {
    out << "gaps in time: " << gaps.size() << " (rows kept at their own stamps)";
    for (size_t i = 0; i < gaps.size() && i < 5; ++i) {
      out << (i == 0 ? ": " : ", ") << "before line " << gaps[i].line << " " << core::numberText(gaps[i].step, 4)
          << " s (median step " << core::numberText(gaps[i].expected, 4) << " s)";
    }
    if (gaps.size() > 5) out << ", ...";
    out << "\n";
  }
  if (rows_without_skeleton > 0) {
    out << "rows without any tracked joint: " << rows_without_skeleton << " (written without a skeleton)\n";
  }
  std::string never;
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (joint_frames[joint] == 0) never += (never.empty() ? "" : ", ") + core::jointName(joint);
  }
  if (!never.empty() && !frames.empty()) out << "joints never given (confidence 0 throughout): " << never << "\n";
  return out.str();
}

}  // namespace skeleton_fusion::import
