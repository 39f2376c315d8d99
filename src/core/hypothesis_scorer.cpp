#include "skeleton_fusion/core/hypothesis_scorer.h"

#include <algorithm>

namespace skeleton_fusion::core {

namespace {
// Eq. 7 as printed: the motion alone, no noise floor.
DynamicModel withoutNoise(const DynamicModel& dynamics, bool hypothesis_noise) {
  if (hypothesis_noise) return dynamics;
  return DynamicModel(dynamics.speedSigmas(), dynamics.scale(), 0.0);
}
}  // namespace

HypothesisScorer::HypothesisScorer(const ObservationParams& observation,
                                   const DynamicModel& dynamics, bool hypothesis_noise,
                                   int render_width)
    : observation_model_(observation),
      dynamic_model_(withoutNoise(dynamics, hypothesis_noise)),
      hypothesis_noise_(hypothesis_noise),
      render_width_(render_width) {}

void HypothesisScorer::setParams(const ObservationParams& observation,
                                 const DynamicModel& dynamics, int render_width) {
  observation_model_.setParams(observation);
  dynamic_model_ = withoutNoise(dynamics, hypothesis_noise_);
  render_width_ = render_width;
}

void HypothesisScorer::prepareViews(const std::vector<SensorInput>& inputs,
                                    const std::vector<CleanSensor>& sensors) {
  // The views keep their memory from frame to frame: no allocation once warm.
  if (views_.size() < inputs.size()) views_.resize(inputs.size());
  view_count_ = 0;
  for (size_t k = 0; k < inputs.size(); ++k) {
    if (!sensors[k].mask_usable) continue;
    const BinaryMask& mask = inputs[k].mask;
    const int factor = std::max(1, mask.width / render_width_);
    SensorView& view = views_[view_count_++];
    if (factor == 1) {
      view.mask_counts.assign(mask);
    } else {
      downsampleMaskInto(mask, factor, &shrunk_mask_);
      view.mask_counts.assign(shrunk_mask_);
    }
    view.camera = inputs[k].camera.scaledTo(view.mask_counts.width(), view.mask_counts.height());
    const BinaryMask& occluders = inputs[k].occluders;
    view.has_occluders = occluders.width == mask.width && occluders.height == mask.height;
    if (!view.has_occluders) continue;
    if (factor == 1) {
      view.occluder_counts.assign(occluders);
    } else {
      downsampleMaskInto(occluders, factor, &shrunk_mask_);
      view.occluder_counts.assign(shrunk_mask_);
    }
  }
}

void HypothesisScorer::observationCosts(const std::vector<Hypothesis>& hypotheses,
                                        const LabellingCues* cues, std::vector<double>* costs) {
  // The body model is left/right symmetric, so a mirrored skeleton covers exactly the pixels
  // of its original: its observation cost is the original's, and the masks alone can never
  // tell a swap. buildHypotheses() puts every sensor hypothesis before the mirrored ones.
  costs->resize(hypotheses.size());
  int sensor_count = 0;
  for (const Hypothesis& hypothesis : hypotheses) sensor_count = std::max(sensor_count, hypothesis.sensor + 1);
  sensor_costs_.assign(sensor_count, 0.0);
  for (size_t l = 0; l < hypotheses.size(); ++l) {
    const Hypothesis& hypothesis = hypotheses[l];
    double& cost = (*costs)[l];
    if (hypothesis.kind == HypothesisKind::kMirroredSensor) {
      cost = sensor_costs_[hypothesis.sensor];
    } else {
      cost = observation_model_.cost(hypothesis.skeleton, views_.data(), view_count_, &silhouette_);
      if (hypothesis.kind == HypothesisKind::kSensor) sensor_costs_[hypothesis.sensor] = cost;
    }
  }
  if (cues == nullptr) return;
  for (size_t l = 0; l < hypotheses.size(); ++l) (*costs)[l] += cues->cost(hypotheses[l].skeleton);
}

double HypothesisScorer::transitionCost(const Hypothesis& previous, const Hypothesis& next,
                                        double dt) const {
  if (!hypothesis_noise_) return dynamic_model_.cost(previous.skeleton, next.skeleton, dt);
  return dynamic_model_.cost(previous.skeleton, previous.noise, next.skeleton, next.noise, dt);
}

}  // namespace skeleton_fusion::core
