// Tests of the import format files (import/import_format.h): the shipped ones, and bad ones
// refused with the file, line and key named.
#include <gtest/gtest.h>

#include "skeleton_fusion/import/import_format.h"
#include "temp_dir.h"

using namespace skeleton_fusion;
using namespace skeleton_fusion::import;

namespace {

std::string configFile(const std::string& name) {
  return std::string(SKELETON_FUSION_SOURCE_DIR) + "/config/" + name;
}

// A valid format with an inline map of two sources (line numbers matter below).
const std::string kFormat =
    "separator: comma\n"                 // 1
    "columns: {first: 1, stride: 4}\n"   // 2
    "units: mm\n"                        // 3
    "axes: [-x, -y, z]\n"                // 4
    "rate: 30\n"                         // 5
    "output: sensor\n"                   // 6
    "joint_map:\n"                       // 7
    "  source_joints: [A, B]\n"          // 8
    "  joints: {head: A, neck: A, torso: A, left_shoulder: A, left_elbow: A, left_hand: A,\n"
    "           right_shoulder: B, right_elbow: B, right_hand: B, left_hip: [], left_knee: B,\n"
    "           left_foot: B, right_hip: [], right_knee: B, right_foot: B}\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

void expectRefused(const std::string& text, const std::string& start, const std::string& cause) {
  try {
    parseImportFormat(text, "/formats/bad.yaml");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const std::exception& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(start, 0), 0u) << "does not start with '" << start << "': " << message;
    EXPECT_NE(message.find(cause), std::string::npos) << "no '" << cause << "' in: " << message;
  }
}

}  // namespace

TEST(ImportFormat, InlineFormatReadsEveryKey) {
  const ImportFormat format = parseImportFormat(kFormat, "/formats/good.yaml");
  EXPECT_EQ(format.separator, Separator::kComma);
  EXPECT_EQ(format.first_column, 1);
  EXPECT_EQ(format.stride, 4);
  EXPECT_DOUBLE_EQ(format.metres_per_unit, 0.001);
  EXPECT_TRUE(format.axes.isApprox(Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix()));
  EXPECT_DOUBLE_EQ(format.rate, 30.0);
  EXPECT_EQ(format.output, OutputKind::kSensor);
  EXPECT_EQ(format.joint_map.source_joints, (std::vector<std::string>{"A", "B"}));
  EXPECT_TRUE(format.joint_map.sources[core::kLeftHip].empty());
  EXPECT_FALSE(format.hasTimestamp());
  EXPECT_FALSE(format.hasConfidence());
  // Axes may permute: output x = file z, y = -x, z = -y (the optical frame from a z-up one).
  const ImportFormat permuted = parseImportFormat(replaced(kFormat, "[-x, -y, z]", "[z, -x, -y]"), "p.yaml");
  EXPECT_TRUE((permuted.axes * Eigen::Vector3d(1, 2, 3)).isApprox(Eigen::Vector3d(3, -1, -2)));
}

TEST(ImportFormat, ShippedFormatsLoad) {
  const ImportFormat kinect = loadImportFormat(configFile("import_format_kinect_v2_keraal.yaml"));
  EXPECT_EQ(kinect.joint_map.source_joints.size(), 25u);
  EXPECT_EQ(kinect.stride, 7);
  EXPECT_EQ(kinect.column_count, 175);
  EXPECT_EQ(kinect.output, OutputKind::kSensor);
  EXPECT_TRUE((kinect.axes * Eigen::Vector3d(1, 2, 3)).isApprox(Eigen::Vector3d(-1, -2, 3)));

  const ImportFormat vicon = loadImportFormat(configFile("import_format_vicon_keraal.yaml"));
  EXPECT_EQ(vicon.joint_map.source_joints.size(), 17u);
  EXPECT_DOUBLE_EQ(vicon.metres_per_unit, 0.001);
  EXPECT_EQ(vicon.output, OutputKind::kGroundTruth);
  EXPECT_EQ(vicon.frame, "mocap");
  EXPECT_TRUE(vicon.joint_map.sources[core::kLeftHip].empty());
  EXPECT_EQ(vicon.joint_map.sources[core::kLeftElbow].size(), 2u);

  const ImportFormat azure = loadImportFormat(configFile("import_format_azure_kinect_csv.yaml"));
  EXPECT_EQ(azure.layout, ColumnLayout::kNames);
  EXPECT_TRUE(azure.header_row);
  EXPECT_EQ(azure.timestamp_name, "timestamp_usec");
  EXPECT_DOUBLE_EQ(azure.seconds_per_tick, 1e-6);
  EXPECT_DOUBLE_EQ(azure.confidence_values.at(1.0), 0.5);
  EXPECT_EQ(azure.joint_map.source_joints.size(), 32u);

  const ImportFormat trc = loadImportFormat(configFile("import_format_trc.yaml"));
  EXPECT_EQ(trc.kind, RecordingKind::kTrc);
  EXPECT_TRUE(trc.units_from_file);
  EXPECT_TRUE(trc.joint_map.source_joints.empty());  // the markers come from the file
  EXPECT_EQ(trc.joint_map.sources[core::kHead].size(), 4u);
}

