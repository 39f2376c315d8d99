#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "skeleton_fusion/core/fusion_engine.h"
#include "synthetic_scene.h"

using namespace skeleton_fusion::core;

namespace {

// Two sensors on a ring: masks are the true body; sensor 0 gives the truth, sensor 1 the
// truth displaced by `offset`.
std::vector<SensorInput> twoSensorFrame(double t, const Eigen::Vector3d& offset) {
  static const std::vector<PinholeCamera> cameras = ringOfCameras(2, 3.0, 160, 120);
  static const SilhouetteRenderer renderer;
  const Skeleton truth = walkingSkeleton(t);
  std::vector<SensorInput> inputs(2);
  for (int k = 0; k < 2; ++k) {
    inputs[k].has_skeleton = true;
    inputs[k].camera = cameras[k];
    inputs[k].mask = renderer.renderMask(truth, cameras[k]);
    inputs[k].skeleton = k == 0 ? truth : shifted(truth, offset);
  }
  return inputs;
}

FusionParams paramsFor(FusionMethod method) {
  FusionParams params;
  params.method = method;
  return params;
}

}  // namespace

TEST(FusionEngine, ViterbiPicksTheSensorWhoseSkeletonExplainsTheMasks) {
  FusionEngine engine(paramsFor(FusionMethod::kViterbiOnly));
  for (int f = 0; f < 30; ++f) {
    const double t = f / 30.0;
    const std::vector<SensorInput> inputs = twoSensorFrame(t, {0.0, 0.25, 0.0});
    const FusionOutput output = engine.process(t, inputs);
    ASSERT_TRUE(output.valid);
    EXPECT_EQ(output.winner_kind, HypothesisKind::kSensor);
    EXPECT_EQ(output.winner_sensor, 0) << "frame " << f;
    EXPECT_NEAR(meanJointDistance(output.skeleton, walkingSkeleton(t)), 0.0, 1e-12);
  }
  EXPECT_EQ(engine.stats().wins[0], 30);
}

TEST(FusionEngine, SmoothedEstimateIsTheBackTrackedHypothesisAtTheLag) {
  FusionParams params = paramsFor(FusionMethod::kFull);
  params.lag = 3;
  FusionEngine engine(params);
  for (int f = 0; f < 12; ++f) {
    const double t = f / 30.0;
    const FusionOutput output = engine.process(t, twoSensorFrame(t, {0.0, 0.25, 0.0}));
    ASSERT_TRUE(output.valid);
    EXPECT_EQ(output.smoothed_valid, f >= 3);
    if (!output.smoothed_valid) continue;
    EXPECT_NEAR(output.smoothed_stamp, (f - 3) / 30.0, 1e-12);
    // Sensor 0 (the truth) or the Kalman skeleton near it: never the displaced sensor.
    EXPECT_LT(meanJointDistance(output.smoothed, walkingSkeleton(output.smoothed_stamp)), 0.13);
  }
}

TEST(FusionEngine, KalmanZeroIsTheOrderZeroFilterOfAllSensors) {
  FusionEngine engine(paramsFor(FusionMethod::kKalman0));
  SkeletonKalmanFilter reference(0);
  for (int f = 0; f < 10; ++f) {
    const double t = f / 30.0;
    const std::vector<SensorInput> inputs = twoSensorFrame(t, {0.0, 0.1, 0.0});
    const FusionOutput output = engine.process(t, inputs);
    reference.step(f == 0 ? 0.0 : 1.0 / 30.0, {inputs[0].skeleton, inputs[1].skeleton});
    ASSERT_TRUE(output.valid);
    EXPECT_NEAR(meanJointDistance(output.skeleton, reference.estimate()), 0.0, 1e-12);
    EXPECT_EQ(output.winner_kind, HypothesisKind::kKalman);
  }
}

