#include "skeleton_fusion/sim/bvh_loader.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "skeleton_fusion/config/joint_map_file.h"

namespace skeleton_fusion::sim {

namespace {

using core::kJointCount;

// The built-in joint maps: the same tables as config/bvh_map_cmu.yaml and
// config/bvh_map_cmu_3dsmax.yaml (a test checks that both give the same motion), kept here so
// that loading needs no file besides the BVH. Why each joint is chosen: see those files.
const char* const kCmuMotionBuilderMap = R"yaml(
head: [Head]
neck: [Neck1]
torso: [Spine]
left_shoulder: [LeftArm]
left_elbow: [LeftForeArm]
left_hand: [LeftHand]
right_shoulder: [RightArm]
right_elbow: [RightForeArm]
right_hand: [RightHand]
left_hip: [LeftUpLeg]
left_knee: [LeftLeg]
left_foot: [LeftFoot]
right_hip: [RightUpLeg]
right_knee: [RightLeg]
right_foot: [RightFoot]
)yaml";

const char* const kCmu3dsMaxMap = R"yaml(
head: [Head]
neck: [Neck]
torso: [Chest]
left_shoulder: [LeftShoulder]
left_elbow: [LeftElbow]
left_hand: [LeftWrist]
right_shoulder: [RightShoulder]
right_elbow: [RightElbow]
right_hand: [RightWrist]
left_hip: [LeftHip]
left_knee: [LeftKnee]
left_foot: [LeftAnkle]
right_hip: [RightHip]
right_knee: [RightKnee]
right_foot: [RightAnkle]
)yaml";

std::string readWholeFile(const std::string& path, const std::string& what) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw BvhError(path, 0, "cannot open the " + what + ": " + std::strerror(errno));
  }
  std::string text;
  char buffer[1 << 16];
  size_t count;
  while ((count = std::fread(buffer, 1, sizeof(buffer), file)) > 0) text.append(buffer, count);
  const bool failed = std::ferror(file) != 0;
  const int error = errno;
  std::fclose(file);
  if (failed) throw BvhError(path, 0, "cannot read the " + what + ": " + std::strerror(error));
  return text;
}

// The largest magnitude of an OFFSET or a channel value: a km in mm, or 2,777 turns in degrees.
// No capture writes more; a bigger number is a damaged file (and would overflow the sums).
constexpr double kMaxBvhValue = 1e6;
// s; a Frame Time outside is no capture's (10 kHz .. one frame a minute).
constexpr double kMinFrameTime = 1e-4, kMaxFrameTime = 60.0;
// s; a clip of Frames x Frame Time longer than a day is refused.
constexpr double kMaxClipDuration = 86400.0;
// A joint has at most three position and three rotation channels.
constexpr int kMaxJointChannels = 6;

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
bool isLineEnd(char c) { return c == '\n' || c == '\r'; }

// Empty when `token` is a finite number as BVH writes it ("-1.5", ".0083333", "+2", "1e-3"),
// which is then in *value; otherwise what is wrong with it. std::from_chars: fast and
// independent of the locale, unlike strtod.
std::string numberProblem(std::string_view token, double* value) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first != last && *first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, *value);
  if (end != last || (error != std::errc() && error != std::errc::result_out_of_range)) {
    return "is not a number";
  }
  if (error == std::errc::result_out_of_range) return "is out of range";
  if (!std::isfinite(*value)) return "is not a finite number";
  return {};
}

bool parseCount(std::string_view token, int* value) {
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), *value);
  return error == std::errc() && end == token.data() + token.size() && *value >= 0;
}

std::string quoted(std::string_view token) { return "'" + std::string(token) + "'"; }

// The BVH text read token by token, counting lines (LF, CRLF or a lone CR ends a line).
class BvhReader {
 public:
  BvhReader(const std::string& path, const std::string& text)
      : path_(path), next_(text.data()), end_(text.data() + text.size()) {}

  int line() const { return line_; }
  // 1-based column of `token`, a view into the text on the current line.
  int column(std::string_view token) const { return int(token.data() - line_start_) + 1; }
  [[noreturn]] void fail(const std::string& cause) const { throw BvhError(path_, line_, cause); }

