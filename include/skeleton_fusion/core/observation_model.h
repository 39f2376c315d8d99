// Observation model of the paper (eq. 5 and 6): a hypothesis skeleton is rendered into every
// sensor and its silhouette compared with that sensor's user mask.
//   D(k, l) = |S_k XOR S_{l,k}| / |S_k|          (eq. 5)
//   cost(l) = sum_k (D(k, l) - mu)^2 / sigma^2    (eq. 6, as a negative log-likelihood)
// A sensor whose mask is empty (area 0) says nothing about the hypothesis and adds no cost.
// With several people, the pixels of the others in front of this one (occluders) are neither
// this person nor background: where the silhouette falls on them it is not counted as wrong.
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
  bool has_occluders = false;      // other people's pixels are known
  RowPrefixCounts occluder_counts;  // those pixels (disjoint from the mask), when has_occluders
};

// Normalised XOR distance D of eq. 5 (XOR = |A| + |B| - 2 |A and B|). NaN when the mask is empty.
// With occluders O (disjoint from the mask B), the silhouette's pixels on O are left out:
// XOR = |A| - |A and O| + |B| - 2 |A and B|.
double normalisedXor(const Silhouette& silhouette, const RowPrefixCounts& mask_counts,
                     const RowPrefixCounts* occluder_counts = nullptr);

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