// Both sensors agree for 10 frames; then sensor 1 gives the mirrored truth (the masks, the true
// body, cannot tell a swap); after 30 frames the good sensor 0 loses the person. Returns the
// number of swapped outputs.
int swappedOutputs(FusionMethod method) {
  // A swapped *front* view, which NiTE does not give (it mirrors back views), so the back-view
  // cue (LabellingCueParams::back_view_angle) is off here; BackViewsCorrectASwappedStart tests it.
  FusionParams params = paramsFor(method);
  params.labelling.back_view_angle = 180.0;
  FusionEngine engine(params);
  int swapped_outputs = 0;
  for (int f = 0; f < 60; ++f) {
    const double t = f / 30.0;
    std::vector<SensorInput> inputs = twoSensorFrame(t, {0.0, 0.0, 0.0});
    if (f >= 10) inputs[1].skeleton = mirrored(walkingSkeleton(t));
    if (f >= 30) inputs[0].has_skeleton = false;
    const FusionOutput output = engine.process(t, inputs);
    if (!output.valid) return -1;
    const double to_truth = meanJointDistance(output.skeleton, walkingSkeleton(t));
    const double to_mirror = meanJointDistance(output.skeleton, mirrored(walkingSkeleton(t)));
    swapped_outputs += to_mirror < to_truth ? 1 : 0;
  }
  return swapped_outputs;
}

TEST(FusionEngine, MirroredHypothesesRepairASwappedSensor) {
  // The paper's method drifts to the swapped labelling once only the swapped sensor is left
  // (its Kalman filter follows the swapped measurements); full_mirror stays right.
  EXPECT_GT(swappedOutputs(FusionMethod::kFull), 10);
  EXPECT_EQ(swappedOutputs(FusionMethod::kFullMirror), 0);
}

TEST(FusionEngine, FilterStartsFromAMajorityOfTheSensorsNotALoneOne) {
  // Three sensors; in the first frame only the one seeing the person swapped has a skeleton.
  // The filter must wait for a majority, which then starts it in the right labelling.
  FusionEngine engine(paramsFor(FusionMethod::kFullMirror));
  int swapped_outputs = 0;
  static const std::vector<PinholeCamera> cameras = ringOfCameras(3, 3.0, 160, 120);
  for (int f = 0; f < 40; ++f) {
    const double t = f / 30.0;
    const Skeleton truth = walkingSkeleton(t);
    std::vector<SensorInput> inputs(3);
    for (int k = 0; k < 3; ++k) {
      inputs[k].camera = cameras[k];
      inputs[k].mask = SilhouetteRenderer().renderMask(truth, cameras[k]);
      inputs[k].has_skeleton = f > 0 || k == 2;
      inputs[k].skeleton = k == 2 ? mirrored(truth) : truth;
    }
    const FusionOutput output = engine.process(t, inputs);
    ASSERT_TRUE(output.valid);
    if (f >= 20) {
      swapped_outputs += meanJointDistance(output.skeleton, mirrored(truth)) <
                                 meanJointDistance(output.skeleton, truth)
                             ? 1
                             : 0;
    }
  }
  EXPECT_EQ(swapped_outputs, 0);
}

TEST(FusionEngine, BadJointsAndConfidencesAreRepairedAndCounted) {
  FusionEngine engine(paramsFor(FusionMethod::kFull));
  std::vector<SensorInput> inputs = twoSensorFrame(0.0, {0.0, 0.0, 0.0});
  inputs[1].skeleton.positions[kLeftHand].x() = std::nan("");
  inputs[1].skeleton.positions[kHead].z() = INFINITY;
  inputs[0].skeleton.confidences[kTorso] = 1.7;
  inputs[0].skeleton.confidences[kNeck] = -0.2;
  const FusionOutput output = engine.process(0.0, inputs);
  ASSERT_TRUE(output.valid);
  EXPECT_EQ(engine.stats().input.invalid_joints, 2);
  EXPECT_EQ(engine.stats().input.clamped_confidences, 2);
  EXPECT_EQ(output.warnings.size(), 4u);
  bool names_the_joint = false;
  for (const std::string& warning : output.warnings) {
    names_the_joint |= warning.find("left_hand") != std::string::npos;
  }
  EXPECT_TRUE(names_the_joint);
  for (int joint = 0; joint < kJointCount; ++joint) {
    EXPECT_TRUE(output.skeleton.positions[joint].allFinite());
    EXPECT_LE(output.skeleton.confidences[joint], 1.0);
    EXPECT_GE(output.skeleton.confidences[joint], 0.0);
  }
}

