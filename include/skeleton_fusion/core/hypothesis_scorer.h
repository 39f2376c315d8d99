// The scoring stage of the trellis: each hypothesis' observation cost (eq. 5-6 against every
// sensor's mask, plus the labelling cues' cost when a method uses them) and each transition's
// dynamic cost (eq. 7, with or without the hypotheses' noise terms).
#pragma once

#include <vector>

#include "skeleton_fusion/core/binary_mask.h"
#include "skeleton_fusion/core/dynamic_model.h"
#include "skeleton_fusion/core/hypotheses.h"
#include "skeleton_fusion/core/input_cleaner.h"
#include "skeleton_fusion/core/labelling_cues.h"
#include "skeleton_fusion/core/observation_model.h"
#include "skeleton_fusion/core/sensor_input.h"

namespace skeleton_fusion::core {

class HypothesisScorer {
 public:
  // hypothesis_noise false: eq. 7 as printed, sigma_j = scale * speed_j * dt, no noise floor.
  HypothesisScorer(const ObservationParams& observation, const DynamicModel& dynamics,
                   bool hypothesis_noise, int render_width);
  void setParams(const ObservationParams& observation, const DynamicModel& dynamics,
                 int render_width);

  // This frame's masks, shrunk by an integer factor to at most render_width, with their
  // cameras; sensors whose mask the cleaner refused are left out.
  void prepareViews(const std::vector<SensorInput>& inputs, const std::vector<CleanSensor>& sensors);
  int viewCount() const { return view_count_; }

  // One cost per hypothesis; `cues` (null when the method has none) adds its labelling cost.
  void observationCosts(const std::vector<Hypothesis>& hypotheses, const LabellingCues* cues,
                        std::vector<double>* costs);
  double transitionCost(const Hypothesis& previous, const Hypothesis& next, double dt) const;

 private:
  ObservationModel observation_model_;
  DynamicModel dynamic_model_;
  bool hypothesis_noise_;
  int render_width_;
  // Per-frame scratch, kept to avoid reallocation.
  std::vector<SensorView> views_;  // the first view_count_ are this frame's
  int view_count_ = 0;
  BinaryMask shrunk_mask_;
  std::vector<double> sensor_costs_;
  Silhouette silhouette_;
};

}  // namespace skeleton_fusion::core
