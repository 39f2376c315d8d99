// Tests of the BVH loader (on hand-written files and on the CMU clips of shared/data) and of
// Motion's resampling and centring.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>

#include "skeleton_fusion/sim/bvh_loader.h"
#include "skeleton_fusion/sim/motion_source.h"
#include "skeleton_fusion/sim/simulation_spec.h"
#include "package_data.h"
#include "temp_dir.h"

using namespace skeleton_fusion;
using namespace skeleton_fusion::sim;
namespace fs = std::filesystem;

namespace {

// ---- Helpers -----------------------------------------------------------------------------

fs::path cmuDirectory() {
  return skeleton_fusion::test::sharedDataDirectory("mocap/cmu", "SKELETON_FUSION_CMU_DIR");
}

// Every *.bvh of the CMU directory, sorted; empty when the directory does not exist.
std::vector<fs::path> cmuFiles() {
  std::vector<fs::path> files;
  if (!fs::is_directory(cmuDirectory())) return files;
  for (const fs::directory_entry& entry : fs::directory_iterator(cmuDirectory())) {
    if (entry.path().extension() == ".bvh") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

#define SKIP_WITHOUT_CMU_CLIPS()                                                      \
  if (cmuFiles().empty()) {                                                           \
    GTEST_SKIP() << "no CMU clips in " << cmuDirectory()                              \
                 << " (set SKELETON_FUSION_CMU_DIR to the folder of the .bvh files)"; \
  }

// The number after "Frames:", read without the loader.
int framesLineOf(const fs::path& path) {
  std::ifstream file(path);
  std::string word;
  while (file >> word) {
    if (word == "Frames:") {
      int frames = -1;
      file >> frames;
      return frames;
    }
  }
  return -1;
}

// The README of the CMU folder: only 01_01 starts with the 2010 release's T-pose frame.
bool startsWithTPose(const fs::path& path) { return path.stem() == "01_01"; }

// The config/ folder of this package, found from this source file's path.
fs::path configDirectory() { return fs::path(SKELETON_FUSION_SOURCE_DIR "/config"); }

using skeleton_fusion::test::TempDir;

// One root with a translation and ZXY rotation, one child joint with ZXY rotation, an End Site.
// Line numbers matter to the error tests: the motion lines are lines 19 and 20.
const std::string kTinyBvh =
    "HIERARCHY\n"                                                                 // 1
    "ROOT pelvis\n"                                                               // 2
    "{\n"                                                                         // 3
    "  OFFSET 0 0 0\n"                                                            // 4
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"  // 5
    "  JOINT chest\n"                                                             // 6
    "  {\n"                                                                       // 7
    "    OFFSET 1 0 0\n"                                                          // 8
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"                              // 9
    "    End Site\n"                                                              // 10
    "    {\n"                                                                     // 11
    "      OFFSET 0 0 2\n"                                                        // 12
    "    }\n"                                                                     // 13
    "  }\n"                                                                       // 14
    "}\n"                                                                         // 15
    "MOTION\n"                                                                    // 16
    "Frames: 2\n"                                                                 // 17
    "Frame Time: 0.5\n"                                                           // 18
    "10 20 30 90 0 0 90 90 90\n"                                                  // 19
    "1 2 3 0 0 0 0 90 0\n";                                                       // 20

// kTinyBvh with the text `from` replaced by `to` (which must be there).
std::string tinyBvhWith(const std::string& from, const std::string& to) {
  std::string text = kTinyBvh;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// A joint map for kTinyBvh: head at the End Site, torso between pelvis and chest, the rest at
// the pelvis.
std::string tinyJointMap() {
  std::string text;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    const std::string& name = core::jointName(joint);
    const std::string sources = joint == core::kHead    ? "[chest/end]"
                                : joint == core::kTorso ? "[pelvis, chest]"
                                                        : "[pelvis]";
    text += name + ": " + sources + "\n";
  }
  return text;
}

void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tolerance,
                const std::string& what) {
  EXPECT_LT((actual - expected).norm(), tolerance)
      << what << ": (" << actual.transpose() << ") instead of (" << expected.transpose() << ")";
}

// The BvhError that loading `path` gives (fails the test if there is none).
BvhError loadError(const std::string& path, const BvhLoadOptions& options = BvhLoadOptions()) {
  try {
    loadBvh(path, options);
  } catch (const BvhError& error) {
    return error;
  } catch (const std::exception& error) {
    ADD_FAILURE() << path << ": not a BvhError: " << error.what();
    return BvhError(path, 0, "wrong exception");
  }
  ADD_FAILURE() << path << ": loaded without an error";
  return BvhError(path, 0, "no error");
}

void expectError(const BvhError& error, const std::string& file, int line,
                 const std::string& cause_word) {
  const std::string message = error.what();
  EXPECT_NE(message.find(file), std::string::npos) << message;
  if (line > 0) {
    EXPECT_EQ(error.line(), line) << message;
    EXPECT_NE(message.find(":" + std::to_string(line) + ":"), std::string::npos) << message;
  }
  EXPECT_NE(message.find(cause_word), std::string::npos)
      << "no '" << cause_word << "' in: " << message;
}

core::Skeleton skeletonWithAllJointsAt(const Eigen::Vector3d& position) {
  core::Skeleton skeleton;
  skeleton.positions.fill(position);
  skeleton.confidences.fill(1.0);
  return skeleton;
}

// ---- Hand-written BVH: parsing, Euler order, forward kinematics -------------------------------

TEST(BvhParser, ReadsHierarchyChannelsAndMotion) {
  TempDir dir;
  const BvhClip clip = parseBvh(dir.write("tiny.bvh", kTinyBvh));
  ASSERT_EQ(clip.joints.size(), 3u);
  EXPECT_EQ(clip.joints[0].name, "pelvis");
  EXPECT_EQ(clip.joints[1].name, "chest");
  EXPECT_EQ(clip.joints[2].name, "chest/end");
  EXPECT_EQ(clip.joints[2].parent, 1);
  EXPECT_EQ(clip.jointIndex("chest/end"), 2);
  EXPECT_EQ(clip.jointIndex("nothing"), -1);
  EXPECT_EQ(clip.channel_count, 9);
  EXPECT_EQ(clip.joints[1].first_channel, 6);
  EXPECT_EQ(clip.joints[1].channels,
            (std::vector<BvhChannel>{BvhChannel::kZrotation, BvhChannel::kXrotation,
                                     BvhChannel::kYrotation}));
  EXPECT_EQ(clip.frame_count, 2);
  EXPECT_DOUBLE_EQ(clip.frame_time, 0.5);
  EXPECT_DOUBLE_EQ(clip.frameValues(1)[7], 90.0);
}

TEST(BvhParser, RotationsFollowTheChannelOrder) {
  TempDir dir;
  const BvhClip clip = parseBvh(dir.write("tiny.bvh", kTinyBvh));
  // Frame 0: root at (10, 20, 30) turned Rz(90). chest = root + Rz(90) (1, 0, 0) = (10, 21, 30).
  // chest's "Zrotation Xrotation Yrotation" of 90 90 90 is Rz Rx Ry: (0, 0, 2) -> Ry (2, 0, 0)
  // -> Rx (2, 0, 0) -> Rz (0, 2, 0); then the root's Rz(90): (-2, 0, 0). (Any other order
  // gives (2, 0, 0) before the root's turn.)
  std::vector<Eigen::Vector3d> positions = bvhJointPositions(clip, 0);
  expectNear(positions[0], {10, 20, 30}, 1e-12, "root, frame 0");
  expectNear(positions[1], {10, 21, 30}, 1e-12, "chest, frame 0");
  expectNear(positions[2], {8, 21, 30}, 1e-12, "end site, frame 0");
  // Frame 1: root translated to (1, 2, 3), not turned; chest Rx(90): (0, 0, 2) -> (0, -2, 0).
  positions = bvhJointPositions(clip, 1);
  expectNear(positions[0], {1, 2, 3}, 1e-12, "root, frame 1");
  expectNear(positions[1], {2, 2, 3}, 1e-12, "chest, frame 1");
  expectNear(positions[2], {2, 0, 3}, 1e-12, "end site, frame 1");
  EXPECT_THROW(bvhJointPositions(clip, 2), std::out_of_range);
}

TEST(BvhParser, RootOffsetAddsToItsTranslationAndAnyChannelOrderWorks) {
  TempDir dir;
  // A root with an OFFSET, its rotation channels in XYZ order and its position channels after
  // them: the OFFSET adds to the translation, the rotation is Rx Ry Rz.
  const std::string text = tinyBvhWith(
      "  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
      "  OFFSET 100 0 0\n  CHANNELS 6 Xrotation Yrotation Zrotation Zposition Xposition Yposition");
  const BvhClip clip = parseBvh(dir.write("order.bvh", text));
  // Frame 0 values 10 20 30 90 0 0: Rx(10) Ry(20) Rz(30), position z = 90, x = 0, y = 0.
  // Frame 1 values 1 2 3 0 0 0: Rx(1) Ry(2) Rz(3), no translation.
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitX()) *
                                    Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitZ()))
                                       .toRotationMatrix();
  const std::vector<Eigen::Vector3d> positions = bvhJointPositions(clip, 0);
  expectNear(positions[0], {100, 0, 90}, 1e-12, "root");
  expectNear(positions[1], Eigen::Vector3d(100, 0, 90) + rotation * Eigen::Vector3d(1, 0, 0), 1e-12,
             "chest");
}