TEST(FusionEngine, MismatchedOrEmptyMasksLoseOnlyTheMask) {
  FusionEngine engine(paramsFor(FusionMethod::kViterbiOnly));
  std::vector<SensorInput> inputs = twoSensorFrame(0.0, {0.0, 0.3, 0.0});
  inputs[0].mask = BinaryMask(80, 60);  // camera is 160x120
  inputs[1].mask = BinaryMask(160, 120);  // no pixel: no information, fused without it
  const FusionOutput output = engine.process(0.0, inputs);
  EXPECT_TRUE(output.valid);
  EXPECT_EQ(engine.stats().input.rejected_masks, 1);
  EXPECT_EQ(engine.stats().input.empty_masks, 1);
  ASSERT_EQ(output.warnings.size(), 2u);
  EXPECT_NE(output.warnings[0].find("80x60"), std::string::npos) << output.warnings[0];
  EXPECT_NE(output.warnings[1].find("has no pixel of the person"), std::string::npos) << output.warnings[1];
  // A camera with zeros: its mask is ignored, the skeleton still counts.
  inputs = twoSensorFrame(1.0 / 30.0, {0.0, 0.3, 0.0});
  inputs[1].camera = PinholeCamera(CameraIntrinsics(), Eigen::Isometry3d::Identity());
  const FusionOutput second = engine.process(1.0 / 30.0, inputs);
  EXPECT_TRUE(second.valid);
  EXPECT_EQ(engine.stats().input.rejected_masks, 2);
}

TEST(FusionEngine, SkeletonBehindItsCameraIsIgnored) {
  FusionEngine engine(paramsFor(FusionMethod::kViterbiOnly));
  std::vector<SensorInput> inputs = twoSensorFrame(0.0, {0.0, 0.0, 0.0});
  // Put sensor 1's skeleton 7 m behind its camera (the camera is 3 m from the centre).
  const Eigen::Vector3d camera_position = inputs[1].camera.position();
  inputs[1].skeleton = shifted(inputs[1].skeleton, 2.5 * camera_position);
  const FusionOutput output = engine.process(0.0, inputs);
  ASSERT_TRUE(output.valid);
  EXPECT_EQ(engine.stats().input.rejected_skeletons, 1);
  EXPECT_EQ(output.winner_sensor, 0);
}

TEST(FusionEngine, StaleStampsDropLoopsResetGapsReinitialise) {
  FusionEngine engine(paramsFor(FusionMethod::kFull));
  const auto inputs = twoSensorFrame(0.0, {0.0, 0.1, 0.0});
  EXPECT_TRUE(engine.process(10.0, inputs).valid);
  EXPECT_TRUE(engine.process(10.1, inputs).valid);
  const FusionOutput same = engine.process(10.1, inputs);
  EXPECT_FALSE(same.valid);
  EXPECT_EQ(engine.stats().dropped_stale, 1);
  EXPECT_FALSE(engine.process(9.5, inputs).valid);  // older by 0.6 s: dropped
  EXPECT_EQ(engine.stats().dropped_stale, 2);
  EXPECT_TRUE(engine.process(8.0, inputs).valid);   // back by 2.1 s: a bag loop, reset
  EXPECT_EQ(engine.stats().resets, 1);
  EXPECT_TRUE(engine.process(9.5, inputs).valid);   // 1.5 s gap: re-initialised
  EXPECT_EQ(engine.stats().reinitialisations, 1);
  EXPECT_EQ(engine.stats().frames, 4);
  EXPECT_FALSE(engine.process(NAN, inputs).valid);
}

TEST(FusionEngine, NoSkeletonsAtAllGiveNoEstimateNotACrash) {
  FusionEngine engine(paramsFor(FusionMethod::kViterbiOnly));
  std::vector<SensorInput> inputs = twoSensorFrame(0.0, {0.0, 0.0, 0.0});
  for (SensorInput& input : inputs) input.has_skeleton = false;
  EXPECT_FALSE(engine.process(0.0, inputs).valid);
  EXPECT_FALSE(engine.process(0.1, {}).valid);
}

