#include "skeleton_fusion/core/observation_model.h"

#include <cmath>
#include <limits>

namespace skeleton_fusion::core {

double normalisedXor(const Silhouette& silhouette, const RowPrefixCounts& mask_counts,
                     const RowPrefixCounts* occluder_counts) {
  const int mask_area = mask_counts.total();
  if (mask_area == 0) return std::numeric_limits<double>::quiet_NaN();
  const int both = silhouette.overlap(mask_counts);
  const int on_occluders = occluder_counts == nullptr ? 0 : silhouette.overlap(*occluder_counts);
  const int exclusive = silhouette.area() - on_occluders + mask_area - 2 * both;
  return static_cast<double>(exclusive) / mask_area;
}

ObservationModel::ObservationModel(const ObservationParams& params, SilhouetteRenderer renderer)
    : params_(params), renderer_(std::move(renderer)) {}

double ObservationModel::sensorCost(double normalised_xor) const {
  if (std::isnan(normalised_xor)) return 0.0;
  const double deviation = (normalised_xor - params_.mu) / params_.sigma;
  return deviation * deviation;
}

double ObservationModel::cost(const Skeleton& hypothesis, const SensorView* views, int view_count,
                              Silhouette* scratch) const {
  double total = 0.0;
  for (int k = 0; k < view_count; ++k) {
    const SensorView& view = views[k];
    if (view.mask_counts.total() == 0) continue;
    renderer_.render(hypothesis, view.camera, scratch);
    total += sensorCost(normalisedXor(*scratch, view.mask_counts,
                                       view.has_occluders ? &view.occluder_counts : nullptr));
  }
  return total;
}

}  // namespace skeleton_fusion::core
