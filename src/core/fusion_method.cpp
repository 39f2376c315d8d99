#include "skeleton_fusion/core/fusion_method.h"

#include <stdexcept>

namespace skeleton_fusion::core {

namespace {
const std::vector<FusionMethod> kMethods = {FusionMethod::kKalman0,     FusionMethod::kKalman1,
                                            FusionMethod::kViterbiOnly, FusionMethod::kFull,
                                            FusionMethod::kFullMirror,  FusionMethod::kPaper};
}  // namespace

const std::vector<std::string>& fusionMethodNames() {
  static const std::vector<std::string> names = {"kalman0", "kalman1",     "viterbi_only",
                                                 "full",    "full_mirror", "paper"};
  return names;
}

std::string fusionMethodName(FusionMethod method) {
  return fusionMethodNames()[static_cast<int>(method)];
}

FusionMethod parseFusionMethod(const std::string& name) {
  const std::vector<std::string>& names = fusionMethodNames();
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return kMethods[i];
  }
  std::string accepted;
  for (const std::string& candidate : names) accepted += (accepted.empty() ? "" : ", ") + candidate;
  throw std::invalid_argument("unknown fusion method '" + name + "' (accepted: " + accepted + ")");
}

MethodSpec methodSpec(FusionMethod method) {
  MethodSpec spec;
  switch (method) {
    case FusionMethod::kKalman0:
      spec.filter_order = 0;
      spec.trellis = false;
      break;
    case FusionMethod::kKalman1:
      spec.trellis = false;
      break;
    case FusionMethod::kViterbiOnly:
      spec.filter_order = -1;
      spec.kalman_hypothesis = false;
      break;
    case FusionMethod::kFull:
      break;
    case FusionMethod::kFullMirror:
      spec.mirrored_hypotheses = true;
      spec.labelling_cues = true;
      spec.weighted_measurements = true;
      break;
    case FusionMethod::kPaper:
      spec.hypothesis_noise = false;
      spec.majority_start = false;
      spec.coasting_limit = false;
      spec.viterbi = ViterbiMode::kSlidingWindow;
      break;
  }
  return spec;
}

}  // namespace skeleton_fusion::core