  // Skips blanks and line ends; true when nothing but them is left.
  bool atEnd() {
    while (next_ != end_ && (isBlank(*next_) || isLineEnd(*next_))) {
      if (isLineEnd(*next_)) {
        skipLineEnd();
      } else {
        ++next_;
      }
    }
    return next_ == end_;
  }

  // The next whitespace-separated token, on any line; empty at the end of the text.
  std::string_view token() {
    if (atEnd()) return {};
    return tokenHere();
  }

  // The next token, failing with "file ends where <what> was expected" at the end of the text.
  std::string_view expectToken(const std::string& what) {
    const std::string_view next = token();
    if (next.empty()) fail("the file ends where " + what + " was expected (truncated file?)");
    return next;
  }

  void expectKeyword(std::string_view keyword) {
    const std::string_view next = expectToken(quoted(keyword));
    if (next != keyword) fail("expected " + quoted(keyword) + ", found " + quoted(next));
  }

  double expectNumber(const std::string& what) {
    const std::string_view next = expectToken(what);
    double value;
    std::string problem = numberProblem(next, &value);
    if (problem.empty() && std::abs(value) > kMaxBvhValue) problem = beyondBound();
    if (!problem.empty()) fail("column " + std::to_string(column(next)) + ": " + what + " " + quoted(next) + " " + problem);
    return value;
  }

  static std::string beyondBound() {
    return "is beyond +-1e6, more than any capture writes (a damaged file?)";
  }

  int expectCount(const std::string& what) {
    const std::string_view next = expectToken(what);
    int value;
    if (!parseCount(next, &value)) fail(what + " " + quoted(next) + " is not a whole number >= 0");
    return value;
  }

  // The next token on the current line, or empty at the line's end (which is not consumed).
  std::string_view tokenOnLine() {
    while (next_ != end_ && isBlank(*next_)) ++next_;
    if (next_ == end_ || isLineEnd(*next_)) return {};
    return tokenHere();
  }

 private:
  std::string_view tokenHere() {
    const char* start = next_;
    while (next_ != end_ && !isBlank(*next_) && !isLineEnd(*next_) && *next_ != '\0') ++next_;
    if (next_ == start) fail("unexpected character code " + std::to_string(int(*next_)));
    return {start, size_t(next_ - start)};
  }

  void skipLineEnd() {
    if (*next_ == '\r' && next_ + 1 != end_ && next_[1] == '\n') ++next_;
    ++next_;
    ++line_;
    line_start_ = next_;
  }

  const std::string& path_;
  const char* next_;
  const char* end_;
  int line_ = 1;
  const char* line_start_ = next_;
};

// 0, 1, 2 for X, Y, Z.
int channelAxis(BvhChannel channel) { return int(channel) % 3; }
bool isPositionChannel(BvhChannel channel) { return int(channel) < 3; }

bool hasPositionChannels(const BvhJoint& joint) {
  return std::any_of(joint.channels.begin(), joint.channels.end(), isPositionChannel);
}

// A joint's translation from its parent at a frame's channel values (see BvhPositions).
Eigen::Vector3d localTranslation(const BvhJoint& joint, const double* values, bool absolute) {
  Eigen::Vector3d translation = joint.offset;
  for (size_t k = 0; k < joint.channels.size(); ++k) {
    if (!isPositionChannel(joint.channels[k])) continue;
    const double value = values[joint.first_channel + k];
    const int axis = channelAxis(joint.channels[k]);
    translation[axis] = absolute ? value : translation[axis] + value;
  }
  return translation;
}

// kAbsolute or kRelative: kAuto resolved for this clip.
bool readsAbsolute(const BvhClip& clip, BvhPositions positions) {
  if (positions == BvhPositions::kAuto) positions = detectBvhPositions(clip).positions;
  return positions == BvhPositions::kAbsolute;
}

std::string vectorText(const Eigen::Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof(text), "(%g %g %g)", v.x(), v.y(), v.z());
  return text;
}

bool channelFromName(std::string_view name, BvhChannel* channel) {
  static const std::array<std::pair<std::string_view, BvhChannel>, 6> kNames = {{
      {"Xposition", BvhChannel::kXposition},
      {"Yposition", BvhChannel::kYposition},
      {"Zposition", BvhChannel::kZposition},
      {"Xrotation", BvhChannel::kXrotation},
      {"Yrotation", BvhChannel::kYrotation},
      {"Zrotation", BvhChannel::kZrotation},
  }};
  for (const auto& [known, value] : kNames) {
    if (name == known) {
      *channel = value;
      return true;
    }
  }
  return false;
}