TEST(FusionEngine, ParametersAreValidatedByName) {
  FusionParams params;
  params.lag = 10;  // window 10
  try {
    FusionEngine engine(params);
    FAIL() << "lag equal to the window was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("lag 10"), std::string::npos) << error.what();
  }
  EXPECT_THROW(parseFusionMethod("viterbi"), std::invalid_argument);
  EXPECT_EQ(parseFusionMethod("full_mirror"), FusionMethod::kFullMirror);
  for (const std::string& name : fusionMethodNames()) {
    EXPECT_EQ(fusionMethodName(parseFusionMethod(name)), name);
  }
}

TEST(FusionEngine, StopsCoastingWhenNoSensorHasSeenThePersonForMaxCoast) {
  FusionParams params = paramsFor(FusionMethod::kFullMirror);
  params.max_coast = 0.3;
  FusionEngine engine(params);
  int valid_while_lost = 0;
  for (int f = 0; f < 90; ++f) {
    const double t = f / 30.0;
    std::vector<SensorInput> inputs = twoSensorFrame(t, {0.0, 0.0, 0.0});
    const bool lost = f >= 30 && f < 60;  // masks, but no skeleton from any sensor
    if (lost) {
      for (SensorInput& input : inputs) input.has_skeleton = false;
    }
    const FusionOutput output = engine.process(t, inputs);
    if (!lost) {
      EXPECT_TRUE(output.valid) << "frame " << f;
      EXPECT_LT(meanJointDistance(output.skeleton, walkingSkeleton(t)), 0.1) << "frame " << f;
    } else if (output.valid) {
      ++valid_while_lost;
    }
  }
  // Frames 30..39 are within 0.3 s of the last skeleton (frame 29): the filter predicts.
  EXPECT_EQ(valid_while_lost, 9);
  EXPECT_EQ(engine.stats().coasting_stops, 1);
}

// Three sensors on a ring; each sees the person's back when the torso faces more than 110
// degrees away from it, and then gives (as NiTE) the mirrored skeleton unless it "kept" the
// labels. From t = 4.5 s sensors 0 and 1 see the back; for the first second sensor 2 (seeing
// the front) is absent and every back view is mirrored, so the filter starts from a swapped
// majority. From then on sensor 1 keeps the labels of its back views (a skeleton facing away
// from its sensor, which a mirrored one never does).
int swappedOutputsAfterASwappedStart(double back_view_angle, int* back_views_seen) {
  FusionParams params = paramsFor(FusionMethod::kFullMirror);
  params.labelling.back_view_angle = back_view_angle;
  // One R for every measurement, so that the three sensors weigh alike and the swapped
  // majority holds the filter: this test is about the cue alone.
  params.measurement_depth_exponent = 0.0;
  params.inferred_noise_scale = 1.0;
  FusionEngine engine(params);
  const std::vector<PinholeCamera> cameras = ringOfCameras(3, 3.0, 160, 120);
  const SilhouetteRenderer renderer;
  int swapped_late = 0;
  *back_views_seen = 0;
  for (int f = 0; f < 150; ++f) {
    const double t = 4.5 + f / 30.0;
    const Skeleton truth = walkingSkeleton(t);
    std::vector<SensorInput> inputs(3);
    for (int k = 0; k < 3; ++k) {
      inputs[k].camera = cameras[k];
      inputs[k].mask = renderer.renderMask(truth, cameras[k]);
      Eigen::Vector3d to_camera = cameras[k].position() - truth.positions[kTorso];
      to_camera.z() = 0.0;
      const bool back_view = facingDirection(truth).dot(to_camera.normalized()) < std::cos(110.0 * M_PI / 180.0);
      const bool keeps_labels = f >= 30 && k == 1;
      inputs[k].has_skeleton = !(f < 30 && k == 2);
      inputs[k].skeleton = back_view && !keeps_labels ? mirrored(truth) : truth;
      if (back_view && keeps_labels) ++*back_views_seen;
    }
    const FusionOutput output = engine.process(t, inputs);
    if (f < 90 || !output.valid) continue;
    swapped_late += meanJointDistance(output.skeleton, mirrored(truth)) <
                    meanJointDistance(output.skeleton, truth) ? 1 : 0;
  }
  return swapped_late;
}