TEST(BvhParser, AcceptsCrlfAndCrLineEndsAndBlankLines) {
  TempDir dir;
  std::string crlf, cr;
  for (const char c : kTinyBvh) {
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    cr += c == '\n' ? '\r' : c;
  }
  const BvhClip reference = parseBvh(dir.write("lf.bvh", kTinyBvh));
  for (const std::string& text :
       {crlf, cr, tinyBvhWith("Frame Time: 0.5\n", "Frame Time: 0.5\n\n \t\n")}) {
    const BvhClip clip = parseBvh(dir.write("other.bvh", text));
    EXPECT_EQ(clip.values, reference.values);
    EXPECT_EQ(clip.joints.size(), reference.joints.size());
  }
  // Line numbers still count CRLF and CR line ends once each.
  for (const std::string& text : {crlf, cr}) {
    std::string bad = text;
    bad.replace(bad.find("1 2 3 0"), 1, "x");
    expectError(loadError(dir.write("bad_ends.bvh", bad)), "bad_ends.bvh", 20, "not a number");
  }
}

TEST(BvhLoader, ConvertsAxesScalesAndAveragesMappedJoints) {
  TempDir dir;
  BvhLoadOptions options;
  options.unit_scale = 0.5;
  options.joint_map_file = dir.write("tiny_map.yaml", tinyJointMap());
  const Motion motion = loadBvh(dir.write("tiny.bvh", kTinyBvh), options);
  EXPECT_EQ(motion.name, "tiny");
  EXPECT_DOUBLE_EQ(motion.frame_period, 0.5);
  ASSERT_EQ(motion.frames.size(), 2u);
  // BVH (x, y, z) -> world 0.5 * (x, -z, y). Frame 0: pelvis (10, 20, 30), chest (10, 21, 30),
  // chest/end (8, 21, 30).
  const core::Skeleton& skeleton = motion.frames[0];
  expectNear(skeleton.positions[core::kLeftHip], {5, -15, 10}, 1e-12, "pelvis");
  expectNear(skeleton.positions[core::kHead], {4, -15, 10.5}, 1e-12, "chest end site");
  expectNear(skeleton.positions[core::kTorso], {5, -15, 10.25}, 1e-12, "mean of pelvis, chest");
  EXPECT_EQ(skeleton.validJointCount(), core::kJointCount);
}

TEST(BvhLoader, SnapsTheFrameTimeToAWholeRate) {
  TempDir dir;
  BvhLoadOptions options;
  options.joint_map_file = dir.write("tiny_map.yaml", tinyJointMap());
  const std::map<std::string, double> expected = {{".0083333", 1.0 / 120},
                                                  {"0.008333", 1.0 / 120},
                                                  {"0.0333333", 1.0 / 30},
                                                  {"0.0123", 0.0123}};
  for (const auto& [written, period] : expected) {
    const Motion motion = loadBvh(
        dir.write("rate.bvh", tinyBvhWith("Frame Time: 0.5", "Frame Time: " + written)), options);
    EXPECT_DOUBLE_EQ(motion.frame_period, period) << written;
  }
}

// ---- Position channels on every joint, unit scale, centring ----------------------------------

// A skeleton whose every joint has position channels that repeat its OFFSET, as some MoCap
// exports write them: hips (the root, at (100, 17, -40)), spine 10 up, head 5 above it, the
// head's End Site 3 above that, and a leg (2, -9, 0) from the hips with an End Site 8 below.
// Frame 1 turns the hips by 90 degrees about BVH z. Read as absolute, the rest pose stands
// 35 units tall (head/end at 17 + 10 + 5 + 3 = 35, leg/end at 17 - 9 - 8 = 0); read as relative
// (offsets doubled), 59 (head/end at 17 + 20 + 10 + 3 = 50, leg/end at 17 - 18 - 8 = -9).
const std::string kEveryJointPositionsBvh =
    "HIERARCHY\n"
    "ROOT hips\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT spine\n"
    "  {\n"
    "    OFFSET 0 10 0\n"
    "    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "    JOINT head\n"
    "    {\n"
    "      OFFSET 0 5 0\n"
    "      CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "      End Site\n"
    "      {\n"
    "        OFFSET 0 3 0\n"
    "      }\n"
    "    }\n"
    "  }\n"
    "  JOINT leg\n"
    "  {\n"
    "    OFFSET 2 -9 0\n"
    "    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 -8 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.5\n"
    "100 17 -40 0 0 0  0 10 0 0 0 0  0 5 0 0 0 0  2 -9 0 0 0 0\n"
    "100 17 -40 90 0 0  0 10 0 0 0 0  0 5 0 0 0 0  2 -9.00001 0 0 0 0\n";