// " (Xrotation of joint 'Hips')": what the motion line's value `index` is.
std::string channelText(const BvhClip& clip, int index) {
  static const char* const kNames[] = {"Xposition", "Yposition", "Zposition",
                                       "Xrotation", "Yrotation", "Zrotation"};
  for (const BvhJoint& joint : clip.joints) {
    const int k = index - joint.first_channel;
    if (k >= 0 && k < int(joint.channels.size())) {
      return std::string(" (") + kNames[int(joint.channels[k])] + " of joint " + quoted(joint.name) + ")";
    }
  }
  return {};
}

// HIERARCHY .. up to and including the MOTION keyword.
void readHierarchy(BvhReader& reader, BvhClip& clip) {
  reader.expectKeyword("HIERARCHY");
  std::vector<int> open;  // joints whose '}' is still to come, innermost last
  std::vector<bool> is_end_site;
  const auto openJoint = [&](std::string name, int parent, bool end_site) {
    if (clip.jointIndex(name) >= 0) {
      reader.fail("joint " + quoted(name) + " is defined twice: a joint map could not tell them "
                  "apart; rename one");
    }
    reader.expectKeyword("{");
    BvhJoint joint;
    joint.name = std::move(name);
    joint.parent = parent;
    joint.first_channel = clip.channel_count;
    clip.joints.push_back(joint);
    is_end_site.push_back(end_site);
    open.push_back(int(clip.joints.size()) - 1);
  };
  while (true) {
    if (open.empty()) {
      const std::string_view keyword = reader.token();
      if (keyword.empty()) reader.fail("the file ends before MOTION (truncated file?)");
      if (keyword == "MOTION" && !clip.joints.empty()) return;
      if (keyword != "ROOT") {
        reader.fail("expected " + std::string(clip.joints.empty() ? "ROOT" : "ROOT or MOTION") +
                    ", found " + quoted(keyword));
      }
      openJoint(std::string(reader.expectToken("the ROOT's name")), -1, false);
      continue;
    }
    const int current = open.back();
    const std::string current_name = clip.joints[current].name;
    const std::string_view keyword = reader.token();
    if (keyword.empty()) {
      reader.fail("the file ends inside joint '" + current_name +
                  "' of the HIERARCHY (truncated file?)");
    } else if (keyword == "}") {
      open.pop_back();
    } else if (keyword == "OFFSET") {
      Eigen::Vector3d offset;
      for (int axis = 0; axis < 3; ++axis) offset[axis] = reader.expectNumber("OFFSET value");
      clip.joints[current].offset = offset;
    } else if (keyword == "CHANNELS") {
      if (is_end_site[current]) reader.fail("an End Site has no CHANNELS");
      if (!clip.joints[current].channels.empty()) {
        reader.fail("second CHANNELS line for joint '" + current_name + "'");
      }
      const int count = reader.expectCount("channel count");
      if (count > kMaxJointChannels) {
        reader.fail("channel count " + std::to_string(count) + " of joint '" + current_name +
                    "' is more than the " + std::to_string(kMaxJointChannels) +
                    " a joint can have (X/Y/Z position and rotation)");
      }
      for (int k = 0; k < count; ++k) {
        const std::string_view name = reader.expectToken("a channel name");
        BvhChannel channel;
        if (!channelFromName(name, &channel)) {
          reader.fail("unknown channel " + quoted(name) + " (expected one of X/Y/Z position or " +
                      "X/Y/Z rotation, e.g. 'Zrotation')");
        }
        clip.joints[current].channels.push_back(channel);
      }
      // Channels are numbered in file order, which is the order of the joints' CHANNELS lines.
      clip.joints[current].first_channel = clip.channel_count;
      clip.channel_count += count;
    } else if (keyword == "JOINT" || keyword == "End") {
      if (is_end_site[current]) reader.fail("an End Site has no child joints");
      if (keyword == "JOINT") {
        openJoint(std::string(reader.expectToken("the JOINT's name")), current, false);
      } else {
        reader.expectKeyword("Site");
        openJoint(current_name + "/end", current, true);
      }
    } else {
      reader.fail("unexpected " + quoted(keyword) + " in joint '" + current_name + "'" +
                  (reader.atEnd() ? ", the last word of the file (truncated file?)" : ""));
    }
  }
}

