#include <gtest/gtest.h>

#include "skeleton_fusion/sim/rig_config.h"

using namespace skeleton_fusion::sim;

namespace {
const std::string kConfigDir = SKELETON_FUSION_SOURCE_DIR "/config/";

const char* kGoodSensor = R"(
sensors:
  - name: xtion1
    position: [2.5, 0.0, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [160, 120]
)";

std::string errorOf(const std::string& text) {
  try {
    parseRigConfig(text, "test.yaml");
  } catch (const RigConfigError& error) {
    return error.what();
  }
  return "";
}
}  // namespace

TEST(RigConfig, ShippedRigsLoadWithScaledIntrinsics) {
  for (const auto& [file, count] : {std::pair<std::string, size_t>{"rig_2_xtion.yaml", 2},
                                    {"rig_3_xtion.yaml", 3}, {"rig_4_xtion.yaml", 4}}) {
    const RigConfig rig = loadRigConfig(kConfigDir + file);
    ASSERT_EQ(rig.sensors.size(), count) << file;
    for (const SensorConfig& sensor : rig.sensors) {
      EXPECT_EQ(sensor.intrinsics.width, 320);
      EXPECT_NEAR(sensor.intrinsics.fx, 285.15, 1e-9);
      EXPECT_NEAR(sensor.intrinsics.cx, 159.5, 1e-9);
      EXPECT_DOUBLE_EQ(sensor.min_range, 0.8);
      EXPECT_DOUBLE_EQ(sensor.max_range, 3.5);
      // Every sensor looks at the centre of the scene from 2.3 to 2.6 m.
      const double distance = sensor.camera().toCamera(Eigen::Vector3d(0, 0, 0.9)).z();
      EXPECT_GT(distance, 2.3);
      EXPECT_LT(distance, 2.6);
    }
  }
  const RigConfig rig = loadRigConfig(kConfigDir + "rig_3_xtion.yaml");
  EXPECT_EQ(rig.sensors[1].opticalFrame(), "xtion2_depth_optical_frame");
}

TEST(RigConfig, ResolutionRescalesTheNativeIntrinsics) {
  const RigConfig rig = parseRigConfig(kGoodSensor, "test.yaml");
  EXPECT_NEAR(rig.sensors[0].intrinsics.fx, 570.3 / 4, 1e-9);
  EXPECT_NEAR(rig.sensors[0].intrinsics.cy, 59.5, 1e-9);
  EXPECT_DOUBLE_EQ(rig.sensors[0].rate, 30.0);
}

TEST(RigConfig, BadFilesNameTheKey) {
  std::string text = kGoodSensor;
  const size_t look_at = text.find("    look_at");
  const std::string missing = errorOf(text.erase(look_at, text.find('\n', look_at) + 1 - look_at));
  EXPECT_NE(missing.find("sensor xtion1"), std::string::npos) << missing;
  EXPECT_NE(missing.find("look_at"), std::string::npos) << missing;

  text = kGoodSensor;
  const std::string zero_fx = errorOf(text.replace(text.find("fx: 570.3"), 9, "fx: 0"));
  EXPECT_NE(zero_fx.find("intrinsics"), std::string::npos) << zero_fx;
  EXPECT_NE(zero_fx.find("fx=0"), std::string::npos) << zero_fx;

  text = kGoodSensor;
  const std::string big = errorOf(text.replace(text.find("[160, 120]"), 10, "[1280, 960]"));
  EXPECT_NE(big.find("resolution"), std::string::npos) << big;

  text = kGoodSensor;
  const std::string word = errorOf(text.replace(text.find("2.5, 0.0"), 3, "far"));
  EXPECT_NE(word.find("position[0]"), std::string::npos) << word;

  const std::string twice = errorOf(std::string(kGoodSensor) + std::string(kGoodSensor).substr(10));
  EXPECT_NE(twice.find("twice"), std::string::npos) << twice;

  EXPECT_NE(errorOf("sensors: []").find("non-empty"), std::string::npos);
  EXPECT_THROW(loadRigConfig("/nonexistent/rig.yaml"), RigConfigError);
}