TEST(ImportFormat, BadFormatsNameFileLineAndKey) {
  expectRefused(replaced(kFormat, "units: mm", "unit: mm"), "/formats/bad.yaml:3: unit: ", "unknown key");
  expectRefused(replaced(kFormat, "comma", "pipe"), "/formats/bad.yaml:1: separator: ", "'pipe' is not one of spaces");
  expectRefused(replaced(kFormat, "units: mm", "units: inch"), "/formats/bad.yaml:3: units: ", "'inch'");
  expectRefused(replaced(kFormat, "[-x, -y, z]", "[x, x, z]"), "/formats/bad.yaml:4: axes: ", "each of x, y and z once");
  expectRefused(replaced(kFormat, "[-x, -y, z]", "[x, w, z]"), "/formats/bad.yaml:4: axes: ", "'w' is not x, y or z");
  expectRefused(replaced(kFormat, "[-x, -y, z]", "[x, y]"), "/formats/bad.yaml:4: axes: ", "three signed axes");
  expectRefused(replaced(kFormat, "rate: 30", "rate: fast"), "/formats/bad.yaml:5: rate: ", "'fast' is not a number");
  expectRefused(replaced(kFormat, "rate: 30", "rate: -2"), "/formats/bad.yaml:5: rate: ", "not within");
  expectRefused(replaced(kFormat, "stride: 4", "stride: 2.5"), "/formats/bad.yaml:2: columns/stride: ", "not a whole number");
  expectRefused(replaced(kFormat, "stride: 4}", "stride: 2, z: 2}"), "/formats/bad.yaml:2: columns/stride: ", "not below the stride 2");
  expectRefused(replaced(kFormat, "{first: 1, stride: 4}", "{layout: names, x: \"{joint}.X\"}"),
                "/formats/bad.yaml:2: header_row: ", "need header_row: true");
  expectRefused(replaced(kFormat, "{first: 1, stride: 4}", "{layout: names, first: 1}"),
                "/formats/bad.yaml:2: columns/layout: ", "names takes names");
  expectRefused(replaced(kFormat, "{first: 1, stride: 4}", "{x: X}"),
                "/formats/bad.yaml:2: columns/x: ", "has no {joint}");
  expectRefused(replaced(kFormat, "output: sensor", "output: truth"), "/formats/bad.yaml:6: output: ", "not one of sensor | ground_truth");
  expectRefused(replaced(kFormat, "output: sensor\n", ""), "/formats/bad.yaml: output: ", "missing");
  expectRefused(replaced(kFormat, "output: sensor", "output: sensor\nframe: cam"), "/formats/bad.yaml: frame: ", "only for output: ground_truth");
  expectRefused(replaced(kFormat, "rate: 30", "timestamp: {unit: ms}"), "/formats/bad.yaml:5: timestamp/column: ", "missing");
  expectRefused(replaced(kFormat, "rate: 30", "timestamp: {column: time}"), "/formats/bad.yaml: timestamp: ", "needs header_row");
  expectRefused(replaced(kFormat, "rate: 30", "header_row: yes"), "/formats/bad.yaml:5: header_row: ", "not true or false");
  // The joint map's own errors name its key within the format file.
  expectRefused(replaced(kFormat, "head: A", "head: C"), "/formats/bad.yaml:9: joint_map/joints/head: ", "'C' (for 'head') is not in");
  expectRefused(replaced(kFormat, "  source_joints: [A, B]\n", ""), "/formats/bad.yaml: joint_map/source_joints: ", "must list the source's joints");
  expectRefused(replaced(kFormat, "head: A, ", ""), "/formats/bad.yaml: joint_map/joints/head: ", "no entry");
  expectRefused(replaced(kFormat, "joint_map:\n  source_joints: [A, B]\n", "joint_map: none.yaml\nx:\n  source_joints: [A, B]\n"),
                "/formats/bad.yaml:7: joint_map: ", "cannot open the joint map file /formats/none.yaml");
  expectRefused("[1, 2]\n", "/formats/bad.yaml", "a format file must be a mapping");
  expectRefused("rate: [1\n", "/formats/bad.yaml", "not valid YAML");
  try {
    loadImportFormat("/nonexistent/format.yaml");
    ADD_FAILURE();
  } catch (const ImportFormatError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/format.yaml: cannot open"), std::string::npos);
  }
}

TEST(ImportFormat, JointMapFileIsFoundBesideTheFormat) {
  test::TempDir dir;
  dir.write("map.yaml",
            "source_joints: [A]\njoints: {head: A, neck: A, torso: A, left_shoulder: A, left_elbow: A,\n"
            "  left_hand: A, right_shoulder: A, right_elbow: A, right_hand: A, left_hip: A, left_knee: A,\n"
            "  left_foot: A, right_hip: A, right_knee: A, right_foot: A}\n");
  const ImportFormat format = loadImportFormat(dir.write("format.yaml", "rate: 10\noutput: ground_truth\njoint_map: map.yaml\n"));
  EXPECT_EQ(format.joint_map.source_joints, (std::vector<std::string>{"A"}));
  EXPECT_EQ(format.joint_map.origin, dir.path("map.yaml"));
  EXPECT_EQ(format.frame, "mocap");
  // A bad map file is named with its own line.
  dir.write("bad_map.yaml", "source_joints: [A]\njoints: {head: B}\n");
  try {
    loadImportFormat(dir.write("format2.yaml", "rate: 10\noutput: sensor\njoint_map: bad_map.yaml\n"));
    ADD_FAILURE();
  } catch (const JointMapError& error) {
    EXPECT_EQ(error.file(), dir.path("bad_map.yaml"));
    EXPECT_EQ(error.key(), "joints/neck");  // the first joint missing
  }
}