// kEveryJointPositionsBvh with the first `from` replaced by `to`.
std::string everyJointBvhWith(const std::string& from, const std::string& to) {
  std::string text = kEveryJointPositionsBvh;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// torso at the hips, neck at the spine joint, head at the head joint, the arms at the spine,
// hips at the hips, knees at the leg joint, feet at the leg's End Site.
std::string everyJointMap() {
  std::string text;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    const std::string& name = core::jointName(joint);
    std::string sources = "[spine]";
    if (joint == core::kHead) sources = "[head]";
    if (joint == core::kTorso || joint == core::kLeftHip || joint == core::kRightHip) sources = "[hips]";
    if (joint == core::kLeftKnee || joint == core::kRightKnee) sources = "[leg]";
    if (joint == core::kLeftFoot || joint == core::kRightFoot) sources = "[leg/end]";
    text += name + ": " + sources + "\n";
  }
  return text;
}

double distance(const core::Skeleton& skeleton, int a, int b) {
  return (skeleton.positions[a] - skeleton.positions[b]).norm();
}

// Neck-torso, head-neck, knee-hip, foot-knee in metres at `scale`, as the file's OFFSETs say
// (within frame 1's 0.00001 units of printing noise).
void expectOffsetBoneLengths(const core::Skeleton& skeleton, double scale, const std::string& what) {
  EXPECT_NEAR(distance(skeleton, core::kNeck, core::kTorso), 10 * scale, 1e-6) << what;
  EXPECT_NEAR(distance(skeleton, core::kHead, core::kNeck), 5 * scale, 1e-6) << what;
  EXPECT_NEAR(distance(skeleton, core::kLeftKnee, core::kLeftHip), std::sqrt(85.0) * scale, 1e-6)
      << what;
  EXPECT_NEAR(distance(skeleton, core::kLeftFoot, core::kLeftKnee), 8 * scale, 1e-6) << what;
}

// Every warning loadBvh gives, collected.
struct Warnings {
  std::vector<std::string> messages;
  std::function<void(const std::string&)> collector() {
    return [this](const std::string& message) { messages.push_back(message); };
  }
  std::string all() const {
    std::string text;
    for (const std::string& message : messages) text += message + "\n";
    return text;
  }
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(BvhPositions, ChannelsThatRepeatTheOffsetsAreAbsoluteAndBonesAreNotDoubled) {
  TempDir dir;
  const std::string path = dir.write("every_joint.bvh", kEveryJointPositionsBvh);
  const BvhClip clip = parseBvh(path);
  const BvhPositionsDetection detection = detectBvhPositions(clip);
  EXPECT_EQ(detection.positions, BvhPositions::kAbsolute) << detection.reason;
  EXPECT_FALSE(detection.ambiguous);
  // 3 joints below the root; the first named is the first in the file.
  EXPECT_TRUE(contains(detection.reason, "3 joints below the root")) << detection.reason;
  EXPECT_TRUE(contains(detection.reason, "'spine' (OFFSET (0 10 0), position channels (0 10 0)"))
      << detection.reason;

  // Forward kinematics by hand, frame 0 (no rotation): absolute, the OFFSETs once; relative,
  // twice.
  const std::vector<Eigen::Vector3d> absolute = bvhJointPositions(clip, 0, BvhPositions::kAbsolute);
  expectNear(absolute[clip.jointIndex("hips")], {100, 17, -40}, 1e-12, "hips");
  expectNear(absolute[clip.jointIndex("spine")], {100, 27, -40}, 1e-12, "spine, absolute");
  expectNear(absolute[clip.jointIndex("head/end")], {100, 35, -40}, 1e-12, "head/end, absolute");
  expectNear(absolute[clip.jointIndex("leg/end")], {102, 0, -40}, 1e-12, "leg/end, absolute");
  const std::vector<Eigen::Vector3d> relative = bvhJointPositions(clip, 0, BvhPositions::kRelative);
  expectNear(relative[clip.jointIndex("spine")], {100, 37, -40}, 1e-12, "spine, relative");
  expectNear(relative[clip.jointIndex("head/end")], {100, 50, -40}, 1e-12, "head/end, relative");
  EXPECT_EQ(bvhJointPositions(clip, 0, BvhPositions::kAuto), absolute);
  // The default of bvhJointPositions is BVH's own convention.
  EXPECT_EQ(bvhJointPositions(clip, 0), relative);

  BvhLoadOptions options;
  options.unit_scale = 0.05;
  options.joint_map_file = dir.write("map.yaml", everyJointMap());
  Warnings warnings;
  options.warn = warnings.collector();
  const Motion motion = loadBvh(path, options);
  ASSERT_EQ(motion.frames.size(), 2u);
  for (size_t frame = 0; frame < 2; ++frame) {
    expectOffsetBoneLengths(motion.frames[frame], 0.05, "auto, frame " + std::to_string(frame));
  }
  // One warning: the reading chosen, naming the file. The height (1.75 m) is plausible.
  ASSERT_EQ(warnings.messages.size(), 1u) << warnings.all();
  EXPECT_TRUE(contains(warnings.messages[0], path + ": ")) << warnings.all();
  EXPECT_TRUE(contains(warnings.messages[0], "read as absolute")) << warnings.all();

  // Forced to relative, every bone below the root is twice its OFFSET and the height warning
  // names the top and the bottom of the rest pose: 59 units * 0.05 = 2.95 m.
  options.positions = BvhPositions::kRelative;
  warnings.messages.clear();
  const Motion doubled = loadBvh(path, options);
  EXPECT_NEAR(distance(doubled.frames[0], core::kNeck, core::kTorso), 20 * 0.05, 1e-9);
  EXPECT_NEAR(distance(doubled.frames[0], core::kHead, core::kNeck), 10 * 0.05, 1e-9);
  ASSERT_EQ(warnings.messages.size(), 1u) << warnings.all();
  for (const char* part : {"2.95 m tall", "from 'leg/end' up to 'head/end'", "1.0..2.3 m",
                           "0.05 m per BVH unit", "read as relative"}) {
    EXPECT_TRUE(contains(warnings.messages[0], part)) << part << " in " << warnings.all();
  }

  // Forced to absolute: the same as auto, without a word.
  options.positions = BvhPositions::kAbsolute;
  warnings.messages.clear();
  const Motion forced = loadBvh(path, options);
  EXPECT_EQ(forced.frames[1].positions, motion.frames[1].positions);
  EXPECT_TRUE(warnings.messages.empty()) << warnings.all();
}

TEST(BvhPositions, ChannelsThatDifferFromTheOffsetsAreRelative) {
  TempDir dir;
  // Every joint below the root with zero position channels: the BVH convention, nothing added.
  std::string text = kEveryJointPositionsBvh;
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"  0 10 0 0 0 0  0 5 0 0 0 0  2 -9 0 0 0 0\n", "  0 0 0 0 0 0  0 0 0 0 0 0  0 0 0 0 0 0\n"},
           {"  0 10 0 0 0 0  0 5 0 0 0 0  2 -9.00001 0 0 0 0\n",
            "  0 0 0 0 0 0  0 0 0 0 0 0  0 0 0 0 0 0\n"}}) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  const std::string path = dir.write("zero_channels.bvh", text);
  const BvhPositionsDetection detection = detectBvhPositions(parseBvh(path));
  EXPECT_EQ(detection.positions, BvhPositions::kRelative);
  EXPECT_FALSE(detection.ambiguous);
  EXPECT_TRUE(contains(detection.reason, "do not repeat their OFFSETs (e.g. 'spine'"))
      << detection.reason;
  BvhLoadOptions options;
  options.unit_scale = 0.05;
  options.joint_map_file = dir.write("map.yaml", everyJointMap());
  Warnings warnings;
  options.warn = warnings.collector();
  expectOffsetBoneLengths(loadBvh(path, options).frames[0], 0.05, "zero channels, relative");
  EXPECT_TRUE(warnings.messages.empty()) << warnings.all();

  // Only the root has position channels (kTinyBvh): nothing to detect, relative, no reason.
  const BvhPositionsDetection tiny = detectBvhPositions(parseBvh(dir.write("tiny.bvh", kTinyBvh)));
  EXPECT_EQ(tiny.positions, BvhPositions::kRelative);
  EXPECT_TRUE(tiny.reason.empty()) << tiny.reason;
}