// Sizes and distances no rig has are refused before anything is sized by them (issue 16).
TEST(RigConfig, BoundsTypesAndUnknownKeys) {
  const auto with = [](const std::string& from, const std::string& to) {
    std::string text = kGoodSensor;
    text.replace(text.find(from), from.size(), to);
    return errorOf(text);
  };
  const std::string wide = with("width: 640", "width: 1e300");
  EXPECT_NE(wide.find("sensor xtion1.intrinsics.width: 1e+300 must be a whole number of pixels in "
                      "1..10000"), std::string::npos) << wide;
  const std::string far = with("2.5, 0.0", "1e300, 0.0");
  EXPECT_NE(far.find("sensor xtion1.position[0]: 1e+300 m is outside -1000..1000 m"),
            std::string::npos) << far;
  const std::string colour = errorOf(std::string(kGoodSensor) + "    colour: red\n");
  EXPECT_NE(colour.find("sensor xtion1: unknown key 'colour'"), std::string::npos) << colour;
  const std::string named = with("name: xtion1", "name: [a, b]");
  EXPECT_NE(named.find("sensors[0].name: must be a string, not a list"), std::string::npos) << named;
  const std::string twice = errorOf(std::string(kGoodSensor) + "    resolution: [80, 60]\n");
  EXPECT_NE(twice.find("key 'sensors/resolution' is given twice (lines 7 and 8)"), std::string::npos) << twice;
  EXPECT_NE(errorOf("").find("the file is empty"), std::string::npos) << errorOf("");
}

TEST(RigConfig, ASensorMayPublishSkeletonsOnly) {
  EXPECT_TRUE(parseRigConfig(kGoodSensor, "test.yaml").sensors[0].masks);
  const std::string without = std::string(kGoodSensor) + "    masks: false\n";
  EXPECT_FALSE(parseRigConfig(without, "test.yaml").sensors[0].masks);
  const std::string error = errorOf(std::string(kGoodSensor) + "    masks: sometimes\n");
  EXPECT_NE(error.find("masks"), std::string::npos) << error;
  EXPECT_NE(error.find("true or false"), std::string::npos) << error;
}

TEST(RigConfig, AnOrientationGivesTheSameCameraAsItsLookAtAndTheWriterRoundTrips) {
  const RigConfig looking = parseRigConfig(kGoodSensor, "test.yaml");
  const Eigen::Quaterniond q(looking.sensors[0].opticalToWorld().linear());
  std::string text = kGoodSensor;
  const size_t look_at = text.find("look_at: [0.0, 0.0, 0.9]");
  text.replace(look_at, 24, "orientation: [" + std::to_string(q.x()) + ", " + std::to_string(q.y()) + ", " +
                                std::to_string(q.z()) + ", " + std::to_string(q.w()) + "]");
  const RigConfig oriented = parseRigConfig(text, "oriented.yaml");
  ASSERT_TRUE(oriented.sensors[0].orientation.has_value());
  const Eigen::Vector3d point(0.3, -0.2, 1.1);
  EXPECT_LT((oriented.sensors[0].camera().toCamera(point) - looking.sensors[0].camera().toCamera(point)).norm(), 1e-5);
  // Written and read back: the same camera, the header as comments.
  const std::string written = rigConfigText(looking, "calibrated from x.bag\nsecond line");
  EXPECT_EQ(written.rfind("# calibrated from x.bag\n# second line\n", 0), 0u) << written;
  const RigConfig again = parseRigConfig(written, "written.yaml");
  ASSERT_EQ(again.sensors.size(), 1u);
  EXPECT_LT((again.sensors[0].camera().toCamera(point) - looking.sensors[0].camera().toCamera(point)).norm(), 1e-7);
  EXPECT_DOUBLE_EQ(again.sensors[0].intrinsics.fx, looking.sensors[0].intrinsics.fx);
  EXPECT_EQ(again.sensors[0].intrinsics.width, 160);
  EXPECT_DOUBLE_EQ(again.sensors[0].max_range, looking.sensors[0].max_range);
  // Both, neither, and a quaternion that is not a rotation: refused, naming the sensor.
  const std::string both = errorOf(std::string(kGoodSensor).replace(look_at, 0, "orientation: [0, 0, 0, 1]\n    "));
  EXPECT_NE(both.find("sensor xtion1: gives both look_at and orientation"), std::string::npos) << both;
  const std::string bad = errorOf(std::string(kGoodSensor).replace(look_at, 24, "orientation: [1, 1, 0, 0]"));
  EXPECT_NE(bad.find("xtion1.orientation"), std::string::npos) << bad;
  EXPECT_NE(bad.find("not a unit quaternion"), std::string::npos) << bad;
  std::string neither = kGoodSensor;
  neither.erase(neither.find("    look_at"), neither.find('\n', neither.find("    look_at")) + 1 - neither.find("    look_at"));
  const std::string missing = errorOf(neither);
  EXPECT_NE(missing.find("'look_at'"), std::string::npos) << missing;
  EXPECT_NE(missing.find("'orientation'"), std::string::npos) << missing;
}