// "Frames:", "Frame Time:" and the motion lines, one line of channel_count values per frame.
void readMotion(BvhReader& reader, BvhClip& clip, size_t text_size) {
  reader.expectKeyword("Frames:");
  clip.frame_count = reader.expectCount("frame count");
  reader.expectKeyword("Frame");
  reader.expectKeyword("Time:");
  const std::string_view frame_time = reader.expectToken("Frame Time");
  const std::string problem = numberProblem(frame_time, &clip.frame_time);
  if (!problem.empty()) reader.fail("Frame Time " + quoted(frame_time) + " " + problem);
  if (!(clip.frame_time > 0.0)) reader.fail("Frame Time " + quoted(frame_time) + " s must be positive");
  if (clip.frame_time < kMinFrameTime || clip.frame_time > kMaxFrameTime) {
    reader.fail("Frame Time " + quoted(frame_time) + " s must be at least 0.0001 s (10 kHz) and at "
                "most 60 s: no capture has such a rate");
  }
  if (clip.frame_count == 0) reader.fail("Frames: 0: the file holds no motion");
  if (clip.frame_count * clip.frame_time > kMaxClipDuration) {
    char text[160];
    std::snprintf(text, sizeof(text), "%d frames of %s s last %.0f s; a clip lasts at most %.0f s (a day)",
                  clip.frame_count, std::string(frame_time).c_str(), clip.frame_count * clip.frame_time,
                  kMaxClipDuration);
    reader.fail(text);
  }
  const std::string_view rest = reader.tokenOnLine();
  if (!rest.empty()) reader.fail("unexpected " + quoted(rest) + " after Frame Time");

  // Every value takes at least two characters: a bound on the memory a bad Frames: can claim.
  const size_t announced = size_t(clip.frame_count) * size_t(clip.channel_count);
  clip.values.reserve(std::min(announced, text_size / 2));
  for (int frame = 0; frame < clip.frame_count; ++frame) {
    if (reader.atEnd()) {
      reader.fail("the file ends after " + std::to_string(frame) + " of the " +
                  std::to_string(clip.frame_count) + " motion lines of Frames: (truncated file?)");
    }
    int found = 0;
    for (std::string_view token = reader.tokenOnLine(); !token.empty();
         token = reader.tokenOnLine()) {
      double value;
      std::string problem = numberProblem(token, &value);
      if (problem.empty() && std::abs(value) > kMaxBvhValue) problem = BvhReader::beyondBound();
      if (!problem.empty()) {
        reader.fail("column " + std::to_string(reader.column(token)) + ": value " +
                    std::to_string(found + 1) + " " + quoted(token) + " of frame " +
                    std::to_string(frame) + " " + problem + channelText(clip, found));
      }
      if (found < clip.channel_count) clip.values.push_back(value);
      ++found;
    }
    if (found != clip.channel_count) {
      reader.fail("the motion line of frame " + std::to_string(frame) + " has " +
                  std::to_string(found) + " values, expected " +
                  std::to_string(clip.channel_count) + " (the CHANNELS of the HIERARCHY)");
    }
  }
  if (!reader.atEnd()) {
    reader.fail("more motion lines than the " + std::to_string(clip.frame_count) + " of Frames:");
  }
}

// A BVH joint map: the flat layout of config/bvh_map_cmu.yaml (each of the 15 joints -> BVH
// joint names), read by the joint maps' shared reader (config/joint_map_file.h).
JointMapSpec parseJointMap(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw BvhError(origin, error.mark.line + 1, "not valid YAML: " + error.msg);
  }
  if (!root.IsMap()) {
    throw BvhError(origin, 0,
                   "a joint map must map each of the 15 skeleton joints to a list "
                   "of BVH joint names");
  }
  JointMapSpec spec;
  spec.origin = origin;
  spec.source_kind = "BVH joint";
  try {
    spec.sources = readJointSources(root, origin, spec.source_kind, false);
  } catch (const JointMapError& error) {
    throw BvhError(error.file(), error.line(), error.cause());
  }
  return spec;
}

