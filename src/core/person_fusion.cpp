#include "skeleton_fusion/core/person_fusion.h"

#include <stdexcept>

namespace skeleton_fusion::core {

PersonFusion::PersonFusion(const FusionParams& params) : params_(params) {
  tracks_.push_back({1, std::make_unique<FusionEngine>(params)});
}

std::vector<PersonEstimate> PersonFusion::process(double stamp,
                                                  const std::vector<SensorInput>& inputs) {
  // The association: one person, so everything any sensor sees is track 1's.
  std::vector<PersonEstimate> estimates;
  estimates.push_back({tracks_.front().id, tracks_.front().engine->process(stamp, inputs)});
  return estimates;
}

void PersonFusion::setParams(const FusionParams& params) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument(error);
  const bool restart = params.method != params_.method || params.window != params_.window;
  for (Track& track : tracks_) {
    if (restart) {
      track.engine = std::make_unique<FusionEngine>(params);
    } else {
      track.engine->setParams(params);
    }
  }
  params_ = params;
}

void PersonFusion::reset() {
  for (Track& track : tracks_) track.engine->reset();
}

}  // namespace skeleton_fusion::core
