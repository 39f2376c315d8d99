#include <gtest/gtest.h>

#include <cmath>

#include "skeleton_fusion/core/observation_model.h"
#include "synthetic_scene.h"

using namespace skeleton_fusion::core;

namespace {
SensorView viewOf(const PinholeCamera& camera, const BinaryMask& mask) {
  return SensorView{camera, RowPrefixCounts(mask)};
}
}  // namespace

TEST(ObservationModel, NormalisedXorMatchesPixelCounting) {
  const std::vector<PinholeCamera> cameras = ringOfCameras(2, 3.0, 160, 120);
  const SilhouetteRenderer renderer;
  const Skeleton truth = walkingSkeleton(0.0);
  Skeleton shifted = truth;
  for (auto& position : shifted.positions) position += Eigen::Vector3d(0.0, 0.15, 0.05);
  for (const PinholeCamera& camera : cameras) {
    const BinaryMask mask = renderer.renderMask(truth, camera);
    ASSERT_GT(mask.area(), 200);
    Silhouette silhouette;
    renderer.render(shifted, camera, &silhouette);
    const double expected = static_cast<double>(xorCount(mask, silhouette.toMask())) / mask.area();
    EXPECT_NEAR(normalisedXor(silhouette, RowPrefixCounts(mask)), expected, 1e-12);
    EXPECT_GT(expected, 0.1);
  }
}

TEST(ObservationModel, PixelsOfOccludersAreNotCountedAgainstTheSilhouette) {
  // The mask is the person's pixels outside a block another person covers (the occluder): the
  // silhouette's pixels on the occluder are neither right nor wrong, the rest count as before.
  const PinholeCamera camera = ringOfCameras(1, 3.0, 160, 120)[0];
  const SilhouetteRenderer renderer;
  const Skeleton truth = walkingSkeleton(0.0);
  BinaryMask full = renderer.renderMask(truth, camera);
  BinaryMask mask = full, occluders(full.width, full.height);
  for (int y = 0; y < full.height; ++y) {
    for (int x = 0; x < full.width / 2 + 3; ++x) {
      occluders.set(x, y, 1);
      mask.set(x, y, 0);
    }
  }
  ASSERT_GT(mask.area(), 100);
  Silhouette silhouette;
  renderer.render(truth, camera, &silhouette);
  int silhouette_off_occluders = 0, silhouette_on_mask = 0;
  const BinaryMask rendered = silhouette.toMask();
  for (int y = 0; y < full.height; ++y) {
    for (int x = 0; x < full.width; ++x) {
      if (!rendered.at(x, y) || occluders.at(x, y)) continue;
      ++silhouette_off_occluders;
      silhouette_on_mask += mask.at(x, y);
    }
  }
  const double expected =
      static_cast<double>(silhouette_off_occluders + mask.area() - 2 * silhouette_on_mask) / mask.area();
  const RowPrefixCounts occluder_counts(occluders);
  EXPECT_NEAR(normalisedXor(silhouette, RowPrefixCounts(mask), &occluder_counts), expected, 1e-12);
  EXPECT_LT(expected, 0.01);  // the true body, cut by the occluder, fits the rest exactly
  EXPECT_GT(normalisedXor(silhouette, RowPrefixCounts(mask)), 0.5);  // occluders as background
}

TEST(ObservationModel, CostIsEquationSixSummedOverSensors) {
  const std::vector<PinholeCamera> cameras = ringOfCameras(3, 3.0, 160, 120);
  const ObservationModel model;  // mu = 0.1, sigma = 0.1
  const Skeleton truth = walkingSkeleton(1.0);
  std::vector<SensorView> views;
  for (const PinholeCamera& camera : cameras) {
    views.push_back(viewOf(camera, model.renderer().renderMask(truth, camera)));
  }
  Silhouette scratch;
  // The hypothesis that made the masks has D = 0 everywhere: (0 - 0.1)^2 / 0.1^2 = 1 per sensor.
  EXPECT_NEAR(model.cost(truth, views, &scratch), 3.0, 1e-9);
  // An empty mask adds nothing and divides by nothing.
  views[1] = viewOf(cameras[1], BinaryMask(160, 120));
  EXPECT_NEAR(model.cost(truth, views, &scratch), 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(model.sensorCost(std::nan("")), 0.0);
  // A hypothesis far from the masks: D = 1 (nothing overlaps) -> (1 - 0.1)^2 / 0.01 = 81.
  Skeleton away = truth;
  for (auto& position : away.positions) position += Eigen::Vector3d(0.0, 0.0, 5.0);
  EXPECT_NEAR(model.cost(away, views, &scratch), 2 * 81.0, 1e-9);
}

TEST(ObservationModel, ParametersShapeTheCost) {
  ObservationModel model(ObservationParams{0.2, 0.05});
  EXPECT_NEAR(model.sensorCost(0.3), 4.0, 1e-12);  // (0.3 - 0.2)^2 / 0.05^2
  EXPECT_NEAR(model.sensorCost(0.2), 0.0, 1e-12);
}