// The built-in CMU map whose names the clip has.
JointMapSpec builtInJointMap(const BvhClip& clip, const std::string& bvh_path) {
  if (clip.jointIndex("LeftUpLeg") >= 0) {
    return parseJointMap(kCmuMotionBuilderMap, "built-in joint map (CMU, MotionBuilder names)");
  }
  if (clip.jointIndex("LeftHip") >= 0) {
    return parseJointMap(kCmu3dsMaxMap, "built-in joint map (CMU, 3dsMax names)");
  }
  throw BvhError(bvh_path, 0,
                 "no built-in joint map fits the file (it has neither LeftUpLeg "
                 "nor LeftHip): give one in BvhLoadOptions::joint_map_file");
}

// The map over the clip's joints (and End Sites), in clip.joints' order.
core::JointMap resolveJointMap(const JointMapSpec& spec, const BvhClip& clip,
                               const std::string& bvh_path) {
  std::vector<std::string> names;
  for (const BvhJoint& joint : clip.joints) names.push_back(joint.name);
  try {
    return skeleton_fusion::resolveJointMap(spec, names, bvh_path);
  } catch (const JointMapError& error) {
    throw BvhError(error.file(), error.line(), error.cause());
  }
}

// Both arms straight, horizontal and pointing away from each other within about 20 degrees.
bool isTPose(const core::Skeleton& skeleton) {
  const auto direction = [&](int from, int to) {
    return (skeleton.positions[to] - skeleton.positions[from]).normalized().eval();
  };
  const double cos20 = std::cos(20.0 * M_PI / 180.0), sin20 = std::sin(20.0 * M_PI / 180.0);
  const std::array<std::array<int, 3>, 2> arms = {
      {{core::kLeftShoulder, core::kLeftElbow, core::kLeftHand},
       {core::kRightShoulder, core::kRightElbow, core::kRightHand}}};
  std::array<Eigen::Vector3d, 2> arm_directions;
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d upper = direction(arms[side][0], arms[side][1]);
    const Eigen::Vector3d fore = direction(arms[side][1], arms[side][2]);
    if (std::abs(upper.z()) > sin20 || std::abs(fore.z()) > sin20) return false;
    if (upper.dot(fore) < cos20) return false;
    arm_directions[side] = direction(arms[side][0], arms[side][2]);
  }
  return arm_directions[0].dot(arm_directions[1]) < -cos20;
}

// 1 / whole rate when the period is within 0.01 % of it: BVH writers print few digits.
double snappedFramePeriod(double frame_time) {
  const double rate = 1.0 / frame_time;
  const double whole = std::round(rate);
  return whole >= 1.0 && std::abs(rate - whole) <= 1e-4 * whole ? 1.0 / whole : frame_time;
}

std::string motionName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.rfind(".bvh");
  if (dot != std::string::npos && dot + 4 == name.size()) name.resize(dot);
  return name;
}

}  // namespace

BvhError::BvhError(const std::string& file, int line, const std::string& cause)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         cause),
      file_(file),
      line_(line),
      cause_(cause) {}

int BvhClip::jointIndex(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) return int(i);
  }
  return -1;
}

BvhClip parseBvh(const std::string& path) {
  const std::string text = readWholeFile(path, "BVH file");
  BvhReader reader(path, text);
  BvhClip clip;
  readHierarchy(reader, clip);
  readMotion(reader, clip, text.size());
  return clip;
}

std::string bvhPositionsName(BvhPositions positions) {
  switch (positions) {
    case BvhPositions::kAuto:
      return "auto";
    case BvhPositions::kRelative:
      return "relative";
    case BvhPositions::kAbsolute:
      return "absolute";
  }
  return "?";
}

BvhPositions parseBvhPositions(const std::string& name) {
  for (const BvhPositions positions :
       {BvhPositions::kAuto, BvhPositions::kRelative, BvhPositions::kAbsolute}) {
    if (name == bvhPositionsName(positions)) return positions;
  }
  throw std::invalid_argument("BVH positions '" + name + "': expected auto, relative or absolute");
}

