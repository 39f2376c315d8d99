#include "skeleton_fusion/eval/evaluation_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <locale>
#include <sstream>

namespace skeleton_fusion::eval {

namespace {
constexpr double kMillimetresPerMetre = 1000.0;

// A stream that writes "1.5" whatever the process's locale.
std::ostringstream classicStream() {
  std::ostringstream stream;
  stream.imbue(std::locale::classic());
  return stream;
}

// Shortest faithful-enough form for scripts (10 significant digits); `missing` for NaN/inf.
std::string number(double value, const std::string& missing) {
  if (!std::isfinite(value)) return missing;
  std::ostringstream stream = classicStream();
  stream << std::setprecision(10) << value;
  return stream.str();
}

// "50", "100", ... from kErrorThresholds.
std::string thresholdMillimetres(size_t level) {
  return std::to_string(std::lround(kErrorThresholds[level] * kMillimetresPerMetre));
}

std::string jsonString(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': quoted += "\\\""; break;
      case '\\': quoted += "\\\\"; break;
      case '\b': quoted += "\\b"; break;
      case '\f': quoted += "\\f"; break;
      case '\n': quoted += "\\n"; break;
      case '\r': quoted += "\\r"; break;
      case '\t': quoted += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          static const char kHex[] = "0123456789abcdef";
          quoted += "\\u00";
          quoted += kHex[(c >> 4) & 0xf];
          quoted += kHex[c & 0xf];
        } else {
          quoted += c;  // UTF-8 bytes pass through
        }
    }
  }
  return quoted + "\"";
}

std::string jsonNumber(double value) { return number(value, "null"); }

// The keys shared by a row and its joints, without braces.
std::string jsonFigures(const AccuracyFigures& figures) {
  std::string json = "\"within_mm\": {";
  for (size_t level = 0; level < kErrorThresholds.size(); ++level) {
    if (level > 0) json += ", ";
    json += "\"" + thresholdMillimetres(level) + "\": " + jsonNumber(figures.within[level]);
  }
  json += "}";
  json += ", \"mpjpe_mm\": " + jsonNumber(figures.mpjpe * kMillimetresPerMetre);
  json += ", \"median_mm\": " + jsonNumber(figures.median * kMillimetresPerMetre);
  json += ", \"p95_mm\": " + jsonNumber(figures.p95 * kMillimetresPerMetre);
  json += ", \"max_mm\": " + jsonNumber(figures.max * kMillimetresPerMetre);
  json += ", \"swaps\": " + std::to_string(figures.swaps);
  json += ", \"jitter\": " + jsonNumber(figures.jitter);
  json += ", \"bone_std_mm\": " + jsonNumber(figures.bone_std * kMillimetresPerMetre);
  json += ", \"count\": " + std::to_string(figures.count);
  json += ", \"misses\": " + std::to_string(figures.misses);
  return json;
}

std::string jsonCommon(const std::optional<CommonJointsFigures>& common) {
  if (!common) return "null";
  return "{\"reference\": " + jsonString(common->reference) +
         ", \"frames\": " + std::to_string(common->frames) +
         ", \"count\": " + std::to_string(common->count) +
         ", \"mpjpe_mm\": " + jsonNumber(common->mpjpe * kMillimetresPerMetre) +
         ", \"reference_mpjpe_mm\": " + jsonNumber(common->reference_mpjpe * kMillimetresPerMetre) +
         "}";
}

std::string jsonLabelling(const std::optional<LabellingRecovery>& labelling) {
  if (!labelling) return "null";
  std::string durations;
  for (double duration : labelling->durations) {
    durations += (durations.empty() ? "" : ", ") + jsonNumber(duration);
  }
  return "{\"swapped_frames\": " + std::to_string(labelling->swapped_frames) +
         ", \"swapped_with_correct_sensor\": " +
         std::to_string(labelling->swapped_with_correct_sensor) +
         ", \"episodes\": " + std::to_string(labelling->durations.size()) +
         ", \"unresolved\": " + std::to_string(labelling->unresolved) +
         ", \"median_s\": " + jsonNumber(labelling->median()) +
         ", \"max_s\": " + jsonNumber(labelling->max()) +
         ", \"durations_s\": [" + durations + "]}";
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string csvLine(const std::string& name, const std::string& joint,
                    const AccuracyFigures& figures) {
  const auto field = [](double value) { return number(value, ""); };
  std::string line = csvField(name) + "," + joint;
  for (double fraction : figures.within) line += "," + field(fraction);
  line += "," + field(figures.mpjpe * kMillimetresPerMetre);
  line += "," + field(figures.median * kMillimetresPerMetre);
  line += "," + field(figures.p95 * kMillimetresPerMetre);
  line += "," + field(figures.max * kMillimetresPerMetre);
  line += "," + std::to_string(figures.swaps);
  line += "," + field(figures.jitter);
  line += "," + field(figures.bone_std * kMillimetresPerMetre);
  line += "," + std::to_string(figures.count);
  line += "," + std::to_string(figures.misses);
  return line + "\n";
}

// `decimals` decimals, right-aligned in `width`; "-" without data.
std::string tableCell(double value, int width, int decimals = 1) {
  std::ostringstream stream = classicStream();
  stream << std::setw(width);
  if (std::isfinite(value)) {
    stream << std::fixed << std::setprecision(decimals) << value;
  } else {
    stream << "-";
  }
  return stream.str();
}

std::string tableCell(const std::string& text, int width) {
  std::ostringstream stream;
  stream << std::setw(width) << text;
  return stream.str();
}
}  // namespace