TEST(BvhPositions, SomeJointsRepeatingTheirOffsetsIsAmbiguousAndRelative) {
  TempDir dir;
  // The leg's channels are zero in frame 0 (not its OFFSET); spine and head repeat theirs.
  const std::string path =
      dir.write("mixed.bvh", everyJointBvhWith("0 5 0 0 0 0  2 -9 0 0 0 0\n", "0 5 0 0 0 0  0 0 0 0 0 0\n"));
  const BvhPositionsDetection detection = detectBvhPositions(parseBvh(path));
  EXPECT_EQ(detection.positions, BvhPositions::kRelative);
  EXPECT_TRUE(detection.ambiguous);
  for (const char* part : {"2 repeat their OFFSETs (e.g. 'spine'", "1 do not (e.g. 'leg'"}) {
    EXPECT_TRUE(contains(detection.reason, part)) << part << " in " << detection.reason;
  }
  BvhLoadOptions options;
  options.unit_scale = 0.05;
  options.joint_map_file = dir.write("map.yaml", everyJointMap());
  Warnings warnings;
  options.warn = warnings.collector();
  loadBvh(path, options);
  // The ambiguity, then the height: relative doubles spine and head (17 + 20 + 10 + 3 = 50 at
  // the top); the leg's zero channels keep leg/end at 17 - 9 - 8 = 0: 50 units = 2.5 m.
  ASSERT_EQ(warnings.messages.size(), 2u) << warnings.all();
  EXPECT_TRUE(contains(warnings.messages[0], "say absolute or relative")) << warnings.all();
  EXPECT_TRUE(contains(warnings.messages[1], "2.50 m tall")) << warnings.all();
}

TEST(BvhPositions, NamesParseAndTheDetectionToleratesPrintingNoise) {
  for (const BvhPositions positions :
       {BvhPositions::kAuto, BvhPositions::kRelative, BvhPositions::kAbsolute}) {
    EXPECT_EQ(parseBvhPositions(bvhPositionsName(positions)), positions);
  }
  try {
    parseBvhPositions("twice");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_TRUE(contains(error.what(), "'twice'")) << error.what();
    EXPECT_TRUE(contains(error.what(), "auto, relative or absolute")) << error.what();
  }
  TempDir dir;
  // Frame 1's leg reads -9.00001 against the OFFSET's -9 (within 1 % of the 9.2 units): still
  // repeating. -9.2 (2 %) is not: the leg then differs and the reading is ambiguous.
  EXPECT_EQ(detectBvhPositions(parseBvh(dir.write("noise.bvh", kEveryJointPositionsBvh))).positions,
            BvhPositions::kAbsolute);
  const BvhPositionsDetection off = detectBvhPositions(
      parseBvh(dir.write("off.bvh", everyJointBvhWith("2 -9.00001 0", "2 -9.2 0"))));
  EXPECT_TRUE(off.ambiguous) << off.reason;
  EXPECT_TRUE(contains(off.reason, "do not (e.g. 'leg'")) << off.reason;
}

TEST(BvhStature, RestPoseHeightFromTheLowestToTheHighestJoint) {
  TempDir dir;
  const BvhClip clip = parseBvh(dir.write("every_joint.bvh", kEveryJointPositionsBvh));
  // Frame 1 turns the hips by 90 degrees: the rest pose ignores rotations, so both frames agree.
  for (const int frame : {0, 1}) {
    const BvhStature absolute = bvhStature(clip, frame, BvhPositions::kAbsolute, 0.05);
    EXPECT_NEAR(absolute.height, 35 * 0.05, 1e-6);  // frame 1: 35.00001 units
    EXPECT_EQ(absolute.top, "head/end");
    EXPECT_EQ(absolute.bottom, "leg/end");
    EXPECT_NEAR(bvhStature(clip, frame, BvhPositions::kRelative, 0.05).height, 59 * 0.05, 1e-4);
  }
  EXPECT_NEAR(bvhStature(clip, 0, BvhPositions::kAuto, 0.05).height, 35 * 0.05, 1e-9);
  EXPECT_THROW(bvhStature(clip, 2, BvhPositions::kAuto, 0.05), std::out_of_range);
}

TEST(BvhLoader, UnitScaleScalesEveryLengthAndAShortSkeletonIsNamed) {
  TempDir dir;
  const std::string path = dir.write("every_joint.bvh", kEveryJointPositionsBvh);
  BvhLoadOptions options;
  options.joint_map_file = dir.write("map.yaml", everyJointMap());
  options.positions = BvhPositions::kAbsolute;
  Warnings warnings;
  options.warn = warnings.collector();
  for (const double scale : {0.05, 0.06}) {
    options.unit_scale = scale;
    const Motion motion = loadBvh(path, options);
    expectOffsetBoneLengths(motion.frames[0], scale, "scale " + std::to_string(scale));
    // World = scale * (x, -z, y): the hips at (100, 17, -40) units.
    expectNear(motion.frames[0].positions[core::kTorso], scale * Eigen::Vector3d(100, 40, 17),
               1e-9, "hips");
  }
  EXPECT_TRUE(warnings.messages.empty()) << warnings.all();  // 1.75 m and 2.1 m
  // Centimetres read as inches: 35 units * 0.01 = 0.35 m.
  options.unit_scale = 0.01;
  loadBvh(path, options);
  ASSERT_EQ(warnings.messages.size(), 1u) << warnings.all();
  EXPECT_TRUE(contains(warnings.messages[0], "0.35 m tall")) << warnings.all();
  EXPECT_TRUE(contains(warnings.messages[0], "'head/end'")) << warnings.all();
  options.unit_scale = 0.0;
  EXPECT_THROW(loadBvh(path, options), std::invalid_argument);
}