TEST(FusionEngine, BackViewsCorrectASwappedStart) {
  int back_views = 0;
  const int without_cue = swappedOutputsAfterASwappedStart(180.0, &back_views);
  ASSERT_GT(back_views, 20) << "the scene must give sensor 1 back views that keep the labels";
  EXPECT_GT(without_cue, 30) << "without the cue the swapped start persists";
  EXPECT_EQ(swappedOutputsAfterASwappedStart(120.0, &back_views), 0);
}

// The paper's method recomputed by hand: each frame's hypotheses (the two sensors, then the
// order-1 filter fed with both from the first frame on), eq. 5-6 against the masks, eq. 7 with
// sigma_j = speed_j * dt and no noise terms, and the best path over exactly the last M frames
// by brute force. The engine's zero-lag output must be that path's end, frame after frame.
TEST(FusionEngine, PaperMethodIsEquationsFiveToSevenOverASlidingWindow) {
  FusionParams params = paramsFor(FusionMethod::kPaper);
  params.window = 3;
  params.lag = 1;
  FusionEngine engine(params);
  SkeletonKalmanFilter filter(1, params.kalman);
  const ObservationModel observation(params.observation);
  const DynamicModel dynamics(params.joint_speed_sigmas, params.sigma_scale, 0.0);
  std::vector<std::vector<Skeleton>> hypotheses;
  std::vector<std::vector<double>> observation_costs;
  for (int f = 0; f < 8; ++f) {
    const double t = f / 30.0;
    // Sensor 1 is 0.1 m off, then 0.02 m off from frame 4: the choice changes over time.
    const std::vector<SensorInput> inputs = twoSensorFrame(t, {0.0, f < 4 ? 0.1 : 0.02, 0.0});
    const FusionOutput output = engine.process(t, inputs);
    ASSERT_TRUE(output.valid);

    filter.step(f == 0 ? 0.0 : 1.0 / 30.0, {inputs[0].skeleton, inputs[1].skeleton});
    hypotheses.push_back({inputs[0].skeleton, inputs[1].skeleton, filter.estimate()});
    std::vector<SensorView> views(2);
    for (int k = 0; k < 2; ++k) {
      views[k].camera = inputs[k].camera;
      views[k].mask_counts.assign(inputs[k].mask);
    }
    Silhouette scratch;
    observation_costs.emplace_back();
    for (const Skeleton& hypothesis : hypotheses.back()) {
      observation_costs.back().push_back(observation.cost(hypothesis, views, &scratch));
    }
    const int first = std::max(0, f - params.window + 1);
    double best_cost = std::numeric_limits<double>::infinity();
    std::vector<int> best_path;
    std::vector<int> path(f - first + 1, 0);
    while (true) {
      double cost = observation_costs[first][path[0]];
      for (size_t i = 1; i < path.size(); ++i) {
        cost += dynamics.cost(hypotheses[first + i - 1][path[i - 1]], hypotheses[first + i][path[i]],
                              1.0 / 30.0) +
                observation_costs[first + i][path[i]];
      }
      if (cost < best_cost) {
        best_cost = cost;
        best_path = path;
      }
      int i = static_cast<int>(path.size()) - 1;
      while (i >= 0 && ++path[i] == 3) path[i--] = 0;
      if (i < 0) break;
    }
    const Skeleton& expected = hypotheses[f][best_path.back()];
    for (int joint = 0; joint < kJointCount; ++joint) {
      EXPECT_LT((output.skeleton.positions[joint] - expected.positions[joint]).norm(), 1e-9)
          << "frame " << f << " joint " << jointName(joint);
    }
    if (best_path.size() >= 2) {
      ASSERT_TRUE(output.smoothed_valid);
      const Skeleton& smoothed = hypotheses[f - 1][best_path[best_path.size() - 2]];
      EXPECT_LT((output.smoothed.positions[kHead] - smoothed.positions[kHead]).norm(), 1e-9);
    }
  }
}
