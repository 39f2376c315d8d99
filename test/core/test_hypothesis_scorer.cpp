#include <gtest/gtest.h>

#include "skeleton_fusion/core/hypothesis_scorer.h"
#include "skeleton_fusion/core/input_cleaner.h"
#include "synthetic_scene.h"

using namespace skeleton_fusion::core;

TEST(HypothesisScorer, ObservationCostIsEquationSixAndAMirroredCopyCostsItsOriginal) {
  const std::vector<PinholeCamera> cameras = ringOfCameras(2, 3.0, 160, 120);
  const Skeleton truth = walkingSkeleton(0.4);
  const SilhouetteRenderer renderer;
  std::vector<SensorInput> inputs(2);
  std::vector<CleanSensor> sensors(2);
  for (int k = 0; k < 2; ++k) {
    inputs[k].camera = cameras[k];
    inputs[k].mask = renderer.renderMask(truth, cameras[k]);
    sensors[k].mask_usable = true;
  }
  const ObservationParams observation{0.1, 0.1};
  HypothesisScorer scorer(observation, DynamicModel(), true, 160);
  scorer.prepareViews(inputs, sensors);
  ASSERT_EQ(scorer.viewCount(), 2);
  const Skeleton off = shifted(truth, {0.0, 0.2, 0.0});
  const std::vector<Hypothesis> hypotheses = {{HypothesisKind::kSensor, 0, truth, {}},
                                              {HypothesisKind::kSensor, 1, off, {}},
                                              {HypothesisKind::kMirroredSensor, 1, mirrored(off), {}}};
  std::vector<double> costs;
  scorer.observationCosts(hypotheses, nullptr, &costs);
  // The truth renders exactly its masks: D = 0 in both sensors, cost 2 (0 - 0.1)^2 / 0.1^2.
  EXPECT_NEAR(costs[0], 2.0, 1e-9);
  double expected = 0.0;
  for (int k = 0; k < 2; ++k) {
    Silhouette silhouette;
    renderer.render(off, cameras[k], &silhouette);
    const double d = normalisedXor(silhouette, RowPrefixCounts(inputs[k].mask));
    expected += (d - 0.1) * (d - 0.1) / 0.01;
  }
  EXPECT_NEAR(costs[1], expected, 1e-9);
  EXPECT_GT(costs[1], costs[0] + 1.0);
  EXPECT_DOUBLE_EQ(costs[2], costs[1]);
  // A sensor whose mask the cleaner refused is not scored against.
  sensors[1].mask_usable = false;
  scorer.prepareViews(inputs, sensors);
  EXPECT_EQ(scorer.viewCount(), 1);
}

