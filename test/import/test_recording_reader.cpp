// Tests of the recording reader (import/recording_reader.h) on small generated files (each kind
// of bad row, units, axes, a header row, CSV, TRC, timing) and on the KERAAL recordings of
// ../shared/data/real/keraal (skipped when absent).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "skeleton_fusion/import/recording_reader.h"
#include "package_data.h"
#include "temp_dir.h"

using namespace skeleton_fusion;
using namespace skeleton_fusion::import;
using core::Skeleton;

namespace {

std::string configFile(const std::string& name) { return test::packageConfigFile(name); }

// Every joint from source B but head (A), neck (mean of A and B) and left_hip (none).
std::string twoSourceMap(const std::string& confidence) {
  return "joint_map:\n"
         "  source_joints: [A, B]\n"
         "  confidence: " + confidence + "\n"
         "  joints: {head: A, neck: [A, B], torso: B, left_shoulder: B, left_elbow: B, left_hand: B,\n"
         "           right_shoulder: B, right_elbow: B, right_hand: B, left_hip: [], left_knee: B,\n"
         "           left_foot: B, right_hip: B, right_knee: B, right_foot: B}\n";
}

// Every joint from source A.
const std::string kOneSourceMap =
    "joint_map:\n"
    "  source_joints: [A]\n"
    "  joints: {head: A, neck: A, torso: A, left_shoulder: A, left_elbow: A, left_hand: A,\n"
    "           right_shoulder: A, right_elbow: A, right_hand: A, left_hip: A, left_knee: A,\n"
    "           left_foot: A, right_hip: A, right_knee: A, right_foot: A}\n";

// Two joints of three values in millimetres, the Kinect's axes, 10 Hz.
const std::string kSpacedFormat =
    "separator: spaces\ncolumns: {stride: 3}\nunits: mm\naxes: [-x, -y, z]\nrate: 10\noutput: sensor\n" +
    twoSourceMap("mean");

const std::string kSpacedRows =
    "1000 2000 3000 0 0 0\r\n"   // 1: B not tracked (all zeros)
    "100 200 300 400 500 600\r\n" // 2
    "1 2 3 4 5\r\n"               // 3: a cell short
    "1 2 nan 4 5 6\n"             // 4: NaN
    "\n"                          // 5: blank, not a row
    "1 2 3 4 5 abc\n"             // 6: text
    "7 8 9 10 11 12 ";            // 7: trailing blank, no line end

void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected) {
  EXPECT_LT((actual - expected).norm(), 1e-9) << actual.transpose() << " vs " << expected.transpose();
}

using skeleton_fusion::test::keraalDirectory;

}  // namespace

