// Fuzz target: the fusion's parameter file loader (config/fusion_params_file.h) on any file.
// A file it refuses must be refused with a std::invalid_argument naming why; anything else (a
// crash, a sanitizer report, another exception, yaml-cpp's own escaping) is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_input.h"
#include "skeleton_fusion/config/fusion_params_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static skeleton_fusion::fuzz::InputFile file(".yaml");
  try {
    skeleton_fusion::loadFusionParamsFile(file.write(data, size));
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