TEST(BvhMotionSource, NoCentreKeepsTheRootWhereTheFilePutsItAndTheSpecPassesTheOptions) {
  TempDir dir;
  const std::string path = dir.write("every_joint.bvh", kEveryJointPositionsBvh);
  MotionSourceOptions options;
  options.bvh.unit_scale = 0.05;
  options.bvh.joint_map_file = dir.write("map.yaml", everyJointMap());
  // The hips stay at (100, 17, -40) units in both frames: world (5, 2, 0.85).
  options.centre = false;
  const Motion kept = loadMotionSource(path, options);
  ASSERT_FALSE(kept.frames.empty());
  expectNear(kept.frames[0].positions[core::kTorso], {5, 2, 0.85}, 1e-9, "not centred");
  expectOffsetBoneLengths(kept.frames[0], 0.05, "motion source, auto");
  options.centre = true;
  const Motion centred = loadMotionSource(path, options);
  expectNear(centred.frames[0].positions[core::kTorso], {0, 0, 0.85}, 1e-9, "centred");
  // A built-in motion ignores the BVH options.
  options.bvh.unit_scale = 1e-6;
  EXPECT_FALSE(loadMotionSource("builtin:squats", options).frames.empty());

  // The same through the simulator's spec (as simulate_rig and the live simulator fill it).
  SimulationSpec spec;
  spec.rig_file = (configDirectory() / "rig_3_xtion.yaml").string();
  spec.errors_file = (configDirectory() / "nite_error_model.yaml").string();
  spec.motions = {path};
  spec.bvh.unit_scale = 0.05;
  spec.bvh.joint_map_file = options.bvh.joint_map_file;
  spec.bvh.skip_tpose = false;
  spec.bvh.positions = BvhPositions::kRelative;
  spec.centre_bvh = false;
  const RigSimulator simulator = makeSimulator(spec);
  const core::Skeleton& first = simulator.motion().frames.front();
  expectNear(first.positions[core::kTorso], {5, 2, 0.85}, 1e-9, "spec, not centred");
  EXPECT_NEAR(distance(first, core::kNeck, core::kTorso), 20 * 0.05, 1e-9) << "spec, relative";
}

// ---- Bad input: every error names the file, the line and the cause --------------------------

TEST(BvhErrors, MissingFile) {
  const std::string path = "/nonexistent/dir/walk.bvh";
  const BvhError error = loadError(path);
  expectError(error, path, 0, "cannot open");
  EXPECT_EQ(error.line(), 0);
}

TEST(BvhErrors, TruncatedMotion) {
  TempDir dir;
  const std::string path = dir.write("short.bvh", tinyBvhWith("Frames: 2", "Frames: 3"));
  expectError(loadError(path), "short.bvh", 21, "truncated");
  expectError(loadError(path), "short.bvh", 21, "2 of the 3 motion lines");
}

TEST(BvhErrors, TruncatedHierarchy) {
  TempDir dir;
  const std::string cut = kTinyBvh.substr(0, kTinyBvh.find("    End Site"));  // ends with line 9
  expectError(loadError(dir.write("cut.bvh", cut)), "cut.bvh", 10, "truncated");
  const std::string cut_before_motion = kTinyBvh.substr(0, kTinyBvh.find("MOTION"));
  expectError(loadError(dir.write("no_motion.bvh", cut_before_motion)), "no_motion.bvh", 16,
              "before MOTION");
  const std::string cut_in_offset = kTinyBvh.substr(0, kTinyBvh.find("0 2\n"));  // "OFFSET 0 "
  expectError(loadError(dir.write("cut_offset.bvh", cut_in_offset)), "cut_offset.bvh", 12,
              "truncated");
}

TEST(BvhErrors, WrongNumberOfValues) {
  TempDir dir;
  const std::string fewer =
      dir.write("fewer.bvh", tinyBvhWith("1 2 3 0 0 0 0 90 0", "1 2 3 0 0 0 0 90"));
  expectError(loadError(fewer), "fewer.bvh", 20, "has 8 values, expected 9");
  const std::string more =
      dir.write("more.bvh", tinyBvhWith("10 20 30 90 0 0 90 90 90", "10 20 30 90 0 0 90 90 90 1"));
  expectError(loadError(more), "more.bvh", 19, "has 10 values, expected 9");
  const std::string extra_line = dir.write("extra.bvh", kTinyBvh + "1 2 3 4 5 6 7 8 9\n");
  expectError(loadError(extra_line), "extra.bvh", 21, "more motion lines");
}

TEST(BvhErrors, NotANumberOrNotFinite) {
  TempDir dir;
  expectError(loadError(dir.write("word.bvh", tinyBvhWith("0 0 0 0 90 0", "0 0 0 0 ninety 0"))),
              "word.bvh", 20, "'ninety' of frame 1 is not a number");
  expectError(loadError(dir.write("glued.bvh", tinyBvhWith("90 90 90", "90 90 90x"))), "glued.bvh",
              19, "is not a number");
  expectError(loadError(dir.write("nan.bvh", tinyBvhWith("1 2 3 0", "1 nan 3 0"))), "nan.bvh", 20,
              "'nan' of frame 1 is not a finite number");
  expectError(loadError(dir.write("inf.bvh", tinyBvhWith("10 20 30", "10 -inf 30"))), "inf.bvh", 19,
              "not a finite number");
  expectError(loadError(dir.write("huge.bvh", tinyBvhWith("10 20 30", "10 1e999 30"))), "huge.bvh",
              19, "'1e999' of frame 0 is out of range");
  expectError(loadError(dir.write("offset.bvh", tinyBvhWith("OFFSET 1 0 0", "OFFSET 1 zero 0"))),
              "offset.bvh", 8, "OFFSET value 'zero' is not a number");
  expectError(loadError(dir.write("frames.bvh", tinyBvhWith("Frames: 2", "Frames: two"))),
              "frames.bvh", 17, "frame count 'two'");
}

TEST(BvhErrors, UnknownChannel) {
  TempDir dir;
  const std::string path =
      dir.write("channel.bvh", tinyBvhWith("CHANNELS 3 Zrotation Xrotation Yrotation",
                                           "CHANNELS 3 Zrotation Wrotation Yrotation"));
  expectError(loadError(path), "channel.bvh", 9, "unknown channel 'Wrotation'");
}

