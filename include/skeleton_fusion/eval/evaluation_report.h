// The evaluation's results as text: a fixed-width table for people, JSON and CSV for scripts.
// One row per estimator (fusion variants, single sensors, the best-sensor oracle...).
//
// Units: the table shows fractions in % and distances in mm; JSON and CSV give fractions in
// 0..1, distances in mm, jitter in m/s^2. A figure without data (NaN) is "-" in the table,
// null in JSON and an empty field in CSV. "swaps" is swapped frames on an overall line and
// swapped joint estimates on a per-joint one (see accuracy_metrics.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "skeleton_fusion/eval/accuracy_metrics.h"
#include "skeleton_fusion/eval/common_joints.h"
#include "skeleton_fusion/eval/labelling_recovery.h"

namespace skeleton_fusion::eval {

struct ReportRow {
  std::string name;
  AccuracySummary summary;
  // Against the reference row (best_sensor) over the joints both estimated; empty for the
  // reference itself and when there is none.
  std::optional<CommonJointsFigures> common;
  // Time to correct labelling (labelling_recovery.h); empty for the sensors' rows.
  std::optional<LabellingRecovery> labelling;
};

// Header, then one line per row (overall figures), columns aligned:
// name, within 50/100/150/200 mm (%), missed (% of truth joints without estimate), MPJPE,
// common-joint MPJPE of the row and of the reference over the same joints, median, p95, max
// (mm), swaps, labelling episodes, their median and max duration (s), jitter (m/s^2), bone
// std (mm). A row without common or labelling figures shows "-" there.
std::string reportTable(const std::vector<ReportRow>& rows);

// {"rows": [{"name": ..., "within_mm": {"50": f, "100": f, "150": f, "200": f},
//   "mpjpe_mm": x, "median_mm": x, "p95_mm": x, "max_mm": x, "swaps": n, "jitter": x,
//   "bone_std_mm": x, "count": n, "misses": n,
//   "per_joint": {"head": {the row's keys but name and per_joint}, ... the 15 joints},
//   "common": {"reference": name, "frames": n, "count": n, "mpjpe_mm": x,
//              "reference_mpjpe_mm": x} or null,
//   "labelling": {"swapped_frames": n, "swapped_with_correct_sensor": n, "episodes": n,
//                 "unresolved": n, "median_s": x, "max_s": x, "durations_s": [x, ...]} or null
//  }, ...], "latency_s": x, "frames": n}
// latency_s may be NaN (not estimated): null.
std::string reportJson(const std::vector<ReportRow>& rows, double latency_s, long frames);

// Header line, then per row one line with joint "all" and one per joint (in joint order):
// name,joint,within_50,within_100,within_150,within_200,mpjpe_mm,median_mm,p95_mm,max_mm,
// swaps,jitter,bone_std_mm,count,misses
// A name holding a comma, quote or line break is quoted (RFC 4180).
std::string reportCsv(const std::vector<ReportRow>& rows);

}  // namespace skeleton_fusion::eval