TEST(HypothesisScorer, AMaskWithoutPixelsScoresAsNoMaskAtAll) {
  // Three sensors; sensor 1's mask of its person has no pixel. The cleaner leaves it out (and
  // counts it), so every hypothesis costs what it costs when sensor 1 has no mask: eq. 6 over
  // sensors 0 and 2 alone, hand-computed here.
  const std::vector<PinholeCamera> cameras = ringOfCameras(3, 3.0, 160, 120);
  const Skeleton truth = walkingSkeleton(0.7);
  const SilhouetteRenderer renderer;
  std::vector<SensorInput> inputs(3);
  for (int k = 0; k < 3; ++k) {
    inputs[k].has_skeleton = true;
    inputs[k].skeleton = truth;
    inputs[k].camera = cameras[k];
    inputs[k].mask = renderer.renderMask(truth, cameras[k]);
  }
  std::vector<SensorInput> emptied = inputs;
  emptied[1].mask = BinaryMask(160, 120);
  std::vector<SensorInput> absent = inputs;
  absent[1].mask = BinaryMask();
  std::vector<CleanSensor> emptied_sensors;
  std::vector<CleanSensor> absent_sensors;
  std::vector<std::string> warnings;
  InputCleaner emptied_cleaner;
  InputCleaner absent_cleaner;
  emptied_cleaner.clean(emptied, &emptied_sensors, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("sensor 1: user mask of 160x120 has no pixel"), std::string::npos) << warnings[0];
  EXPECT_EQ(emptied_cleaner.counts().empty_masks, 1);
  warnings.clear();
  absent_cleaner.clean(absent, &absent_sensors, &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(absent_cleaner.counts().empty_masks, 0);
  EXPECT_FALSE(emptied_sensors[1].mask_usable);
  EXPECT_TRUE(emptied_sensors[0].mask_usable && emptied_sensors[2].mask_usable);

  const ObservationParams observation{0.1, 0.1};
  HypothesisScorer with_emptied(observation, DynamicModel(), true, 160);
  HypothesisScorer with_absent(observation, DynamicModel(), true, 160);
  with_emptied.prepareViews(emptied, emptied_sensors);
  with_absent.prepareViews(absent, absent_sensors);
  EXPECT_EQ(with_emptied.viewCount(), 2);
  EXPECT_EQ(with_absent.viewCount(), 2);
  const Skeleton off = shifted(truth, {0.15, -0.1, 0.0});
  const std::vector<Hypothesis> hypotheses = {{HypothesisKind::kSensor, 0, truth, {}},
                                              {HypothesisKind::kSensor, 1, off, {}},
                                              {HypothesisKind::kMirroredSensor, 1, mirrored(off), {}}};
  std::vector<double> emptied_costs;
  std::vector<double> absent_costs;
  with_emptied.observationCosts(hypotheses, nullptr, &emptied_costs);
  with_absent.observationCosts(hypotheses, nullptr, &absent_costs);
  ASSERT_EQ(emptied_costs.size(), 3u);
  EXPECT_EQ(emptied_costs, absent_costs);
  // The truth: D = 0 in sensors 0 and 2, 2 (0 - 0.1)^2 / 0.1^2; the shifted one by hand.
  EXPECT_NEAR(emptied_costs[0], 2.0, 1e-9);
  double expected = 0.0;
  for (int k : {0, 2}) {
    Silhouette silhouette;
    renderer.render(off, cameras[k], &silhouette);
    const double d = normalisedXor(silhouette, RowPrefixCounts(inputs[k].mask));
    expected += (d - 0.1) * (d - 0.1) / 0.01;
  }
  EXPECT_NEAR(emptied_costs[1], expected, 1e-9);
  EXPECT_GT(emptied_costs[1], 3.0);
  // Scored against it anyway (as before the cleaner left such masks out), eq. 5's D has no
  // denominator and sensorCost counts the NaN as 0: the same costs, for a wasted rendering.
  emptied_sensors[1].mask_usable = true;
  HypothesisScorer against_nothing(observation, DynamicModel(), true, 160);
  against_nothing.prepareViews(emptied, emptied_sensors);
  EXPECT_EQ(against_nothing.viewCount(), 3);
  std::vector<double> against_nothing_costs;
  against_nothing.observationCosts(hypotheses, nullptr, &against_nothing_costs);
  EXPECT_EQ(against_nothing_costs, absent_costs);
}

TEST(HypothesisScorer, WithoutNoiseTermsTheTransitionIsEquationSevenAsPrinted) {
  JointSigmas speeds;
  speeds.fill(0.5);  // m/s per axis
  const DynamicModel dynamics(speeds, 2.0, 0.02);
  const HypothesisScorer paper(ObservationParams(), dynamics, false, 160);
  const HypothesisScorer with_noise(ObservationParams(), dynamics, true, 160);
  const Skeleton before = walkingSkeleton(0.0);
  Hypothesis a{HypothesisKind::kSensor, 0, before, {}};
  Hypothesis b{HypothesisKind::kSensor, 1, shifted(before, {0.03, 0.0, 0.04}), {}};
  b.noise.fill(0.05);
  const double dt = 0.05;
  // sigma_j = 2 * 0.5 m/s * 0.05 s = 0.05 m; |d|^2 = 0.0025 m^2 on each of 15 joints.
  EXPECT_NEAR(paper.transitionCost(a, b, dt), 15.0 * 0.0025 / (0.05 * 0.05), 1e-9);
  // With them: sigma_j^2 = 0.05^2 + 0.02^2 (a's floor) + 0.05^2 (b's noise).
  EXPECT_NEAR(with_noise.transitionCost(a, b, dt),
              15.0 * 0.0025 / (0.05 * 0.05 + 0.02 * 0.02 + 0.05 * 0.05), 1e-9);
}