TEST(BvhErrors, OtherSyntaxErrors) {
  TempDir dir;
  expectError(loadError(dir.write("empty.bvh", "")), "empty.bvh", 1, "truncated");
  expectError(loadError(dir.write("junk.bvh", tinyBvhWith("  JOINT chest", "  JIONT chest"))),
              "junk.bvh", 6, "unexpected 'JIONT'");
  expectError(loadError(dir.write("brace.bvh", tinyBvhWith("ROOT pelvis\n{", "ROOT pelvis\n("))),
              "brace.bvh", 3, "expected '{'");
  expectError(loadError(dir.write("time.bvh", tinyBvhWith("Frame Time: 0.5", "Frame Time: 0"))),
              "time.bvh", 18, "positive");
}

// Numbers no capture writes are refused where they are written, before anything is sized by
// them (issue 16: a Frame Time of 1e300 ended in vector::reserve, values of 1e300 in a bag).
TEST(BvhErrors, BoundsOfTheNumbers) {
  TempDir dir;
  expectError(loadError(dir.write("slow.bvh", tinyBvhWith("Frame Time: 0.5", "Frame Time: 1e300"))),
              "slow.bvh", 18, "Frame Time '1e300' s must be at least 0.0001 s (10 kHz) and at most 60 s");
  expectError(loadError(dir.write("fast.bvh", tinyBvhWith("Frame Time: 0.5", "Frame Time: 1e-9"))),
              "fast.bvh", 18, "Frame Time '1e-9'");
  expectError(loadError(dir.write("day.bvh", tinyBvhWith("Frames: 2\nFrame Time: 0.5",
                                                         "Frames: 2000000\nFrame Time: 0.05"))),
              "day.bvh", 18, "2000000 frames of 0.05 s last 100000 s; a clip lasts at most 86400 s");
  expectError(loadError(dir.write("none.bvh", tinyBvhWith("Frames: 2", "Frames: 0"))), "none.bvh",
              18, "Frames: 0: the file holds no motion");
  // Line 19 is "10 20 30 90 0 0 90 90 90": the 4th value starts at column 10.
  expectError(loadError(dir.write("value.bvh", tinyBvhWith("10 20 30 90", "10 20 30 1e300"))),
              "value.bvh", 19,
              "column 10: value 4 '1e300' of frame 0 is beyond +-1e6, more than any capture writes "
              "(a damaged file?) (Zrotation of joint 'pelvis')");
  expectError(loadError(dir.write("offset.bvh", tinyBvhWith("OFFSET 1 0 0", "OFFSET 1 -2e6 0"))),
              "offset.bvh", 8, "column 14: OFFSET value '-2e6' is beyond +-1e6");
  expectError(loadError(dir.write("channels.bvh", tinyBvhWith("CHANNELS 3 Z", "CHANNELS 7 Z"))),
              "channels.bvh", 9, "channel count 7 of joint 'chest' is more than the 6");
  expectError(loadError(dir.write("twice.bvh", tinyBvhWith("JOINT chest", "JOINT pelvis"))),
              "twice.bvh", 6, "joint 'pelvis' is defined twice");
}

TEST(BvhErrors, JointMapProblemsNameTheMapFileAndLine) {
  TempDir dir;
  const std::string bvh = dir.write("tiny.bvh", kTinyBvh);
  BvhLoadOptions options;
  std::string map = tinyJointMap();

  options.joint_map_file =
      dir.write("unknown_bvh_joint.yaml",
                map.replace(map.find("neck: [pelvis]"), 14, "neck: [pelvis, Neck1]"));
  BvhError error = loadError(bvh, options);
  expectError(error, "unknown_bvh_joint.yaml", 2, "BVH joint 'Neck1' (for 'neck') is not in");
  EXPECT_NE(std::string(error.what()).find("tiny.bvh"), std::string::npos) << error.what();

  map = tinyJointMap();
  options.joint_map_file =
      dir.write("bad_skeleton_joint.yaml", map.replace(map.find("left_elbow"), 10, "left_toe"));
  expectError(loadError(bvh, options), "bad_skeleton_joint.yaml", 5,
              "'left_toe' is not one of the 15 skeleton joints");

  map = tinyJointMap();
  options.joint_map_file = dir.write("missing_joint.yaml", map.substr(0, map.find("right_foot")));
  expectError(loadError(bvh, options), "missing_joint.yaml", 0,
              "no entry for skeleton joint 'right_foot'");

  options.joint_map_file = dir.write("twice.yaml", tinyJointMap() + "head: [pelvis]\n");
  expectError(loadError(bvh, options), "twice.yaml", 16, "mapped twice");

  map = tinyJointMap();
  options.joint_map_file = dir.write("empty_list.yaml", map.replace(map.find("[pelvis]"), 8, "[]"));
  expectError(loadError(bvh, options), "empty_list.yaml", 2, "needs a BVH joint");

  options.joint_map_file = dir.write("not_yaml.yaml", "head: [pelvis\nneck: pelvis\n");
  expectError(loadError(bvh, options), "not_yaml.yaml", 0, "not valid YAML");

  options.joint_map_file = (fs::path(bvh).parent_path() / "no_such_map.yaml").string();
  expectError(loadError(bvh, options), "no_such_map.yaml", 0, "cannot open the joint map file");

  // Without a map file, a file that is not CMU's has no built-in map.
  expectError(loadError(bvh), "tiny.bvh", 0, "no built-in joint map fits");
}

TEST(BvhErrors, EveryTruncationGivesABvhErrorOrTheWholeClip) {
  TempDir dir;
  BvhLoadOptions options;
  options.joint_map_file = dir.write("tiny_map.yaml", tinyJointMap());
  const size_t complete = kTinyBvh.size() - 1;  // all but the last line end
  for (size_t length = 0; length < kTinyBvh.size(); ++length) {
    const std::string path = dir.write("cut.bvh", kTinyBvh.substr(0, length));
    try {
      const Motion motion = loadBvh(path, options);
      EXPECT_GE(length, complete) << "a clip cut to " << length << " characters loaded";
      EXPECT_EQ(motion.frames.size(), 2u);
    } catch (const BvhError& error) {
      EXPECT_LT(length, complete) << error.what();
      EXPECT_NE(std::string(error.what()).find("cut.bvh:"), std::string::npos) << error.what();
    }
  }
}

// ---- The CMU clips -------------------------------------------------------------------------

TEST(CmuClips, FrameCountPeriodAndTPose) {
  SKIP_WITHOUT_CMU_CLIPS();
  BvhLoadOptions keep_tpose;
  keep_tpose.skip_tpose = false;
  for (const fs::path& path : cmuFiles()) {
    const int frames = framesLineOf(path);
    ASSERT_GT(frames, 0) << path;
    const Motion all = loadBvh(path.string(), keep_tpose);
    const Motion motion = loadBvh(path.string());
    EXPECT_EQ(all.frames.size(), size_t(frames)) << path;
    EXPECT_EQ(motion.frames.size(), size_t(frames - (startsWithTPose(path) ? 1 : 0))) << path;
    EXPECT_NEAR(motion.frame_period, 1.0 / 120.0, 1e-12) << path;
    EXPECT_EQ(motion.name, path.stem().string());
    // The frames after the T-pose are the same either way.
    const size_t skipped = all.frames.size() - motion.frames.size();
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      EXPECT_EQ(motion.frames[0].positions[joint], all.frames[skipped].positions[joint]) << path;
    }
  }
}

