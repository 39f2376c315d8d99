#include "skeleton_fusion/eval/evaluation_report.h"

#include "skeleton_fusion/eval/json_text.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <locale>
#include <sstream>
#include <utility>

#include <Eigen/Geometry>

namespace skeleton_fusion::eval {

namespace {
constexpr double kMillimetresPerMetre = 1000.0;

// A stream that writes "1.5" whatever the process's locale.
std::ostringstream classicStream() {
  std::ostringstream stream;
  stream.imbue(std::locale::classic());
  return stream;
}

// "50", "100", ... from kErrorThresholds.
std::string thresholdMillimetres(size_t level) {
  return std::to_string(std::lround(kErrorThresholds[level] * kMillimetresPerMetre));
}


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

std::string jsonTracking(const TrackingFigures& tracking) {
  return "{\"frames\": " + std::to_string(tracking.frames) +
         ", \"truth_count\": " + std::to_string(tracking.truth_count) +
         ", \"estimate_count\": " + std::to_string(tracking.estimate_count) +
         ", \"matches\": " + std::to_string(tracking.matches) +
         ", \"misses\": " + std::to_string(tracking.misses) +
         ", \"false_positives\": " + std::to_string(tracking.false_positives) +
         ", \"id_switches\": " + std::to_string(tracking.id_switches) +
         ", \"fragmentations\": " + std::to_string(tracking.fragmentations) +
         ", \"tracks\": " + std::to_string(tracking.tracks) +
         ", \"false_tracks\": " + std::to_string(tracking.false_tracks) +
         ", \"id_true_positives\": " + std::to_string(tracking.id_true_positives) +
         ", \"mota\": " + jsonNumber(tracking.mota) +
         ", \"motp_mm\": " + jsonNumber(tracking.motp * kMillimetresPerMetre) +
         ", \"idf1\": " + jsonNumber(tracking.idf1) + ", \"idp\": " + jsonNumber(tracking.idp) +
         ", \"idr\": " + jsonNumber(tracking.idr) + "}";
}

std::string jsonPersonTracking(const std::optional<PersonTracking>& tracking) {
  if (!tracking) return "null";
  return "{\"present\": " + std::to_string(tracking->present) +
         ", \"matched\": " + std::to_string(tracking->matched) +
         ", \"missed\": " + std::to_string(tracking->missed) +
         ", \"id_switches\": " + std::to_string(tracking->id_switches) +
         ", \"fragmentations\": " + std::to_string(tracking->fragmentations) +
         ", \"identity\": " +
         (tracking->identity < 0 ? std::string("null") : std::to_string(tracking->identity)) +
         ", \"identity_frames\": " + std::to_string(tracking->identity_frames) + "}";
}

std::string jsonPeople(const std::vector<PersonReport>& people) {
  std::string json = "[";
  for (size_t index = 0; index < people.size(); ++index) {
    const PersonReport& person = people[index];
    if (index > 0) json += ", ";
    json += "{\"person\": " + std::to_string(person.person) + ", " +
            jsonFigures(person.summary.overall) + ", \"common\": " + jsonCommon(person.common) +
            ", \"labelling\": " + jsonLabelling(person.labelling) +
            ", \"tracking\": " + jsonPersonTracking(person.tracking) + "}";
  }
  return json + "]";
}

// "head-neck": a bone by its two joints' names.
std::string boneName(size_t bone) {
  const auto& ends = core::skeletonBones()[bone];
  return core::jointName(ends[0]) + "-" + core::jointName(ends[1]);
}

std::string jsonTruthFree(const TruthFreeFigures& figures) {
  const SteadinessFigures& steadiness = figures.steadiness;
  std::string json = "{\"frames\": " + std::to_string(figures.frames) +
                     ", \"skeleton_frames\": " + std::to_string(figures.skeleton_frames) +
                     ", \"jitter\": " + jsonNumber(steadiness.jitter) +
                     ", \"jitter_samples\": " + std::to_string(steadiness.jitter_samples) +
                     ", \"bone_std_mm\": " +
                     jsonNumber(steadiness.mean_bone_std * kMillimetresPerMetre) + ", \"bones\": {";
  for (size_t bone = 0; bone < steadiness.bone_std.size(); ++bone) {
    if (bone > 0) json += ", ";
    json += jsonString(boneName(bone)) +
            ": {\"mean_mm\": " + jsonNumber(steadiness.bone_mean[bone] * kMillimetresPerMetre) +
            ", \"std_mm\": " + jsonNumber(steadiness.bone_std[bone] * kMillimetresPerMetre) +
            ", \"count\": " + std::to_string(steadiness.bone_count[bone]) + "}";
  }
  json += "}, \"to_sensors\": {";
  for (size_t sensor = 0; sensor < figures.to_sensors.size(); ++sensor) {
    const SensorDistance& distance = figures.to_sensors[sensor];
    if (sensor > 0) json += ", ";
    json += jsonString(distance.sensor) +
            ": {\"median_mm\": " + jsonNumber(distance.median * kMillimetresPerMetre) +
            ", \"count\": " + std::to_string(distance.count) + "}";
  }
  return json + "}}";
}

std::string jsonVector(const Eigen::Vector3d& vector, double scale) {
  return "[" + jsonNumber(scale * vector.x()) + ", " + jsonNumber(scale * vector.y()) + ", " +
         jsonNumber(scale * vector.z()) + "]";
}

std::string jsonAlignment(const std::optional<AlignmentReport>& report) {
  if (!report) return "null";
  const RigidFit& fit = report->alignment.fit;
  const Eigen::Quaterniond rotation(fit.transform.rotation());
  constexpr double kDegreesPerRadian = 180.0 / M_PI;
  return "{\"reference_row\": " + jsonString(report->reference_row) +
         ", \"frames\": " + std::to_string(report->frames) +
         ", \"rounds\": " + std::to_string(report->rounds) +
         ", \"mirrored\": " + (report->alignment.mirrored ? "true" : "false") +
         ", \"rotation_xyzw\": [" + jsonNumber(rotation.x()) + ", " + jsonNumber(rotation.y()) +
         ", " + jsonNumber(rotation.z()) + ", " + jsonNumber(rotation.w()) + "]" +
         ", \"rpy_deg\": " + jsonVector(rollPitchYaw(fit.transform.rotation()), kDegreesPerRadian) +
         ", \"translation_m\": " + jsonVector(fit.transform.translation(), 1.0) +
         ", \"rms_mm\": " + jsonNumber(fit.rms * kMillimetresPerMetre) +
         ", \"median_mm\": " + jsonNumber(fit.median * kMillimetresPerMetre) +
         ", \"rms_as_is_mm\": " + jsonNumber(report->alignment.rms_as_is * kMillimetresPerMetre) +
         ", \"rms_mirrored_mm\": " +
         jsonNumber(report->alignment.rms_mirrored * kMillimetresPerMetre) +
         ", \"relabelled_frames\": " + std::to_string(report->alignment.relabelled_frames) +
         ", \"pairs_used\": " + std::to_string(fit.pairs_used) +
         ", \"pairs_total\": " + std::to_string(fit.pairs_total) +
         ", \"fits\": " + std::to_string(fit.iterations) + "}";
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string csvLine(const std::string& name, const std::string& joint,
                    const AccuracyFigures& figures) {
  const auto field = [](double value) { return decimalText(value, ""); };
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

namespace {
// Control characters would break the alignment (and the terminal): shown as spaces.
std::string printableName(std::string name) {
  std::replace_if(name.begin(), name.end(),
                  [](char c) { return static_cast<unsigned char>(c) < 0x20; }, ' ');
  return name;
}

std::string personName(const std::string& row, int person) {
  return printableName(row) + " (person " + std::to_string(person) + ")";
}

// The people of the rows, in id order.
std::vector<int> peopleOf(const std::vector<ReportRow>& rows) {
  std::vector<int> people;
  for (const ReportRow& row : rows) {
    for (const PersonReport& person : row.people) people.push_back(person.person);
  }
  std::sort(people.begin(), people.end());
  people.erase(std::unique(people.begin(), people.end()), people.end());
  return people;
}

const PersonReport* findPerson(const ReportRow& row, int person) {
  for (const PersonReport& report : row.people) {
    if (report.person == person) return &report;
  }
  return nullptr;
}

// A table: header and lines of cells, the first column left-aligned to the longest name, the
// others right-aligned to their header (at least 6 wide).
class AlignedTable {
 public:
  explicit AlignedTable(std::vector<std::string> headers) : headers_(std::move(headers)) {}
  void add(const std::string& name, std::vector<std::string> cells) {
    lines_.push_back({name, std::move(cells)});
  }
  int width(size_t column) const {
    return static_cast<int>(std::max<size_t>(headers_[column].size(), 6));
  }
  std::string text() const {
    size_t name_width = 4;
    for (const auto& line : lines_) name_width = std::max(name_width, line.first.size());
    std::ostringstream table;
    table << std::left << std::setw(static_cast<int>(name_width)) << "name" << std::right;
    for (size_t column = 0; column < headers_.size(); ++column) {
      table << "  " << tableCell(headers_[column], width(column));
    }
    table << "\n";
    for (const auto& [name, cells] : lines_) {
      table << std::left << std::setw(static_cast<int>(name_width)) << name << std::right;
      for (const std::string& cell : cells) table << "  " << cell;
      table << "\n";
    }
    return table.str();
  }

 private:
  std::vector<std::string> headers_;
  std::vector<std::pair<std::string, std::vector<std::string>>> lines_;
};

// A row's (or one person's) accuracy cells, in reportTable's columns.
std::vector<std::string> accuracyCells(const AlignedTable& table, const AccuracySummary& summary,
                                       const std::optional<CommonJointsFigures>& common,
                                       const std::optional<LabellingRecovery>& labelling) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const AccuracyFigures& figures = summary.overall;
  std::vector<std::string> cells;
  const auto width = [&table, &cells]() { return table.width(cells.size()); };
  for (double fraction : figures.within) cells.push_back(tableCell(100.0 * fraction, width()));
  const double missed = figures.count > 0 ? static_cast<double>(figures.misses) /
                                                static_cast<double>(figures.count)
                                          : kNaN;
  cells.push_back(tableCell(100.0 * missed, width()));
  const double common_mpjpe = common ? common->mpjpe : kNaN;
  const double reference_common = common ? common->reference_mpjpe : kNaN;
  for (double metres : {figures.mpjpe, common_mpjpe, reference_common, figures.median,
                        figures.p95, figures.max}) {
    cells.push_back(tableCell(metres * kMillimetresPerMetre, width()));
  }
  cells.push_back(tableCell(std::to_string(figures.swaps), width()));
  cells.push_back(tableCell(labelling ? std::to_string(labelling->durations.size()) : "-", width()));
  cells.push_back(tableCell(labelling ? labelling->median() : kNaN, width(), 2));
  cells.push_back(tableCell(labelling ? labelling->max() : kNaN, width(), 2));
  cells.push_back(tableCell(figures.jitter, width()));
  cells.push_back(tableCell(figures.bone_std * kMillimetresPerMetre, width()));
  return cells;
}

double percentOf(long part, long whole) {
  return whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole)
                   : std::numeric_limits<double>::quiet_NaN();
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
  AlignedTable table(headers);
  for (const ReportRow& row : rows) {
    table.add(printableName(row.name), accuracyCells(table, row.summary, row.common, row.labelling));
  }
  for (const int person : peopleOf(rows)) {
    for (const ReportRow& row : rows) {
      if (const PersonReport* report = findPerson(row, person)) {
        table.add(personName(row.name, person),
                  accuracyCells(table, report->summary, report->common, report->labelling));
      }
    }
  }
  return table.text();
}

std::string trackingTable(const std::vector<ReportRow>& rows) {
  AlignedTable table({"frames", "people", "matched", "missed%", "false_pos", "tracks",
                      "false_tracks", "id_switches", "fragments", "mota%", "motp_mm", "idf1%",
                      "idp%", "idr%", "identity"});
  bool any = false;
  for (const ReportRow& row : rows) {
    if (!row.tracking) continue;
    any = true;
    const TrackingFigures& t = *row.tracking;
    std::vector<std::string> cells;
    const auto width = [&table, &cells]() { return table.width(cells.size()); };
    for (long count : {t.frames, t.truth_count, t.matches}) {
      cells.push_back(tableCell(std::to_string(count), width()));
    }
    cells.push_back(tableCell(percentOf(t.misses, t.truth_count), width()));
    for (long count : {t.false_positives, t.tracks, t.false_tracks, t.id_switches,
                       t.fragmentations}) {
      cells.push_back(tableCell(std::to_string(count), width()));
    }
    cells.push_back(tableCell(100.0 * t.mota, width()));
    cells.push_back(tableCell(t.motp * kMillimetresPerMetre, width()));
    for (double fraction : {t.idf1, t.idp, t.idr}) {
      cells.push_back(tableCell(100.0 * fraction, width()));
    }
    cells.push_back(tableCell("-", width()));
    table.add(printableName(row.name), cells);
  }
  if (!any) return "";
  for (const int person : peopleOf(rows)) {
    for (const ReportRow& row : rows) {
      const PersonReport* report = findPerson(row, person);
      if (!report || !report->tracking) continue;
      const PersonTracking& t = *report->tracking;
      std::vector<std::string> cells;
      const auto width = [&table, &cells]() { return table.width(cells.size()); };
      cells.push_back(tableCell("-", width()));
      for (long count : {t.present, t.matched}) {
        cells.push_back(tableCell(std::to_string(count), width()));
      }
      cells.push_back(tableCell(percentOf(t.missed, t.present), width()));
      for (int skipped = 0; skipped < 3; ++skipped) cells.push_back(tableCell("-", width()));
      for (long count : {t.id_switches, t.fragmentations}) {
        cells.push_back(tableCell(std::to_string(count), width()));
      }
      for (int skipped = 0; skipped < 5; ++skipped) cells.push_back(tableCell("-", width()));
      cells.push_back(tableCell(t.identity < 0 ? std::string("-") : std::to_string(t.identity),
                                width()));
      table.add(personName(row.name, person), cells);
    }
  }
  return table.text();
}

std::string truthFreeTable(const std::vector<ReportRow>& rows, bool per_bone) {
  std::vector<std::string> sensors;
  for (const ReportRow& row : rows) {
    if (!row.truth_free) continue;
    for (const SensorDistance& distance : row.truth_free->to_sensors) {
      if (std::find(sensors.begin(), sensors.end(), distance.sensor) == sensors.end()) {
        sensors.push_back(distance.sensor);
      }
    }
  }
  std::vector<std::string> headers = {"frames", "with_skeleton", "jitter_m/s2", "bone_std_mm"};
  for (const std::string& sensor : sensors) headers.push_back("to_" + printableName(sensor) + "_mm");
  AlignedTable table(headers);
  std::vector<std::string> bone_headers;
  for (size_t bone = 0; bone < core::skeletonBones().size(); ++bone) {
    bone_headers.push_back(boneName(bone));
  }
  AlignedTable bones(bone_headers);
  bool any = false;
  for (const ReportRow& row : rows) {
    if (!row.truth_free) continue;
    any = true;
    const TruthFreeFigures& figures = *row.truth_free;
    std::vector<std::string> cells;
    const auto width = [&table, &cells]() { return table.width(cells.size()); };
    cells.push_back(tableCell(std::to_string(figures.frames), width()));
    cells.push_back(tableCell(std::to_string(figures.skeleton_frames), width()));
    cells.push_back(tableCell(figures.steadiness.jitter, width(), 2));
    cells.push_back(tableCell(figures.steadiness.mean_bone_std * kMillimetresPerMetre, width()));
    for (const std::string& sensor : sensors) {
      double median = std::numeric_limits<double>::quiet_NaN();
      for (const SensorDistance& distance : figures.to_sensors) {
        if (distance.sensor == sensor) median = distance.median;
      }
      cells.push_back(tableCell(median * kMillimetresPerMetre, width()));
    }
    table.add(printableName(row.name), cells);
    std::vector<std::string> bone_cells;
    for (size_t bone = 0; bone < figures.steadiness.bone_std.size(); ++bone) {
      bone_cells.push_back(tableCell(figures.steadiness.bone_std[bone] * kMillimetresPerMetre,
                                     bones.width(bone_cells.size())));
    }
    bones.add(printableName(row.name), bone_cells);
  }
  if (!any) return "";
  return table.text() + (per_bone ? "\nbone-length std per bone (mm)\n" + bones.text() : "");
}

std::string alignmentText(const AlignmentReport& report) {
  const RigidFit& fit = report.alignment.fit;
  const Eigen::Quaterniond rotation(fit.transform.rotation());
  const Eigen::Vector3d rpy = rollPitchYaw(fit.transform.rotation()) * 180.0 / M_PI;
  const Eigen::Vector3d& t = fit.transform.translation();
  std::ostringstream text = classicStream();
  text << std::fixed << std::setprecision(4) << "rigid alignment (truth frame -> world) fitted on "
       << printableName(report.reference_row) << " (" << report.frames << " frames, "
       << report.rounds
       << (report.rounds == 1 ? " fit" : " fits alternating with the latency search")
       << "):\n  rotation q (w x y z) = (" << rotation.w() << ", " << rotation.x() << ", "
       << rotation.y() << ", " << rotation.z() << std::setprecision(2) << "), rpy = (" << rpy.x()
       << ", " << rpy.y() << ", " << rpy.z() << ") deg, translation = (" << std::setprecision(4)
       << t.x() << ", " << t.y() << ", " << t.z() << ") m\n  labelling "
       << (report.alignment.mirrored ? "mirrored (the truth's left and right exchanged)" : "as is")
       << " (residual RMS as is " << tableCell(report.alignment.rms_as_is * 1e3, 0)
       << " mm, mirrored " << tableCell(report.alignment.rms_mirrored * 1e3, 0) << " mm), "
       << report.alignment.relabelled_frames << " frames taken with left and right exchanged"
       << std::setprecision(1) << "; residual RMS " << fit.rms * 1e3 << " mm, median "
       << fit.median * 1e3 << " mm, " << fit.pairs_used << " of " << fit.pairs_total
       << " joint pairs kept after outlier rejection (" << fit.iterations
       << (fit.iterations == 1 ? " fit)\n" : " fits)\n");
  return text.str();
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
    json += ", \"labelling\": " + jsonLabelling(rows[index].labelling);
    if (rows[index].tracking) json += ", \"tracking\": " + jsonTracking(*rows[index].tracking);
    if (!rows[index].people.empty()) json += ", \"people\": " + jsonPeople(rows[index].people);
    if (rows[index].truth_free) json += ", \"truth_free\": " + jsonTruthFree(*rows[index].truth_free);
    json += "}";
  }
  json += "], \"latency_s\": " + jsonNumber(latency_s);
  json += ", \"frames\": " + std::to_string(frames) + "}";
  return json;
}

std::string reportJson(const std::vector<ReportRow>& rows, double latency_s, long frames,
                       bool truth, const std::optional<AlignmentReport>& alignment) {
  std::string json;
  if (truth) {
    json = reportJson(rows, latency_s, frames);
    json.pop_back();  // the closing brace
  } else {
    json = "{\"rows\": [";
    for (size_t index = 0; index < rows.size(); ++index) {
      if (index > 0) json += ", ";
      json += "{\"name\": " + jsonString(rows[index].name) + ", \"truth_free\": " +
              (rows[index].truth_free ? jsonTruthFree(*rows[index].truth_free) : "null") + "}";
    }
    json += "], \"latency_s\": " + jsonNumber(latency_s) + ", \"frames\": " + std::to_string(frames);
  }
  return json + ", \"truth\": " + (truth ? "true" : "false") +
         ", \"alignment\": " + jsonAlignment(alignment) + "}";
}

std::string reportCsv(const std::vector<ReportRow>& rows) {
  const bool tracking_columns = std::any_of(rows.begin(), rows.end(), [](const ReportRow& row) {
    return row.tracking.has_value() || !row.people.empty();
  });
  std::string csv = "name,joint";
  for (size_t level = 0; level < kErrorThresholds.size(); ++level) {
    csv += ",within_" + thresholdMillimetres(level);
  }
  csv += ",mpjpe_mm,median_mm,p95_mm,max_mm,swaps,jitter,bone_std_mm,count,misses";
  if (tracking_columns) {
    csv += ",person,frames,truth_count,estimate_count,matches,misses_mot,false_positives,"
           "id_switches,fragmentations,tracks,false_tracks,mota,motp_mm,idf1,idp,idr";
  }
  csv += "\n";
  const auto count = [](long value) { return "," + std::to_string(value); };
  const auto field = [](double value) { return "," + decimalText(value, ""); };
  const std::string no_tracking(15, ',');
  for (const ReportRow& row : rows) {
    std::string tracking = no_tracking;
    if (row.tracking) {
      const TrackingFigures& t = *row.tracking;
      tracking = count(t.frames) + count(t.truth_count) + count(t.estimate_count) +
                 count(t.matches) + count(t.misses) + count(t.false_positives) +
                 count(t.id_switches) + count(t.fragmentations) + count(t.tracks) +
                 count(t.false_tracks) + field(t.mota) + field(t.motp * kMillimetresPerMetre) +
                 field(t.idf1) + field(t.idp) + field(t.idr);
    }
    const auto line = [&](const std::string& joint, const AccuracyFigures& figures,
                          const std::string& person, const std::string& tracking_fields) {
      std::string text = csvLine(row.name, joint, figures);
      if (!tracking_columns) return text;
      text.pop_back();  // the line break
      return text + "," + person + tracking_fields + "\n";
    };
    csv += line("all", row.summary.overall, "all", tracking);
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      csv += line(core::jointName(joint), row.summary.per_joint[joint], "all", no_tracking);
    }
    for (const PersonReport& person : row.people) {
      std::string fields = no_tracking;
      if (person.tracking) {
        const PersonTracking& t = *person.tracking;
        fields = ",," + std::to_string(t.present) + "," + count(t.matched) + count(t.missed) + "," +
                 count(t.id_switches) + count(t.fragmentations) + ",,,,,,,";
      }
      csv += line("all", person.summary.overall, std::to_string(person.person), fields);
    }
  }
  return csv;
}

}  // namespace skeleton_fusion::eval
