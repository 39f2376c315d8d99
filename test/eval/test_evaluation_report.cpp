#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "skeleton_fusion/eval/evaluation_report.h"
#include "test_skeletons.h"

using namespace skeleton_fusion;
using core::Skeleton;
using eval::AccuracyAccumulator;
using eval::ReportRow;

using eval::test::tPose;

namespace {
// "fusion": a still estimate 75 mm off on every joint, 10 frames. "lost": nothing but one
// missing frame, so every error figure is NaN.
std::vector<ReportRow> twoRows(const std::string& first_name = "fusion") {
  const Skeleton truth = tPose();
  Skeleton estimate = truth;
  for (Eigen::Vector3d& position : estimate.positions) position.y() += 0.075;
  AccuracyAccumulator fusion;
  for (int frame = 0; frame < 10; ++frame) fusion.add(frame / 30.0, estimate, truth);
  AccuracyAccumulator lost;
  lost.addMissing(0.0, truth);
  ReportRow first{first_name, fusion.summary(), std::nullopt, std::nullopt};
  return {first, {"lost", lost.summary(), std::nullopt, std::nullopt}};
}

// twoRows() with the first row's common-joint figures (75 mm against the reference's 50 mm
// over 140 joints) and labelling recovery (episodes of 0.1 s and 0.4 s, the last unresolved).
std::vector<ReportRow> twoRowsCompared(const std::string& first_name = "fusion") {
  std::vector<ReportRow> rows = twoRows(first_name);
  eval::CommonJointsFigures common;
  common.reference = "best_sensor";
  common.frames = 10;
  common.count = 140;
  common.mpjpe = 0.075;
  common.reference_mpjpe = 0.05;
  rows[0].common = common;
  eval::LabellingRecovery labelling;
  labelling.swapped_frames = 4;
  labelling.swapped_with_correct_sensor = 3;
  labelling.durations = {0.1, 0.4};
  labelling.unresolved = 1;
  rows[0].labelling = labelling;
  return rows;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) result.push_back(line);
  return result;
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(line);
  while (std::getline(stream, field, separator)) fields.push_back(field);
  if (!line.empty() && line.back() == separator) fields.push_back("");
  return fields;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Checks the JSON's exact shape and a few values with Python's parser; the script's exit code.
constexpr const char* kJsonCheck = R"(
import json, sys
report = json.load(sys.stdin)
assert list(report) == ["rows", "latency_s", "frames"], list(report)
figures = ["within_mm", "mpjpe_mm", "median_mm", "p95_mm", "max_mm", "swaps", "jitter",
           "bone_std_mm", "count", "misses"]
joints = ["head", "neck", "torso", "left_shoulder", "left_elbow", "left_hand", "right_shoulder",
          "right_elbow", "right_hand", "left_hip", "left_knee", "left_foot", "right_hip",
          "right_knee", "right_foot"]
for row in report["rows"]:
    assert list(row) == ["name"] + figures + ["per_joint", "common", "labelling"], list(row)
    assert list(row["within_mm"]) == ["50", "100", "150", "200"]
    assert list(row["per_joint"]) == joints
    for joint in joints:
        assert list(row["per_joint"][joint]) == figures, list(row["per_joint"][joint])
        assert list(row["per_joint"][joint]["within_mm"]) == ["50", "100", "150", "200"]
fusion, lost = report["rows"]
assert fusion["name"] == 'best "sensor"\\ 1\n\t\x01', repr(fusion["name"])
assert fusion["within_mm"] == {"50": 0, "100": 1, "150": 1, "200": 1}
assert abs(fusion["mpjpe_mm"] - 75) < 1e-6 and fusion["count"] == 150
assert fusion["per_joint"]["left_hand"]["count"] == 10
assert lost["mpjpe_mm"] is None and lost["jitter"] is None and lost["misses"] == 15
assert lost["within_mm"]["200"] == 0
assert report["latency_s"] == 0.07 and report["frames"] == 10
assert fusion["common"] == {"reference": "best_sensor", "frames": 10, "count": 140,
                            "mpjpe_mm": 75, "reference_mpjpe_mm": 50}, fusion["common"]
assert fusion["labelling"] == {"swapped_frames": 4, "swapped_with_correct_sensor": 3,
                               "episodes": 2, "unresolved": 1, "median_s": 0.25, "max_s": 0.4,
                               "durations_s": [0.1, 0.4]}, fusion["labelling"]
assert lost["common"] is None and lost["labelling"] is None
)";
}  // namespace