TEST(CmuClips, BoneLengthsStayConstant) {
  SKIP_WITHOUT_CMU_CLIPS();
  const std::vector<std::pair<int, int>> bones = {{core::kLeftShoulder, core::kLeftElbow},
                                                  {core::kLeftElbow, core::kLeftHand},
                                                  {core::kRightShoulder, core::kRightElbow},
                                                  {core::kRightElbow, core::kRightHand},
                                                  {core::kLeftHip, core::kLeftKnee},
                                                  {core::kLeftKnee, core::kLeftFoot},
                                                  {core::kRightHip, core::kRightKnee},
                                                  {core::kRightKnee, core::kRightFoot},
                                                  {core::kNeck, core::kHead}};
  for (const fs::path& path : cmuFiles()) {
    const Motion motion = loadBvh(path.string());
    for (const auto& [a, b] : bones) {
      double shortest = 1e9, longest = 0.0;
      for (const core::Skeleton& skeleton : motion.frames) {
        const double length = (skeleton.positions[a] - skeleton.positions[b]).norm();
        shortest = std::min(shortest, length);
        longest = std::max(longest, length);
      }
      EXPECT_LT(longest - shortest, 0.001)
          << path.stem() << " " << core::jointName(a) << "-" << core::jointName(b);
      EXPECT_GT(shortest, 0.05) << path.stem() << " " << core::jointName(a) << "-"
                                << core::jointName(b);
    }
  }
}

TEST(CmuClips, PersonStandsUpright) {
  SKIP_WITHOUT_CMU_CLIPS();
  for (const fs::path& path : cmuFiles()) {
    const Motion motion = loadBvh(path.string());
    const core::Skeleton& first = motion.frames.front();
    const double head = first.positions[core::kHead].z();
    const double torso = first.positions[core::kTorso].z();
    const double lowest_foot =
        std::min(first.positions[core::kLeftFoot].z(), first.positions[core::kRightFoot].z());
    const double highest_foot =
        std::max(first.positions[core::kLeftFoot].z(), first.positions[core::kRightFoot].z());
    EXPECT_GT(head, torso + 0.2) << path.stem();
    EXPECT_GT(torso, highest_foot + 0.5) << path.stem();
    // Ankle to head centre: 1.26 - 1.38 m in these clips.
    EXPECT_GT(head - lowest_foot, 1.2) << path.stem();
    EXPECT_LT(head - lowest_foot, 1.6) << path.stem();
    // Stature: the head's End Site (its top; 05_06 gives it a zero offset, so there it is the
    // Head joint) above the capture floor, z = 0: 1.41 - 1.56 m.
    const BvhClip clip = parseBvh(path.string());
    const int frame = startsWithTPose(path) ? 1 : 0;
    const double head_top =
        0.056444 * bvhJointPositions(clip, frame)[clip.jointIndex("Head/end")].y();
    EXPECT_GT(head_top, 1.4) << path.stem();
    EXPECT_LT(head_top, 2.0) << path.stem();
  }
}

TEST(CmuClips, StandPlausiblyTallAndLoadWithoutWarnings) {
  SKIP_WITHOUT_CMU_CLIPS();
  for (const fs::path& path : cmuFiles()) {
    const BvhClip clip = parseBvh(path.string());
    // Only the root has position channels: nothing for the detection to decide.
    const BvhPositionsDetection detection = detectBvhPositions(clip);
    EXPECT_EQ(detection.positions, BvhPositions::kRelative) << path.stem();
    EXPECT_TRUE(detection.reason.empty()) << path.stem() << ": " << detection.reason;
    // Rest pose, toes to head top: measured 1.35 (05_06, whose Head End Site has a zero
    // offset) to 1.51 m.
    const BvhStature stature = bvhStature(clip, 0, BvhPositions::kAuto, 0.056444);
    std::printf("%s: %.3f m from %s to %s\n", path.stem().c_str(), stature.height,
                stature.bottom.c_str(), stature.top.c_str());
    EXPECT_GT(stature.height, 1.3) << path.stem();
    EXPECT_LT(stature.height, 1.6) << path.stem();
    EXPECT_TRUE(stature.top == "Head/end" || stature.top == "Head") << path.stem() << stature.top;
    BvhLoadOptions options;
    Warnings warnings;
    options.warn = warnings.collector();
    loadBvh(path.string(), options);
    EXPECT_TRUE(warnings.messages.empty()) << path.stem() << ": " << warnings.all();
  }
}

TEST(CmuClips, LeftShoulderIsOnTheLeftWhileWalkingForward) {
  SKIP_WITHOUT_CMU_CLIPS();
  // Clips that move forward at the start, and for how long (s): walks and forward jumps.
  const std::map<std::string, double> walks = {{"131_01", 6.0}, {"131_02", 8.0}, {"01_01", 8.0}};
  int checked = 0;
  for (const fs::path& path : cmuFiles()) {
    if (walks.count(path.stem().string()) == 0) continue;
    ++checked;
    const Motion motion = loadBvh(path.string());
    const int last = int(walks.at(path.stem().string()) / motion.frame_period);
    ASSERT_LT(last, int(motion.frames.size())) << path.stem();
    Eigen::Vector2d facing = Eigen::Vector2d::Zero();
    for (int frame = 0; frame <= last; ++frame) {
      const core::Skeleton& skeleton = motion.frames[frame];
      // left x up = forward in a right-handed, z-up frame (y left of x forward).
      const Eigen::Vector3d left =
          skeleton.positions[core::kLeftShoulder] - skeleton.positions[core::kRightShoulder];
      facing += left.cross(Eigen::Vector3d::UnitZ()).head<2>().normalized();
    }
    const Eigen::Vector2d walked =
        (motion.frames[last].positions[core::kTorso] - motion.frames[0].positions[core::kTorso])
            .head<2>();
    EXPECT_GT(walked.norm(), 1.0) << path.stem();
    EXPECT_GT(walked.normalized().dot(facing.normalized()), 0.9)
        << path.stem() << ": walked (" << walked.transpose() << "), faced ("
        << facing.normalized().transpose() << ")";
  }
  EXPECT_EQ(checked, 3) << "expected 131_01, 131_02 and 01_01 in " << cmuDirectory();
}

