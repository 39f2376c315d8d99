// Fuzz target: the BVH parser and loader (sim/bvh_loader.h) on any file. A file it refuses
// must be refused with a BvhError (or the unit scale's std::invalid_argument); anything else
// (a crash, a sanitizer report, another exception) is a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "skeleton_fusion/sim/bvh_loader.h"

namespace sim = skeleton_fusion::sim;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static skeleton_fusion::fuzz::InputFile file(".bvh");
  const std::string& path = file.write(data, size);
  try {
    const sim::BvhClip clip = sim::parseBvh(path);
    sim::detectBvhPositions(clip);
    if (clip.frame_count > 0) {
      sim::bvhJointPositions(clip, 0, sim::BvhPositions::kRelative);
      sim::bvhJointPositions(clip, clip.frame_count - 1, sim::BvhPositions::kAbsolute);
    }
  } catch (const sim::BvhError&) {
  }
  try {
    sim::BvhLoadOptions options;  // the built-in CMU joint maps
    options.warn = [](const std::string&) {};
    sim::loadBvh(path, options);
  } catch (const sim::BvhError&) {
  }
  return 0;
}
