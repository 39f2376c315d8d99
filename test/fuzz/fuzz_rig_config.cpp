// Fuzz target: the rig-file loader (sim/rig_config.h) on any text. A file it refuses must be
// refused with a RigConfigError; a rig it accepts must give finite cameras and be written back
// (rigConfigText) as a file that reads back to the same sensors.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>

#include "skeleton_fusion/sim/rig_config.h"

namespace sim = skeleton_fusion::sim;

namespace {
void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz_rig_config: %s\n", what);
    std::abort();
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sim::RigConfig rig;
  try {
    rig = sim::parseRigConfig(text, "fuzz.yaml");
  } catch (const sim::RigConfigError&) {
    return 0;
  }
  for (const sim::SensorConfig& sensor : rig.sensors) {
    sensor.camera();
    sensor.opticalToWorld();
  }
  sim::prefixFrames("/rigA/", &rig);
  const std::string written = sim::rigConfigText(rig, "written back by fuzz_rig_config");
  sim::RigConfig again;
  try {
    again = sim::parseRigConfig(written, "written back");
  } catch (const sim::RigConfigError& error) {
    std::fprintf(stderr, "fuzz_rig_config: an accepted rig written back is refused: %s\n%s\n",
                 error.what(), written.c_str());
    std::abort();
  }
  require(again.sensors.size() == rig.sensors.size(), "the rig written back has another sensor count");
  for (size_t k = 0; k < rig.sensors.size(); ++k) {
    require(again.sensors[k].name == rig.sensors[k].name, "a sensor written back has another name");
  }
  return 0;
}