TEST(EvaluationReport, JsonHasTheExactKeysAndValues) {
  const std::string json = eval::reportJson(twoRowsCompared("best \"sensor\"\\ 1\n\t\x01"), 0.07, 10);
  // Precise substrings, checked with or without Python.
  EXPECT_EQ(json.rfind("{\"rows\": [{\"name\": \"best \\\"sensor\\\"\\\\ 1\\n\\t\\u0001\", ", 0),
            0u)
      << json.substr(0, 80);
  EXPECT_TRUE(contains(json, "\"within_mm\": {\"50\": 0, \"100\": 1, \"150\": 1, \"200\": 1}, "
                             "\"mpjpe_mm\": 75, \"median_mm\": 75, \"p95_mm\": 75, "
                             "\"max_mm\": 75, \"swaps\": 0, \"jitter\": 0, \"bone_std_mm\": 0, "
                             "\"count\": 150, \"misses\": 0, \"per_joint\": {\"head\": {"));
  EXPECT_TRUE(contains(json, "\"mpjpe_mm\": null, \"median_mm\": null"));
  EXPECT_TRUE(contains(json, "], \"latency_s\": 0.07, \"frames\": 10}"));
  EXPECT_FALSE(contains(json, "nan"));

  if (std::system("python3 -c pass > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  const std::string script = testing::TempDir() + "check_report_json.py";
  std::ofstream(script) << kJsonCheck;
  FILE* python = popen(("python3 " + script).c_str(), "w");
  ASSERT_NE(python, nullptr);
  std::fputs(json.c_str(), python);
  EXPECT_EQ(pclose(python), 0) << json.substr(0, 400);
  std::remove(script.c_str());
}

TEST(EvaluationReport, JsonWithoutRowsOrLatencyIsStillValid) {
  EXPECT_EQ(eval::reportJson({}, std::nan(""), 0),
            "{\"rows\": [], \"latency_s\": null, \"frames\": 0}");
}

TEST(EvaluationReport, CsvHasALinePerRowAndJointWithFifteenColumns) {
  const std::string csv = eval::reportCsv(twoRows());
  const std::vector<std::string> all = lines(csv);
  ASSERT_EQ(all.size(), 1u + 2u * (1u + core::kJointCount));
  EXPECT_EQ(all[0],
            "name,joint,within_50,within_100,within_150,within_200,mpjpe_mm,median_mm,p95_mm,"
            "max_mm,swaps,jitter,bone_std_mm,count,misses");
  for (const std::string& line : all) EXPECT_EQ(split(line, ',').size(), 15u) << line;
  EXPECT_EQ(all[1], "fusion,all,0,1,1,1,75,75,75,75,0,0,0,150,0");
  EXPECT_EQ(all[2], "fusion,head,0,1,1,1,75,75,75,75,0,0,0,10,0");
  EXPECT_EQ(all[16], "fusion,right_foot,0,1,1,1,75,75,75,75,0,0,0,10,0");
  EXPECT_EQ(all[17], "lost,all,0,0,0,0,,,,,0,,,15,15");

  const std::string quoted = eval::reportCsv({{"a,b\"c", twoRows()[0].summary}});
  EXPECT_EQ(lines(quoted)[1].rfind("\"a,b\"\"c\",all,0,1,", 0), 0u) << lines(quoted)[1];
}

TEST(EvaluationReport, TableIsAlignedWithPercentAndMillimetres) {
  const std::string table = eval::reportTable(twoRowsCompared("fusion with a long name"));
  const std::vector<std::string> all = lines(table);
  ASSERT_EQ(all.size(), 3u);
  for (const std::string& line : all) EXPECT_EQ(line.size(), all[0].size()) << line;
  EXPECT_EQ(all[0].rfind("name ", 0), 0u);
  EXPECT_TRUE(contains(all[0], "<=50mm%"));
  EXPECT_TRUE(contains(all[0], "bone_std_mm"));

  std::istringstream fusion(all[1].substr(std::string("fusion with a long name").size()));
  std::vector<std::string> cells;
  for (std::string cell; fusion >> cell;) cells.push_back(cell);
  // Within 50..200 mm, missed, MPJPE, common MPJPE, the reference's, median, p95, max,
  // swaps, labelling episodes, median and max (s), jitter, bone std.
  const std::vector<std::string> expected = {"0.0",  "100.0", "100.0", "100.0", "0.0",
                                             "75.0", "75.0",  "50.0",  "75.0",  "75.0",
                                             "75.0", "0",     "2",     "0.25",  "0.40",
                                             "0.0",  "0.0"};
  EXPECT_EQ(cells, expected);
  EXPECT_TRUE(contains(all[0], "missed%"));
  EXPECT_TRUE(contains(all[0], "common_mm"));
  EXPECT_TRUE(contains(all[0], "relabel_med_s"));
  // The lost row: every truth joint missed, no comparison.
  std::istringstream lost(all[2].substr(4));
  std::vector<std::string> lost_cells;
  for (std::string cell; lost >> cell;) lost_cells.push_back(cell);
  ASSERT_EQ(lost_cells.size(), expected.size());
  EXPECT_EQ(lost_cells[4], "100.0");
  EXPECT_EQ(lost_cells[6], "-");
  EXPECT_EQ(lost_cells[12], "-");
  EXPECT_EQ(all[2].rfind("lost ", 0), 0u);
  EXPECT_TRUE(contains(all[2], " - "));
}
