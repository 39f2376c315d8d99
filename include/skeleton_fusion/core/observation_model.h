// Observation model of the paper (eq. 5 and 6): a hypothesis skeleton is rendered into every
// sensor and its silhouette compared with that sensor's user mask.
//   D(k, l) = |S_k XOR S_{l,k}| / |S_k|          (eq. 5)
//   cost(l) = sum_k (D(k, l) - mu)^2 / sigma^2    (eq. 6, as a negative log-likelihood)
// A sensor whose mask is empty (area 0) says nothing about the hypothesis and adds no cost.
#pragma once

#include <vector>

#include "skeleton_fusion/core/binary_mask.h"
#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/core/silhouette_renderer.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

struct ObservationParams {
  double mu = 0.1;     // expected normalised XOR of a correct skeleton (depth noise, cylinders)
  double sigma = 0.1;  // its spread
};

// One sensor's mask prepared for scoring: the camera is at the mask's resolution.
struct SensorView {
  PinholeCamera camera;
  RowPrefixCounts mask_counts;
};

// Normalised XOR distance D of eq. 5 (XOR = |A| + |B| - 2 |A and B|). NaN when the mask is empty.
double normalisedXor(const Silhouette& silhouette, const RowPrefixCounts& mask_counts);

class ObservationModel {
 public:
  explicit ObservationModel(const ObservationParams& params = ObservationParams(),
                            SilhouetteRenderer renderer = SilhouetteRenderer());

  // (D - mu)^2 / sigma^2 for one sensor; 0 when D is NaN (empty mask).
  double sensorCost(double normalised_xor) const;
  // Eq. 6 summed over the views; `scratch` is reused between calls to avoid allocation.
  double cost(const Skeleton& hypothesis, const std::vector<SensorView>& views,
              Silhouette* scratch) const {
    return cost(hypothesis, views.data(), static_cast<int>(views.size()), scratch);
  }
  double cost(const Skeleton& hypothesis, const SensorView* views, int view_count,
              Silhouette* scratch) const;

  const ObservationParams& params() const { return params_; }
  void setParams(const ObservationParams& params) { params_ = params; }
  const SilhouetteRenderer& renderer() const { return renderer_; }

 private:
  ObservationParams params_;
  SilhouetteRenderer renderer_;
};

}  // namespace skeleton_fusion::core