TEST(CmuClips, ConfigMapsEqualTheBuiltInMaps) {
  SKIP_WITHOUT_CMU_CLIPS();
  std::set<std::string> maps_used;
  for (const fs::path& path : cmuFiles()) {
    const BvhClip clip = parseBvh(path.string());
    ASSERT_TRUE(fs::is_directory(configDirectory()))
        << configDirectory() << " not found: run the test from the package directory";
    BvhLoadOptions options;
    options.joint_map_file =
        (configDirectory() /
         (clip.jointIndex("LeftUpLeg") >= 0 ? "bvh_map_cmu.yaml" : "bvh_map_cmu_3dsmax.yaml"))
            .string();
    maps_used.insert(options.joint_map_file);
    const Motion from_file = loadBvh(path.string(), options);
    const Motion built_in = loadBvh(path.string());
    ASSERT_EQ(from_file.frames.size(), built_in.frames.size()) << path.stem();
    for (size_t frame = 0; frame < built_in.frames.size(); frame += 97) {
      for (int joint = 0; joint < core::kJointCount; ++joint) {
        ASSERT_EQ(from_file.frames[frame].positions[joint], built_in.frames[frame].positions[joint])
            << path.stem() << " frame " << frame << " " << core::jointName(joint);
      }
    }
  }
  EXPECT_EQ(maps_used.size(), 2u) << "both naming styles should be among the clips";
}

TEST(CmuClips, TorsoIsHalfwayBetweenHipsAndNeck) {
  SKIP_WITHOUT_CMU_CLIPS();
  for (const fs::path& path : cmuFiles()) {
    const Motion motion = loadBvh(path.string());
    double sum = 0.0;
    for (const core::Skeleton& skeleton : motion.frames) {
      const Eigen::Vector3d hips =
          (skeleton.positions[core::kLeftHip] + skeleton.positions[core::kRightHip]) / 2;
      const Eigen::Vector3d trunk = skeleton.positions[core::kNeck] - hips;
      sum += (skeleton.positions[core::kTorso] - hips).dot(trunk) / trunk.squaredNorm();
    }
    EXPECT_NEAR(sum / motion.frames.size(), 0.5, 0.05) << path.stem();
  }
}

// The load time is printed, not judged (a timed assertion on this shared machine is noise:
// 1.04 s instrumented by the sanitizer job).
TEST(CmuClips, LoadsALongClip) {
  SKIP_WITHOUT_CMU_CLIPS();
  const fs::path path = cmuDirectory() / "13_29_f1800-4592.bvh";
  if (!fs::exists(path)) GTEST_SKIP() << path << " is missing";
  const auto start = std::chrono::steady_clock::now();
  const Motion motion = loadBvh(path.string());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(motion.frames.size(), 2793u);
  std::printf("%s: %zu frames loaded in %.3f s\n", path.filename().c_str(), motion.frames.size(), seconds);
}

// ---- Motion: resampling and centring --------------------------------------------------------

// `count` frames at 120 Hz; every joint at (1 + t, 2 - 0.5 t, 1) at time t.
Motion linearMotion(int count) {
  Motion motion;
  motion.name = "line";
  motion.frame_period = 1.0 / 120.0;
  for (int frame = 0; frame < count; ++frame) {
    const double t = frame * motion.frame_period;
    motion.frames.push_back(skeletonWithAllJointsAt({1 + t, 2 - 0.5 * t, 1}));
  }
  return motion;
}

TEST(MotionResampling, LinearMotionAt30And20Hz) {
  // 121 frames: exactly 1 s. 30 Hz: 31 frames, 20 Hz: 21 frames; both land on source frames.
  // 7 Hz lands between them: 8 frames (0 .. 1 s).
  for (const auto& [rate, frames] :
       std::vector<std::pair<double, size_t>>{{30, 31}, {20, 21}, {7, 8}}) {
    const Motion motion = resampled(linearMotion(121), rate);
    ASSERT_EQ(motion.frames.size(), frames) << rate << " Hz";
    EXPECT_DOUBLE_EQ(motion.frame_period, 1.0 / rate);
    EXPECT_EQ(motion.name, "line");
    for (size_t frame = 0; frame < frames; ++frame) {
      const double t = frame / rate;
      for (int joint = 0; joint < core::kJointCount; ++joint) {
        expectNear(motion.frames[frame].positions[joint], {1 + t, 2 - 0.5 * t, 1}, 1e-12,
                   std::to_string(rate) + " Hz frame " + std::to_string(frame));
      }
      EXPECT_EQ(motion.frames[frame].validJointCount(), core::kJointCount);
    }
  }
  // 119 frames (0.9833 s): at 30 Hz the frame at 1 s would be after the end, so 30 frames.
  EXPECT_EQ(resampled(linearMotion(119), 30).frames.size(), 30u);
  EXPECT_EQ(resampled(linearMotion(1), 30).frames.size(), 1u);
}

TEST(MotionResampling, RejectsBadRatesAndEmptyMotions) {
  EXPECT_THROW(resampled(linearMotion(10), 0.0), std::invalid_argument);
  EXPECT_THROW(resampled(linearMotion(10), -30.0), std::invalid_argument);
  EXPECT_THROW(resampled(linearMotion(10), std::nan("")), std::invalid_argument);
  EXPECT_THROW(resampled(Motion(), 30.0), std::invalid_argument);
}

TEST(MotionCentring, PutsTheMeanTorsoAboveTheOriginAndKeepsHeights) {
  Motion motion;
  for (int frame = 0; frame < 4; ++frame) {
    core::Skeleton skeleton = skeletonWithAllJointsAt({5, -3, 0.2 * frame});
    skeleton.positions[core::kTorso] = {2.0 + frame, -1.0, 1.0 + frame};  // mean (3.5, -1)
    motion.frames.push_back(skeleton);
  }
  const Motion centred = centredOnOrigin(motion);
  ASSERT_EQ(centred.frames.size(), 4u);
  Eigen::Vector3d mean_torso = Eigen::Vector3d::Zero();
  for (int frame = 0; frame < 4; ++frame) {
    mean_torso += centred.frames[frame].positions[core::kTorso] / 4;
    expectNear(centred.frames[frame].positions[core::kTorso], {frame - 1.5, 0.0, 1.0 + frame},
               1e-12, "torso");
    expectNear(centred.frames[frame].positions[core::kHead], {1.5, -2, 0.2 * frame}, 1e-12, "head");
  }
  EXPECT_NEAR(mean_torso.x(), 0.0, 1e-12);
  EXPECT_NEAR(mean_torso.y(), 0.0, 1e-12);
  EXPECT_TRUE(centredOnOrigin(Motion()).frames.empty());
}

TEST(MotionCentring, CmuClipEndsUpAroundTheOrigin) {
  SKIP_WITHOUT_CMU_CLIPS();
  const Motion motion = loadBvh(cmuFiles().front().string());
  const Motion centred = centredOnOrigin(resampled(motion, 30.0));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const core::Skeleton& skeleton : centred.frames) mean += skeleton.positions[core::kTorso];
  mean /= double(centred.frames.size());
  EXPECT_NEAR(mean.x(), 0.0, 1e-9);
  EXPECT_NEAR(mean.y(), 0.0, 1e-9);
  EXPECT_NEAR(centred.frames[0].positions[core::kHead].z(),
              motion.frames[0].positions[core::kHead].z(), 1e-12);
}

}  // namespace
