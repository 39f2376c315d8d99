// The fusion methods, each resolved once into a specification of the pipeline's stages, so
// that the engine asks "does this method use X" rather than switching over method names.
#pragma once

#include <string>
#include <vector>

#include "skeleton_fusion/core/viterbi_smoother.h"

namespace skeleton_fusion::core {

// kalman0: order-0 Kalman "averager" of all sensors (baseline); kalman1: the order-1 filter
// alone; viterbi_only: the trellis over the sensor skeletons; full: sensors + Kalman hypothesis
// (the paper's hypotheses, with the package's noise terms, majority start and coasting limit);
// full_mirror: full + the mirrored copy of every sensor skeleton and the labelling cues;
// paper: exactly the paper's method (see paperSpec below).
enum class FusionMethod { kKalman0, kKalman1, kViterbiOnly, kFull, kFullMirror, kPaper };
const std::vector<std::string>& fusionMethodNames();
std::string fusionMethodName(FusionMethod method);
// Throws std::invalid_argument naming the value and the accepted names.
FusionMethod parseFusionMethod(const std::string& name);

// What a method does, stage by stage.
struct MethodSpec {
  // The per-joint Kalman filter fed with every sensor: its order (0 or 1), -1 for none.
  int filter_order = 1;
  // false: the filter's estimate is the output; true: the Viterbi search chooses.
  bool trellis = true;
  // The trellis' hypotheses: the sensor skeletons, their mirrored copies, the filter's.
  bool sensor_hypotheses = true;
  bool mirrored_hypotheses = false;
  bool kalman_hypothesis = true;
  // The labelling cues (labelling_cues.h): back views and bent knees steer the labelling, and
  // the filter takes each sensor skeleton in the labelling of its own prediction.
  bool labelling_cues = false;
  // Each measurement enters the filter with its own noise, from its depth and confidence.
  bool weighted_measurements = false;
  // The dynamic model adds both hypotheses' expected noise to sigma_j (dynamic_model.h);
  // without it eq. 7 is the paper's, sigma_j = speed_j * dt.
  bool hypothesis_noise = true;
  // A filter starts only from a majority of the frame's sensors (or a labelling cue).
  bool majority_start = true;
  // No estimate after max_coast without any sensor skeleton; the filters start afresh.
  bool coasting_limit = true;
  ViterbiMode viterbi = ViterbiMode::kIncremental;
};

// The specification of each method. kPaper is the paper's method as printed: sensors + the
// order-1 filter hypothesis, eq. 5-7 with no added noise terms, a sliding window of M frames,
// the filter started by the first skeleton and coasting as long as max_gap allows.
MethodSpec methodSpec(FusionMethod method);

}  // namespace skeleton_fusion::core