TEST(RecordingReader, UnitsAxesUntrackedZerosAndBadRowsByLine) {
  const ImportFormat format = parseImportFormat(kSpacedFormat, "spaced.yaml");
  const Recording recording = parseRecording(format, kSpacedRows, "rows.txt");
  EXPECT_EQ(recording.data_rows, 6);
  ASSERT_EQ(recording.frames.size(), 3u);
  // Line 1: A = (-1, -2, 3) m; B all zeros is not tracked; neck (mean rule) is A alone at 1/2.
  const Skeleton& first = recording.frames[0].skeleton;
  EXPECT_EQ(recording.frames[0].line, 1);
  expectNear(first.positions[core::kHead], {-1.0, -2.0, 3.0});
  EXPECT_DOUBLE_EQ(first.confidences[core::kHead], 1.0);
  expectNear(first.positions[core::kNeck], {-1.0, -2.0, 3.0});
  EXPECT_DOUBLE_EQ(first.confidences[core::kNeck], 0.5);
  EXPECT_FALSE(first.isValid(core::kTorso));
  EXPECT_FALSE(first.isValid(core::kLeftHip));
  // Line 2: neck = mean((-0.1, -0.2, 0.3), (-0.4, -0.5, 0.6)).
  const Skeleton& second = recording.frames[1].skeleton;
  expectNear(second.positions[core::kNeck], {-0.25, -0.35, 0.45});
  EXPECT_DOUBLE_EQ(second.confidences[core::kNeck], 1.0);
  expectNear(second.positions[core::kRightFoot], {-0.4, -0.5, 0.6});
  // Rows keep the stamps of their place: lines 1, 2 and 7 are rows 0, 1 and 5 at 10 Hz.
  EXPECT_DOUBLE_EQ(recording.frames[0].stamp, 1.0);
  EXPECT_DOUBLE_EQ(recording.frames[1].stamp, 1.1);
  EXPECT_EQ(recording.frames[2].line, 7);
  EXPECT_DOUBLE_EQ(recording.frames[2].stamp, 1.5);
  expectNear(recording.frames[2].skeleton.positions[core::kHead], {-0.007, -0.008, 0.009});

  ASSERT_EQ(recording.bad_rows.size(), 3u);
  EXPECT_EQ(recording.bad_rows[0].line, 3);
  EXPECT_EQ(recording.bad_rows[0].kind, BadRowKind::kColumnCount);
  EXPECT_EQ(recording.bad_rows[0].problem, "has 5 cells, expected 6");
  EXPECT_EQ(recording.bad_rows[0].text, "1 2 3 4 5");  // without its CR
  EXPECT_EQ(recording.bad_rows[1].line, 4);
  EXPECT_EQ(recording.bad_rows[1].kind, BadRowKind::kBadValue);
  EXPECT_EQ(recording.bad_rows[1].problem, "column 3 'nan' is not a finite number");
  EXPECT_EQ(recording.bad_rows[2].line, 6);
  EXPECT_EQ(recording.bad_rows[2].problem, "column 6 'abc' is not a finite number");
  EXPECT_EQ(recording.joint_frames[core::kHead], 3);
  EXPECT_EQ(recording.joint_frames[core::kTorso], 2);

  // The summary quotes the first ones in full, then counts the rest by line.
  const std::string summary = recording.summary(2);
  EXPECT_NE(summary.find("rows.txt: 6 rows from line 1, 3 imported (stamped by the format's rate 10 Hz)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("bad rows: 3 dropped (1 wrong column count, 2 bad value, 0 time backwards)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("line 3: wrong column count: has 5 cells, expected 6: \"1 2 3 4 5\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("and 1 more, lines 6"), std::string::npos) << summary;
  EXPECT_NE(summary.find("joints never given (confidence 0 throughout): left_hip"), std::string::npos) << summary;
}

TEST(RecordingReader, MinRuleNeedsEverySource) {
  const ImportFormat format = parseImportFormat(
      "columns: {stride: 3}\nrate: 10\noutput: sensor\n" + twoSourceMap("min"), "min.yaml");
  const Recording recording = parseRecording(format, "1 2 3 0 0 0\n", "rows.txt");
  ASSERT_EQ(recording.frames.size(), 1u);
  EXPECT_TRUE(recording.frames[0].skeleton.isValid(core::kHead));
  EXPECT_FALSE(recording.frames[0].skeleton.isValid(core::kNeck));
}

TEST(RecordingReader, HeaderRowTimestampsStepsBackAndGaps) {
  const ImportFormat format = parseImportFormat(
      "separator: comma\nheader_row: true\ncolumns: {layout: names}\n"
      "timestamp: {column: t, unit: ms}\noutput: ground_truth\n" + kOneSourceMap,
      "csv.yaml");
  const std::string rows =
      "t,A_x,A_y,A_z,note\r\n"  // 1
      "1000,1,2,3,x\r\n"        // 2
      "1033,1,2,3,x\r\n"        // 3
      "1066,1,2,3,x\r\n"        // 4
      "1050,1,2,3,x\r\n"        // 5: before line 4
      "1200,1,2,3,x\r\n"        // 6: after a gap
      "1233,1,2,3,\r\n";        // 7: an empty cell that is not read
  const Recording recording = parseRecording(format, rows, "take.csv");
  ASSERT_EQ(recording.frames.size(), 5u);
  EXPECT_EQ(recording.data_rows, 6);
  EXPECT_DOUBLE_EQ(recording.frames[0].stamp, 1.0);
  EXPECT_NEAR(recording.frames[1].stamp, 1.033, 1e-12);
  EXPECT_NEAR(recording.frames[3].stamp, 1.2, 1e-12);
  EXPECT_EQ(recording.frames[3].line, 6);
  EXPECT_NEAR(recording.frames[4].stamp, 1.233, 1e-12);
  expectNear(recording.frames[0].skeleton.positions[core::kHead], {1.0, 2.0, 3.0});
  ASSERT_EQ(recording.bad_rows.size(), 1u);
  EXPECT_EQ(recording.bad_rows[0].line, 5);
  EXPECT_EQ(recording.bad_rows[0].kind, BadRowKind::kTimeBackwards);
  EXPECT_EQ(recording.bad_rows[0].problem, "timestamp 1050 is not after the previous row's 1066");
  ASSERT_EQ(recording.gaps.size(), 1u);
  EXPECT_EQ(recording.gaps[0].line, 6);
  EXPECT_NEAR(recording.gaps[0].step, 0.134, 1e-12);
  EXPECT_NEAR(recording.gaps[0].expected, 0.033, 1e-12);
  EXPECT_NE(recording.summary().find("gaps in time: 1 (rows kept at their own stamps): before line 6 0.134 s"),
            std::string::npos) << recording.summary();

  // --rate overrides the timestamps: every row at its index, none backwards.
  RecordingTiming timing;
  timing.rate = 100.0;
  timing.start = 5.0;
  const Recording by_rate = parseRecording(format, rows, "take.csv", timing);
  ASSERT_EQ(by_rate.frames.size(), 6u);
  EXPECT_DOUBLE_EQ(by_rate.frames[5].stamp, 5.05);
  EXPECT_TRUE(by_rate.gaps.empty());

  // A header without a column the layout needs.
  try {
    parseRecording(format, "t,A_x,A_z\n1,2,3\n", "short.csv");
    ADD_FAILURE();
  } catch (const RecordingError& error) {
    EXPECT_NE(std::string(error.what()).find("short.csv:1: the header row has no column 'A_y'"), std::string::npos)
        << error.what();
  }
}

TEST(RecordingReader, DurationSpreadsTheRowsEvenlyAndNoTimingIsRefused) {
  const ImportFormat format = parseImportFormat(
      "columns: {stride: 3}\noutput: ground_truth\n" + kOneSourceMap, "untimed.yaml");
  const std::string rows = "1 1 1\n2 2 2\nbad 3 3\n4 4 4\n5 5 5\n";
  RecordingTiming timing;
  timing.duration = 2.0;
  const Recording recording = parseRecording(format, rows, "rows.txt", timing);
  ASSERT_EQ(recording.frames.size(), 4u);
  // 5 rows over 2 s: 0.5 s apart; the bad third row's stamp stays empty.
  EXPECT_DOUBLE_EQ(recording.frames[1].stamp, 1.5);
  EXPECT_DOUBLE_EQ(recording.frames[2].stamp, 2.5);
  EXPECT_DOUBLE_EQ(recording.frames[3].stamp, 3.0);
  try {
    parseRecording(format, rows, "rows.txt");
    ADD_FAILURE();
  } catch (const RecordingError& error) {
    EXPECT_NE(std::string(error.what()).find("give --rate HZ or --duration S"), std::string::npos) << error.what();
  }
}

TEST(RecordingReader, AzureKinectCsvByColumnNames) {
  const ImportFormat format = loadImportFormat(configFile("import_format_azure_kinect_csv.yaml"));
  const std::vector<std::string>& joints = format.joint_map.source_joints;
  ASSERT_EQ(joints.size(), 32u);
  std::string header = "timestamp_usec,body_id";
  for (const std::string& joint : joints) {
    header += "," + joint + "_x," + joint + "_y," + joint + "_z," + joint + "_confidence";
  }
  // Joint k at (10 k, 20 k + 1, 1000 + k) mm, medium confidence, but SHOULDER_RIGHT (12) low
  // and ANKLE_RIGHT (24) none; the third row has a confidence level 7.
  const auto row = [&](long stamp, int bad_level) {
    std::string text = std::to_string(stamp) + ",1";
    for (size_t k = 0; k < joints.size(); ++k) {
      const int level = k == 12 ? 1 : k == 24 ? 0 : k == 3 ? bad_level : 2;
      text += "," + std::to_string(10 * k) + "," + std::to_string(20 * k + 1) + "," +
              std::to_string(1000 + k) + "," + std::to_string(level);
    }
    return text + "\r\n";
  };
  const std::string csv = header + "\r\n" + row(5000000, 2) + row(5033333, 2) + row(5066666, 7);
  const Recording recording = parseRecording(format, csv, "body.csv");
  ASSERT_EQ(recording.frames.size(), 2u);
  const Skeleton& skeleton = recording.frames[0].skeleton;
  expectNear(skeleton.positions[core::kHead], {0.26, 0.521, 1.026});  // HEAD, joint 26
  // neck = mean(SHOULDER_LEFT 5, SHOULDER_RIGHT 12) = (85, 171, 1008.5) mm, min(1, 0.5).
  expectNear(skeleton.positions[core::kNeck], {0.085, 0.171, 1.0085});
  EXPECT_DOUBLE_EQ(skeleton.confidences[core::kNeck], 0.5);
  expectNear(skeleton.positions[core::kTorso], {0.015, 0.031, 1.0015});  // SPINE_NAVEL, SPINE_CHEST
  EXPECT_DOUBLE_EQ(skeleton.confidences[core::kTorso], 1.0);
  EXPECT_DOUBLE_EQ(skeleton.confidences[core::kRightShoulder], 0.5);
  EXPECT_FALSE(skeleton.isValid(core::kRightFoot));  // ANKLE_RIGHT: confidence none
  expectNear(skeleton.positions[core::kLeftHand], {0.07, 0.141, 1.007});  // WRIST_LEFT, 7
  EXPECT_NEAR(recording.frames[1].stamp, 1.033333, 1e-9);
  ASSERT_EQ(recording.bad_rows.size(), 1u);
  EXPECT_EQ(recording.bad_rows[0].line, 4);
  EXPECT_NE(recording.bad_rows[0].problem.find("(NECK_confidence) '7' is not one of the confidence_values"),
            std::string::npos) << recording.bad_rows[0].problem;
}

TEST(RecordingReader, TrcMarkersWithMissingCells) {
  const ImportFormat format = loadImportFormat(configFile("import_format_trc.yaml"));
  const std::vector<std::string> markers = {"LFHD", "RFHD", "LBHD", "RBHD", "C7",   "CLAV", "STRN",
                                            "T10",  "LSHO", "LELB", "LWRA", "LWRB", "RSHO", "RELB",
                                            "RWRA", "RWRB", "LKNE", "LANK", "RKNE", "RANK", "EXTRA"};
  std::string names = "Frame#\tTime", axes = "\t";
  for (size_t m = 0; m < markers.size(); ++m) {
    names += "\t" + markers[m] + "\t\t";
    axes += "\tX" + std::to_string(m + 1) + "\tY" + std::to_string(m + 1) + "\tZ" + std::to_string(m + 1);
  }
  // Marker m at X = 10 m, Y = 1000 + m, Z = m (mm, OpenSim's Y up); in frame 3 LANK (17) is
  // not seen (empty cells) and RWRA (14) is NaN.
  const auto row = [&](int frame) {
    std::string text = std::to_string(frame) + "\t" + std::to_string(0.01 * (frame - 1));
    for (size_t m = 0; m < markers.size(); ++m) {
      if (frame == 3 && m == 17) { text += "\t\t\t"; continue; }
      if (frame == 3 && m == 14) { text += "\tNaN\tNaN\tNaN"; continue; }
      text += "\t" + std::to_string(10 * m) + "\t" + std::to_string(1000 + m) + "\t" + std::to_string(m);
    }
    return text + "\r\n";
  };
  const std::string trc = "PathFileType\t4\t(X/Y/Z)\ttrial.trc\r\n"
                          "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\r\n"
                          "100\t100\t3\t21\tmm\t100\t1\t3\r\n" +
                          names + "\r\n" + axes + "\r\n\r\n" + row(1) + row(2) + row(3);
  const Recording recording = parseRecording(format, trc, "trial.trc");
  ASSERT_EQ(recording.frames.size(), 3u) << recording.summary();
  EXPECT_TRUE(recording.bad_rows.empty()) << recording.summary();
  EXPECT_EQ(recording.first_data_line, 7);
  // head = mean of markers 0..3: (15, 1001.5, 1.5) mm -> world (X, -Z, Y) in metres.
  const Skeleton& skeleton = recording.frames[0].skeleton;
  expectNear(skeleton.positions[core::kHead], {0.015, -0.0015, 1.0015});
  expectNear(skeleton.positions[core::kLeftFoot], {0.17, -0.017, 1.017});  // LANK
  expectNear(skeleton.positions[core::kRightHand], {0.145, -0.0145, 1.0145});  // RWRA, RWRB
  EXPECT_FALSE(skeleton.isValid(core::kLeftHip));
  EXPECT_DOUBLE_EQ(recording.frames[2].stamp, 1.02);
  EXPECT_FALSE(recording.frames[2].skeleton.isValid(core::kLeftFoot));
  EXPECT_FALSE(recording.frames[2].skeleton.isValid(core::kRightHand));  // min: one NaN marker
  EXPECT_TRUE(recording.frames[2].skeleton.isValid(core::kRightFoot));

  // Units the header does not know, and a map marker the file lacks.
  std::string inches = trc;
  inches.replace(inches.find("\tmm\t"), 4, "\tin\t");
  EXPECT_THROW(parseRecording(format, inches, "inches.trc"), RecordingError);
  std::string renamed = trc;
  renamed.replace(renamed.find("LANK"), 4, "LAKN");
  try {
    parseRecording(format, renamed, "renamed.trc");
    ADD_FAILURE();
  } catch (const JointMapError& error) {
    EXPECT_NE(std::string(error.what()).find("'LANK' (for 'left_foot') is not in renamed.trc"), std::string::npos)
        << error.what();
  }
}

TEST(RecordingReader, KeraalRecordings) {
  const std::filesystem::path dir = keraalDirectory();
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no KERAAL sample at " << dir;
  const ImportFormat kinect = loadImportFormat(configFile("import_format_kinect_v2_keraal.yaml"));
  const ImportFormat vicon = loadImportFormat(configFile("import_format_vicon_keraal.yaml"));
  for (const std::string exercise : {"CTK", "ELK", "RTK"}) {
    SCOPED_TRACE(exercise);
    const Recording camera =
        readRecording(kinect, (dir / ("G3-Kinect-" + exercise + "-P1T1-Unknown-C-0.txt")).string());
    EXPECT_GE(camera.frames.size(), 193u);
    EXPECT_LE(camera.frames.size(), 197u);
    EXPECT_TRUE(camera.bad_rows.empty()) << camera.summary();
    EXPECT_EQ(camera.rows_without_skeleton, 0);
    for (const ImportedFrame& frame : camera.frames) {
      const Skeleton& s = frame.skeleton;
      ASSERT_EQ(s.validJointCount(), core::kJointCount) << "line " << frame.line;
      // The optical frame: the head about 3 m ahead, above (y down) the ankles.
      EXPECT_GT(s.positions[core::kHead].z(), 2.5) << "line " << frame.line;
      EXPECT_LT(s.positions[core::kHead].z(), 3.5) << "line " << frame.line;
      EXPECT_LT(s.positions[core::kHead].y(), s.positions[core::kLeftFoot].y() - 0.4) << "line " << frame.line;
    }
    const Recording mocap =
        readRecording(vicon, (dir / ("G3-Vicon-" + exercise + "-P1T1-Unknown-C-0.txt")).string());
    EXPECT_GE(mocap.frames.size(), 385u);
    EXPECT_LE(mocap.frames.size(), 390u);
    EXPECT_TRUE(mocap.bad_rows.empty()) << mocap.summary();
    for (const ImportedFrame& frame : mocap.frames) {
      const Skeleton& s = frame.skeleton;
      ASSERT_EQ(s.validJointCount(), core::kJointCount - 2) << "line " << frame.line;  // no hips
      // z up, metres: the head 0.8-1.9 m above the feet (sitting, kneeling or standing).
      const double feet = 0.5 * (s.positions[core::kLeftFoot].z() + s.positions[core::kRightFoot].z());
      EXPECT_GT(s.positions[core::kHead].z() - feet, 0.8) << "line " << frame.line;
      EXPECT_LT(s.positions[core::kHead].z() - feet, 1.9) << "line " << frame.line;
    }
    if (exercise == "CTK") {
      // The first rows' values, read by hand from the files: Kinect Head (joint 3) and
      // WristLeft (6) in the optical frame (-x, -y, z); the Vicon head target (14), mm -> m.
      const Skeleton& first = camera.frames.front().skeleton;
      expectNear(first.positions[core::kHead], {-0.354231, -0.051321, 2.925276});
      expectNear(first.positions[core::kLeftHand], {-0.043818, 0.540883, 2.880602});
      expectNear(mocap.frames.front().skeleton.positions[core::kHead], {0.646447163, 0.120982771, 1.211564271});
      expectNear(mocap.frames.front().skeleton.positions[core::kRightFoot], {0.886810410, 0.000061009, 0.119522439});
    }
  }
}