std::string reportTable(const std::vector<ReportRow>& rows) {
  std::vector<std::string> headers;
  for (size_t level = 0; level < kErrorThresholds.size(); ++level) {
    headers.push_back("<=" + thresholdMillimetres(level) + "mm%");
  }
  for (const char* header : {"missed%", "mpjpe_mm", "common_mm", "ref_common_mm", "median_mm",
                             "p95_mm", "max_mm", "swaps", "relabel_n", "relabel_med_s",
                             "relabel_max_s", "jitter_m/s2", "bone_std_mm"}) {
    headers.push_back(header);
  }
  // Control characters would break the alignment (and the terminal): shown as spaces.
  std::vector<std::string> names;
  size_t name_width = 4;
  for (const ReportRow& row : rows) {
    std::string name = row.name;
    std::replace_if(name.begin(), name.end(),
                    [](char c) { return static_cast<unsigned char>(c) < 0x20; }, ' ');
    name_width = std::max(name_width, name.size());
    names.push_back(name);
  }

  std::ostringstream table;
  table << std::left << std::setw(static_cast<int>(name_width)) << "name" << std::right;
  for (const std::string& header : headers) {
    table << "  " << tableCell(header, static_cast<int>(std::max<size_t>(header.size(), 6)));
  }
  table << "\n";
  for (size_t index = 0; index < rows.size(); ++index) {
    const AccuracyFigures& figures = rows[index].summary.overall;
    std::vector<std::string> cells;
    size_t column = 0;
    const auto width = [&headers, &column]() {
      return static_cast<int>(std::max<size_t>(headers[column++].size(), 6));
    };
    const ReportRow& row = rows[index];
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    for (double fraction : figures.within) cells.push_back(tableCell(100.0 * fraction, width()));
    const double missed = figures.count > 0 ? static_cast<double>(figures.misses) /
                                                  static_cast<double>(figures.count)
                                            : kNaN;
    cells.push_back(tableCell(100.0 * missed, width()));
    const double common = row.common ? row.common->mpjpe : kNaN;
    const double reference_common = row.common ? row.common->reference_mpjpe : kNaN;
    for (double metres : {figures.mpjpe, common, reference_common, figures.median, figures.p95,
                          figures.max}) {
      cells.push_back(tableCell(metres * kMillimetresPerMetre, width()));
    }
    cells.push_back(tableCell(std::to_string(figures.swaps), width()));
    cells.push_back(tableCell(row.labelling ? std::to_string(row.labelling->durations.size()) : "-",
                              width()));
    cells.push_back(tableCell(row.labelling ? row.labelling->median() : kNaN, width(), 2));
    cells.push_back(tableCell(row.labelling ? row.labelling->max() : kNaN, width(), 2));
    cells.push_back(tableCell(figures.jitter, width()));
    cells.push_back(tableCell(figures.bone_std * kMillimetresPerMetre, width()));

    table << std::left << std::setw(static_cast<int>(name_width)) << names[index] << std::right;
    for (const std::string& cell : cells) table << "  " << cell;
    table << "\n";
  }
  return table.str();
}

std::string reportJson(const std::vector<ReportRow>& rows, double latency_s, long frames) {
  std::string json = "{\"rows\": [";
  for (size_t index = 0; index < rows.size(); ++index) {
    const AccuracySummary& summary = rows[index].summary;
    if (index > 0) json += ", ";
    json += "{\"name\": " + jsonString(rows[index].name) + ", " + jsonFigures(summary.overall);
    json += ", \"per_joint\": {";
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      if (joint > 0) json += ", ";
      json += jsonString(core::jointName(joint)) + ": {" +
              jsonFigures(summary.per_joint[joint]) + "}";
    }
    json += "}, \"common\": " + jsonCommon(rows[index].common);
    json += ", \"labelling\": " + jsonLabelling(rows[index].labelling) + "}";
  }
  json += "], \"latency_s\": " + jsonNumber(latency_s);
  json += ", \"frames\": " + std::to_string(frames) + "}";
  return json;
}

std::string reportCsv(const std::vector<ReportRow>& rows) {
  std::string csv = "name,joint";
  for (size_t level = 0; level < kErrorThresholds.size(); ++level) {
    csv += ",within_" + thresholdMillimetres(level);
  }
  csv += ",mpjpe_mm,median_mm,p95_mm,max_mm,swaps,jitter,bone_std_mm,count,misses\n";
  for (const ReportRow& row : rows) {
    csv += csvLine(row.name, "all", row.summary.overall);
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      csv += csvLine(row.name, core::jointName(joint), row.summary.per_joint[joint]);
    }
  }
  return csv;
}

}  // namespace skeleton_fusion::eval
