// Where a test finds the package's config files and the data of ../shared (header-only; the
// including target defines SKELETON_FUSION_SOURCE_DIR).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace skeleton_fusion::test {

// config/<name> of the package's source tree.
inline std::string packageConfigFile(const std::string& name) {
  return std::string(SKELETON_FUSION_SOURCE_DIR) + "/config/" + name;
}

// ../shared/data/<relative> beside the checkout (the symlinked workspace path resolves there
// too), or the directory the environment variable names when it is set.
inline std::filesystem::path sharedDataDirectory(const std::string& relative, const char* environment_variable) {
  const char* from_environment = std::getenv(environment_variable);
  return from_environment != nullptr
             ? std::filesystem::path(from_environment)
             : std::filesystem::path(SKELETON_FUSION_SOURCE_DIR "/../shared/data") / relative;
}

// The KERAAL sample (real Kinect v2 + MoCap), or $SKELETON_FUSION_KERAAL_DIR.
inline std::filesystem::path keraalDirectory() {
  return sharedDataDirectory("real/keraal", "SKELETON_FUSION_KERAAL_DIR");
}

}  // namespace skeleton_fusion::test