BvhPositionsDetection detectBvhPositions(const BvhClip& clip) {
  const int frames = std::min(clip.frame_count, kBvhDetectionFrames);
  std::vector<int> repeating, differing;
  int with_channels = 0;
  for (size_t i = 0; i < clip.joints.size(); ++i) {
    const BvhJoint& joint = clip.joints[i];
    if (joint.parent < 0 || !hasPositionChannels(joint)) continue;
    ++with_channels;
    const double length = joint.offset.norm();
    if (length <= kBvhOffsetToleranceUnits) continue;  // both readings agree: no evidence
    const double tolerance = std::max(kBvhOffsetToleranceUnits, kBvhOffsetTolerance * length);
    bool repeats = frames > 0;
    for (int frame = 0; frame < frames && repeats; ++frame) {
      repeats = (localTranslation(joint, clip.frameValues(frame), true) - joint.offset).norm() <=
                tolerance;
    }
    (repeats ? repeating : differing).push_back(int(i));
  }
  BvhPositionsDetection detection;
  if (with_channels == 0) return detection;
  // "'LeftLeg' (OFFSET (2.4 -6.7 0), position channels (2.4 -6.7 0) in frame 0)"
  const auto example = [&clip](int i) {
    const BvhJoint& joint = clip.joints[i];
    std::string text = quoted(joint.name) + " (OFFSET " + vectorText(joint.offset);
    if (clip.frame_count > 0) {
      text += ", position channels " +
              vectorText(localTranslation(joint, clip.frameValues(0), true)) + " in frame 0";
    }
    return text + ")";
  };
  const std::string joints = std::to_string(with_channels) + " joint" +
                             (with_channels == 1 ? "" : "s") + " below the root";
  if (repeating.empty() && differing.empty()) {
    detection.reason = "the " + joints + " with position channels have zero OFFSETs: read as "
                       "relative, which is the same as absolute there";
  } else if (repeating.empty()) {
    detection.reason = "the position channels of the " + joints + " that have them do not " +
                       "repeat their OFFSETs (e.g. " + example(differing.front()) +
                       "): read as relative, added to the OFFSETs";
  } else if (differing.empty()) {
    detection.positions = BvhPositions::kAbsolute;
    detection.reason = "the position channels of the " + joints + " that have them repeat " +
                       "their OFFSETs in the first " + std::to_string(frames) + " frames (e.g. " +
                       example(repeating.front()) +
                       "): read as absolute, in place of the OFFSETs (added, they would double "
                       "every bone)";
  } else {
    detection.ambiguous = true;
    detection.reason = "of the " + joints + " with position channels, " +
                       std::to_string(repeating.size()) + " repeat their OFFSETs (e.g. " +
                       example(repeating.front()) + ") and " + std::to_string(differing.size()) +
                       " do not (e.g. " + example(differing.front()) +
                       "): read as relative, added to the OFFSETs; say absolute or relative to "
                       "choose";
  }
  return detection;
}

std::vector<Eigen::Vector3d> bvhJointPositions(const BvhClip& clip, int frame,
                                               BvhPositions positions) {
  if (frame < 0 || frame >= clip.frame_count) {
    throw std::out_of_range("bvhJointPositions: frame " + std::to_string(frame) +
                            " is not in [0, " + std::to_string(clip.frame_count) + ")");
  }
  const bool absolute = readsAbsolute(clip, positions);
  const double* values = clip.frameValues(frame);
  const double kRadiansPerDegree = M_PI / 180.0;
  std::vector<Eigen::Vector3d> result(clip.joints.size());
  std::vector<Eigen::Matrix3d> rotations(clip.joints.size());  // joint frame -> world
  for (size_t i = 0; i < clip.joints.size(); ++i) {
    const BvhJoint& joint = clip.joints[i];
    const Eigen::Vector3d translation = localTranslation(joint, values, absolute);
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    for (size_t k = 0; k < joint.channels.size(); ++k) {
      if (isPositionChannel(joint.channels[k])) continue;
      const double value = values[joint.first_channel + k];
      rotation *= Eigen::AngleAxisd(value * kRadiansPerDegree,
                                    Eigen::Vector3d::Unit(channelAxis(joint.channels[k])))
                      .toRotationMatrix();
    }
    if (joint.parent < 0) {
      result[i] = translation;
      rotations[i] = rotation;
    } else {
      result[i] = result[joint.parent] + rotations[joint.parent] * translation;
      rotations[i] = rotations[joint.parent] * rotation;
    }
  }
  return result;
}

