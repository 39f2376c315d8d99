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
#include "skeleton_fusion/eval/rigid_alignment.h"
#include "skeleton_fusion/eval/tracking_metrics.h"
#include "skeleton_fusion/eval/truth_free_figures.h"

namespace skeleton_fusion::eval {

// A row's figures for one ground-truth person (several people in the truth).
struct PersonReport {
  int person = 0;  // the truth's user_id
  AccuracySummary summary;
  std::optional<CommonJointsFigures> common;
  std::optional<LabellingRecovery> labelling;
  std::optional<PersonTracking> tracking;
};

struct ReportRow {
  std::string name;
  AccuracySummary summary;  // every person's frames pooled (accuracy_metrics.h's pooledSummary)
  // Against the reference row (best_sensor) over the joints both estimated; empty for the
  // reference itself and when there is none.
  std::optional<CommonJointsFigures> common;
  // Time to correct labelling (labelling_recovery.h); empty for the sensors' rows.
  std::optional<LabellingRecovery> labelling;
  // Multi-object tracking figures (tracking_metrics.h); empty for best_sensor.
  std::optional<TrackingFigures> tracking;
  // Per person, in id order; empty when the truth has one person.
  std::vector<PersonReport> people;
  // Over every frame of the row's stream, truth or not (truth_free_figures.h); empty for
  // best_sensor (no stream of its own).
  std::optional<TruthFreeFigures> truth_free;
};

// The rigid alignment of the truth's frame to the world (evaluation_session.h).
struct AlignmentReport {
  std::string reference_row;  // the row(s) whose skeletons it was fitted on ("xtion1+xtion2")
  long frames = 0;            // of those rows, paired with the truth
  int rounds = 0;             // fits made, alternating with the latency search
  SkeletonAlignment alignment;
};

// Header, then one line per row (overall figures), columns aligned:
// name, within 50/100/150/200 mm (%), missed (% of truth joints without estimate), MPJPE,
// common-joint MPJPE of the row and of the reference over the same joints, median, p95, max
// (mm), swaps, labelling episodes, their median and max duration (s), jitter (m/s^2), bone
// std (mm). A row without common or labelling figures shows "-" there. Rows with people: then,
// per person, the same line for each row that has that person, named "<row> (person N)".
std::string reportTable(const std::vector<ReportRow>& rows);

// The tracking figures of the rows that have them (empty text when none does), columns aligned:
// name, frames, people (GT, person-frames), matched (TP), missed% (FN / GT), false positives
// (FP), tracks, false tracks, identity switches, fragmentations, MOTA %, MOTP (mm), IDF1, IDP,
// IDR (%). Rows with people: then per person "<row> (person N)" with its present frames,
// matched, missed%, switches, fragmentations and, as `identity`, the track IDF1 gave it.
std::string trackingTable(const std::vector<ReportRow>& rows);

// The truth-free figures of the rows that have them (empty text when none does), columns
// aligned: name, frames, frames with a skeleton, jitter (m/s^2), mean bone std (mm), then the
// median distance (mm) to each sensor found in the rows ("to_<sensor>_mm"; "-" for the sensors'
// own rows); then, when `per_bone`, a second table of each bone's std (mm), bones as
// "<joint>-<joint>".
std::string truthFreeTable(const std::vector<ReportRow>& rows, bool per_bone);

// "rigid alignment on <row> (N frames): rotation q = (w, x, y, z), rpy = (r, p, y) deg,
// translation = (x, y, z) m, labelling as-is|mirrored (RMS as-is a mm, mirrored b mm), F
// frames taken with left and right exchanged, residual RMS r mm, median m mm, K of M joint pairs kept after outlier rejection, F fits;
// R rounds with the latency search", on a few lines.
std::string alignmentText(const AlignmentReport& alignment);

// {"rows": [{"name": ..., "within_mm": {"50": f, "100": f, "150": f, "200": f},
//   "mpjpe_mm": x, "median_mm": x, "p95_mm": x, "max_mm": x, "swaps": n, "jitter": x,
//   "bone_std_mm": x, "count": n, "misses": n,
//   "per_joint": {"head": {the row's keys but name and per_joint}, ... the 15 joints},
//   "common": {"reference": name, "frames": n, "count": n, "mpjpe_mm": x,
//              "reference_mpjpe_mm": x} or null,
//   "labelling": {"swapped_frames": n, "swapped_with_correct_sensor": n, "episodes": n,
//                 "unresolved": n, "median_s": x, "max_s": x, "durations_s": [x, ...]} or null
//   "tracking": {"frames": n, "truth_count": n, "estimate_count": n, "matches": n,
//                "misses": n, "false_positives": n, "id_switches": n, "fragmentations": n,
//                "tracks": n, "false_tracks": n, "id_true_positives": n, "mota": x,
//                "motp_mm": x, "idf1": x, "idp": x, "idr": x}     only when the row has them,
//   "people": [{"person": id, the row's keys but name, per_joint, tracking and people,
//               "tracking": {"present": n, "matched": n, "missed": n, "id_switches": n,
//                            "fragmentations": n, "identity": id or null,
//                            "identity_frames": n} or null}, ...]  only when there are people
//  }, ...], "latency_s": x, "frames": n}
// latency_s may be NaN (not estimated): null.
// A row with truth-free figures has one more key, "truth_free": {"frames": n,
//   "skeleton_frames": n, "jitter": x (m/s^2), "jitter_samples": n, "bone_std_mm": x (mean
//   over the bones), "bones": {"head-neck": {"mean_mm": x, "std_mm": x, "count": n}, ... the 14
//   bones}, "to_sensors": {"<sensor>": {"median_mm": x, "count": n}, ...}}.
std::string reportJson(const std::vector<ReportRow>& rows, double latency_s, long frames);
// The same, ending with "truth": true|false and "alignment": {"reference_row": name,
// "frames": n, "rounds": n, "mirrored": b, "rotation_xyzw": [x, y, z, w],
// "rpy_deg": [r, p, y], "translation_m": [x, y, z], "rms_mm": x, "median_mm": x,
// "rms_as_is_mm": x, "rms_mirrored_mm": x, "relabelled_frames": n, "pairs_used": n,
// "pairs_total": n, "fits": n} or null. Without truth (truth false) each row has only "name" and "truth_free".
std::string reportJson(const std::vector<ReportRow>& rows, double latency_s, long frames,
                       bool truth, const std::optional<AlignmentReport>& alignment);

// Header line, then per row one line with joint "all" and one per joint (in joint order):
// name,joint,within_50,within_100,within_150,within_200,mpjpe_mm,median_mm,p95_mm,max_mm,
// swaps,jitter,bone_std_mm,count,misses
// When some row has tracking figures or people (as evaluate's and the node's rows do), each line
// has 16 more columns: person ("all", or the person's id on the lines of one person: joint
// "all" only, after the row's lines), then frames,truth_count,estimate_count,matches,misses_mot,
// false_positives,id_switches,fragmentations,tracks,false_tracks,mota,motp_mm,idf1,idp,idr,
// given on the row's "all" line (a person's line: its present frames as truth_count, matches,
// misses_mot, id_switches, fragmentations), empty elsewhere.
// A name holding a comma, quote or line break is quoted (RFC 4180).
std::string reportCsv(const std::vector<ReportRow>& rows);

}  // namespace skeleton_fusion::eval
