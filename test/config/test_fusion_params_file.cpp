// The fusion's parameter keys (core/fusion_param_keys.h) against the documented file
// config/fusion.yaml, and the YAML loader's refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <string>

#include "skeleton_fusion/config/fusion_params_file.h"
#include "skeleton_fusion/core/fusion_param_keys.h"

namespace sf = skeleton_fusion;

namespace {

const std::string kFusionYaml = SKELETON_FUSION_SOURCE_DIR "/config/fusion.yaml";

std::string writeTemporary(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// The message of loading `text` as a parameters file; empty when it loads.
std::string refusal(const std::string& text) {
  try {
    sf::loadFusionParamsFile(writeTemporary("fusion_params.yaml", text));
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST(FusionParamsFile, EveryKeyIsDocumentedInFusionYaml) {
  std::ifstream file(kFusionYaml);
  std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  for (const sf::core::FusionNumberKey& key : sf::core::fusionNumberKeys()) {
    std::string leaf = key.key;
    leaf = leaf.substr(leaf.find('/') + 1);  // "kalman/gate" is written "gate:" under "kalman:"
    EXPECT_NE(text.find(leaf + ":"), std::string::npos) << key.key << " is not in fusion.yaml";
  }
  for (const std::string& key : sf::core::fusionOtherKeys()) {
    EXPECT_NE(text.find(key + ":"), std::string::npos) << key << " is not in fusion.yaml";
  }
}

TEST(FusionParamsFile, ShippedFileLoadsItsValues) {
  const sf::core::FusionParams params = sf::loadFusionParamsFile(kFusionYaml);
  EXPECT_EQ(params.method, sf::core::FusionMethod::kFullMirror);
  EXPECT_EQ(params.window, 10);
  EXPECT_EQ(params.lag, 5);
  EXPECT_DOUBLE_EQ(params.kalman.measurement_noise, 0.07);
  EXPECT_DOUBLE_EQ(params.kalman.gate, 2.0);
  EXPECT_DOUBLE_EQ(params.joint_speed_sigmas[5], 0.90);
}

TEST(FusionParamsFile, RefusalsNameTheKeyTheValueAndTheLine) {
  EXPECT_NE(refusal("mu: -0.5\n").find("mu is -0.5; it must be 0 <= value <= 1 (line 1)"),
            std::string::npos) << refusal("mu: -0.5\n");
  EXPECT_NE(refusal("sigma: 0\n").find("sigma is 0; it must be 0 < value <= 10 (line 1)"),
            std::string::npos) << refusal("sigma: 0\n");
  EXPECT_NE(refusal("window: 10\nlag: 10\n").find("lag 10"), std::string::npos);
  EXPECT_NE(refusal("mu: 0.1\nmu: 0.2\n").find("key 'mu' is given twice (lines 1 and 2)"),
            std::string::npos) << refusal("mu: 0.1\nmu: 0.2\n");
  EXPECT_NE(refusal("method: [full]\n").find("method (line 1) must be a string, not a list"),
            std::string::npos) << refusal("method: [full]\n");
  EXPECT_NE(refusal("window: ten\n").find("window (line 1) must be an integer, not a string ('ten')"),
            std::string::npos) << refusal("window: ten\n");
  EXPECT_NE(refusal("kalman: 3\n").find("kalman (line 1) must be a map"), std::string::npos);
  EXPECT_NE(refusal("joint_speed_sigmas: [1, x]\n").find("item 2 is a string ('x')"),
            std::string::npos) << refusal("joint_speed_sigmas: [1, x]\n");
  const std::string big_window = refusal("lag: 2\nwindow: 1e12\n");
  EXPECT_NE(big_window.find("window is 1e+12"), std::string::npos) << big_window;
  EXPECT_NE(big_window.find("line 2"), std::string::npos) << big_window;
  EXPECT_NE(refusal("window: 4.5\n").find("integer"), std::string::npos);
  EXPECT_NE(refusal("sigma: .nan\n").find("finite"), std::string::npos);
  EXPECT_NE(refusal("method: fancy\n").find("fancy"), std::string::npos);
  EXPECT_NE(refusal("gaet: 2\n").find("gaet (line 1) is not a fusion parameter"), std::string::npos);
  EXPECT_NE(refusal("kalman:\n  gaet: 2\n").find("kalman/gaet (line 2)"), std::string::npos);
  EXPECT_NE(refusal("[1, 2]\n").find("map"), std::string::npos);
  EXPECT_NE(refusal("mu: [1\n").find("not YAML"), std::string::npos);
  EXPECT_EQ(refusal(""), "");  // an empty file keeps the defaults
}

TEST(FusionParamsFile, MissingFileIsNamed) {
  try {
    sf::loadFusionParamsFile("/nonexistent/fusion.yaml");
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "/nonexistent/fusion.yaml: cannot be read");
  }
}