BvhStature bvhStature(const BvhClip& clip, int frame, BvhPositions positions, double unit_scale) {
  if (frame < 0 || frame >= clip.frame_count) {
    throw std::out_of_range("bvhStature: frame " + std::to_string(frame) + " is not in [0, " +
                            std::to_string(clip.frame_count) + ")");
  }
  const bool absolute = readsAbsolute(clip, positions);
  std::vector<Eigen::Vector3d> rest(clip.joints.size());  // no rotation: BVH's rest pose
  int top = -1, bottom = -1;
  for (size_t i = 0; i < clip.joints.size(); ++i) {
    const BvhJoint& joint = clip.joints[i];
    const Eigen::Vector3d translation = localTranslation(joint, clip.frameValues(frame), absolute);
    rest[i] = joint.parent < 0 ? translation : rest[joint.parent] + translation;
    if (top < 0 || rest[i].y() > rest[top].y()) top = int(i);
    if (bottom < 0 || rest[i].y() < rest[bottom].y()) bottom = int(i);
  }
  BvhStature stature;
  if (top < 0) return stature;
  stature.height = unit_scale * (rest[top].y() - rest[bottom].y());  // BVH is Y up
  stature.top = clip.joints[top].name;
  stature.bottom = clip.joints[bottom].name;
  return stature;
}

Motion loadBvh(const std::string& path, const BvhLoadOptions& options) {
  if (!(options.unit_scale > 0.0 && std::isfinite(options.unit_scale))) {
    throw std::invalid_argument("loadBvh: unit_scale must be a positive number");
  }
  const BvhClip clip = parseBvh(path);
  BvhPositions positions = options.positions;
  if (positions == BvhPositions::kAuto) {
    const BvhPositionsDetection detection = detectBvhPositions(clip);
    positions = detection.positions;
    const bool surprising = detection.positions == BvhPositions::kAbsolute || detection.ambiguous;
    if (options.warn && surprising) options.warn(path + ": " + detection.reason);
  }
  if (options.warn && clip.frame_count > 0) {
    const BvhStature stature = bvhStature(clip, 0, positions, options.unit_scale);
    if (!(stature.height >= kBvhMinPlausibleHeight && stature.height <= kBvhMaxPlausibleHeight)) {
      char height[32], figures[96];
      std::snprintf(height, sizeof(height), "%.2f m", stature.height);
      std::snprintf(figures, sizeof(figures), "not %.1f..%.1f m like a person, at %g m per BVH unit",
                    kBvhMinPlausibleHeight, kBvhMaxPlausibleHeight, options.unit_scale);
      options.warn(path + ": the skeleton is " + height + " tall in its rest pose (from " +
                   quoted(stature.bottom) + " up to " + quoted(stature.top) + "), " + figures +
                   " with position channels read as " + bvhPositionsName(positions) +
                   ": check the unit scale and how the position channels are read");
    }
  }
  const JointMapSpec spec =
      options.joint_map_file.empty()
          ? builtInJointMap(clip, path)
          : parseJointMap(readWholeFile(options.joint_map_file, "joint map file"),
                          options.joint_map_file);
  const core::JointMap map = resolveJointMap(spec, clip, path);

  Motion motion;
  motion.name = motionName(path);
  motion.frame_period = snappedFramePeriod(clip.frame_time);
  motion.frames.reserve(clip.frame_count);
  for (int frame = 0; frame < clip.frame_count; ++frame) {
    const std::vector<Eigen::Vector3d> bvh_positions = bvhJointPositions(clip, frame, positions);
    core::Skeleton skeleton = core::applyJointMap(map, bvh_positions);
    for (int joint = 0; joint < kJointCount; ++joint) {
      const Eigen::Vector3d bvh = skeleton.positions[joint];
      // BVH is Y up; the world is z up, x forward, y left: a rotation of +90 deg about x.
      skeleton.positions[joint] = options.unit_scale * Eigen::Vector3d(bvh.x(), -bvh.z(), bvh.y());
    }
    motion.frames.push_back(skeleton);
  }
  if (options.skip_tpose && !motion.frames.empty() && isTPose(motion.frames.front())) {
    motion.frames.erase(motion.frames.begin());
  }
  return motion;
}

}  // namespace skeleton_fusion::sim
