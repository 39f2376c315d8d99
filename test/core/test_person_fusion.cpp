// Several people: one track per person through association, starts and ends, with the sensors'
// own user labels; one person fuses as a bare engine does.
#include <gtest/gtest.h>

#include "skeleton_fusion/core/frame_grouper.h"
#include "skeleton_fusion/core/person_fusion.h"
#include "synthetic_scene.h"

using namespace skeleton_fusion::core;

namespace {

FusionParams fullMirror() {
  FusionParams params;
  params.method = FusionMethod::kFullMirror;
  return params;
}

// The synthetic scene's inputs as captures of one user, labelled `user_id` in every sensor.
std::vector<SensorFrame> framesOf(const std::vector<SensorInput>& inputs, int user_id) {
  std::vector<SensorFrame> frames(inputs.size());
  for (size_t k = 0; k < inputs.size(); ++k) {
    frames[k].present = true;
    frames[k].camera = inputs[k].camera;
    SensorUser user;
    user.user_id = user_id;
    user.has_skeleton = inputs[k].has_skeleton;
    user.skeleton = inputs[k].skeleton;
    user.mask = inputs[k].mask;
    if (user.has_skeleton || !user.mask.empty()) frames[k].users.push_back(user);
  }
  return frames;
}

// A user with a skeleton and no mask.
SensorUser userWithSkeleton(int user_id, const Skeleton& skeleton) {
  SensorUser user;
  user.user_id = user_id;
  user.has_skeleton = true;
  user.skeleton = skeleton;
  return user;
}

// Two people 1.2 m apart, each sensor labelling them its own way.
SyntheticPeople twoPeople() {
  SyntheticSceneParams params;
  params.ring_radius = 3.5;
  return SyntheticPeople(2, 1.2, params);
}

// The scene's next frame fused (the frame first: its stamp is the scene's after next()).
std::vector<PersonEstimate> step(PersonFusion* fusion, SyntheticPeople* scene,
                                 const std::vector<bool>& visible = {}) {
  const std::vector<SensorFrame> frames = scene->next(visible);
  return fusion->process(scene->stamp(), frames);
}

double meanJointError(const Skeleton& estimate, const Skeleton& truth) {
  double sum = 0.0;
  int count = 0;
  for (int j = 0; j < kJointCount; ++j) {
    if (!estimate.isValid(j)) continue;
    sum += (estimate.positions[j] - truth.positions[j]).norm();
    ++count;
  }
  return count > 0 ? sum / count : 1e9;
}

// The track of each person in this frame's estimates (-1: none), by nearest truth.
std::array<int, 2> tracksOfPeople(const std::vector<PersonEstimate>& estimates, const SyntheticPeople& scene) {
  std::array<int, 2> ids{-1, -1};
  for (const PersonEstimate& estimate : estimates) {
    if (!estimate.output.valid) continue;
    for (int person = 0; person < 2; ++person) {
      if (meanJointError(estimate.output.skeleton, scene.truth()[person]) < 0.3) ids[person] = estimate.track_id;
    }
  }
  return ids;
}

}  // namespace

TEST(PersonFusion, OnePersonIsTrackOneAndFusesExactlyAsABareEngineFromItsStart) {
  PersonFusion fusion(fullMirror());
  FusionEngine reference(fullMirror());
  SyntheticScene scene;
  const int start_frames = fullMirror().tracking.start_frames;
  for (int f = 0; f < 60; ++f) {
    const SyntheticFrame frame = scene.nextFrame();
    const std::vector<PersonEstimate> estimates = fusion.process(frame.stamp, framesOf(frame.inputs, 1));
    if (f < start_frames - 1) {  // the sensors have not agreed for start_frames yet
      EXPECT_TRUE(estimates.empty()) << "frame " << f;
      continue;
    }
    const FusionOutput expected = reference.process(frame.stamp, frame.inputs);
    ASSERT_EQ(estimates.size(), 1u) << "frame " << f;
    EXPECT_EQ(estimates[0].track_id, 1);
    ASSERT_EQ(estimates[0].output.valid, expected.valid);
    for (int j = 0; j < kJointCount; ++j) {
      EXPECT_EQ(estimates[0].output.skeleton.positions[j], expected.skeleton.positions[j]);
    }
  }
  EXPECT_EQ(fusion.tracks()[0].engine->stats().frames, 60 - (start_frames - 1));
  EXPECT_EQ(fusion.trackingStats().started, 1);
}

TEST(PersonFusion, TwoPeopleKeepTheirOwnTracksWhateverLabelsTheSensorsGive) {
  PersonFusion fusion(fullMirror());
  SyntheticPeople scene = twoPeople();
  std::array<int, 2> first_ids{-1, -1};
  double error_sum[2] = {0.0, 0.0};
  int scored = 0;
  for (int f = 0; f < 150; ++f) {
    const std::vector<PersonEstimate> estimates = step(&fusion, &scene);
    if (f < 10) continue;
    ASSERT_EQ(estimates.size(), 2u) << "frame " << f;
    const std::array<int, 2> ids = tracksOfPeople(estimates, scene);
    if (first_ids[0] < 0) first_ids = ids;
    EXPECT_EQ(ids, first_ids) << "frame " << f;  // no identity switch
    for (const PersonEstimate& estimate : estimates) {
      const int person = estimate.track_id == first_ids[0] ? 0 : 1;
      error_sum[person] += meanJointError(estimate.output.skeleton, scene.truth()[person]);
    }
    ++scored;
  }
  EXPECT_NE(first_ids[0], first_ids[1]);
  EXPECT_GT(first_ids[0], 0);
  EXPECT_EQ(fusion.trackingStats().started, 2);
  // Each track fuses its own person: errors of a few centimetres, not the 1.2 m between them.
  EXPECT_LT(error_sum[0] / scored, 0.08);
  EXPECT_LT(error_sum[1] / scored, 0.08);
}

TEST(PersonFusion, ATrackSurvivesAShortOcclusionAndEndsAfterALongOne) {
  FusionParams params = fullMirror();
  PersonFusion fusion(params);
  SyntheticPeople scene = twoPeople();
  for (int f = 0; f < 30; ++f) step(&fusion, &scene);
  std::array<int, 2> ids = tracksOfPeople(step(&fusion, &scene), scene);
  ASSERT_GT(ids[1], 0);
  // 0.2 s (6 frames at 30 Hz) without the second person: the track coasts and keeps its id.
  for (int f = 0; f < 6; ++f) step(&fusion, &scene, {true, false});
  for (int f = 0; f < 10; ++f) step(&fusion, &scene);
  EXPECT_EQ(tracksOfPeople(step(&fusion, &scene), scene), ids);
  EXPECT_EQ(fusion.trackingStats().started, 2);
  EXPECT_EQ(fusion.trackingStats().ended, 0);

  // Longer than track_max_coast: the track ends; back, the person gets a new id.
  const int hidden = static_cast<int>(params.tracking.track_max_coast * 30.0) + 3;
  for (int f = 0; f < hidden; ++f) step(&fusion, &scene, {true, false});
  EXPECT_EQ(fusion.tracks().size(), 1u);
  EXPECT_EQ(fusion.trackingStats().ended, 1);
  for (int f = 0; f < 10; ++f) step(&fusion, &scene);
  const std::array<int, 2> after = tracksOfPeople(step(&fusion, &scene), scene);
  EXPECT_EQ(after[0], ids[0]);
  EXPECT_EQ(after[1], 3);  // never a reused id
}

TEST(PersonFusion, AGhostOfOneSensorOrOneFrameStartsNoTrack) {
  PersonFusion fusion(fullMirror());
  SyntheticScene scene;
  for (int f = 0; f < 20; ++f) {
    const SyntheticFrame frame = scene.nextFrame();
    std::vector<SensorFrame> frames = framesOf(frame.inputs, 1);
    // Sensor 0 sees a second "person" standing at the centre of the ring (1 m from the one
    // walking round it, in every sensor's view) the whole time: one sensor of three is not a
    // majority. In frame 10 sensors 1 and 2 see it too, for one frame only (start_frames 2).
    const Skeleton standing = walkingSkeleton(0.0);
    const Eigen::Vector3d torso = standing.positions[kTorso];
    const SensorUser ghost = userWithSkeleton(9, shifted(standing, {-torso.x(), -torso.y(), 0.0}));
    frames[0].users.push_back(ghost);
    if (f == 10) {
      frames[1].users.push_back(ghost);
      frames[2].users.push_back(ghost);
    }
    fusion.process(frame.stamp, frames);
  }
  EXPECT_EQ(fusion.tracks().size(), 1u);
  EXPECT_EQ(fusion.trackingStats().started, 1);
  EXPECT_GT(fusion.trackingStats().rejected, 20);
}

TEST(PersonFusion, OneSensorSplittingAPersonInTwoStartsNoSecondTrack) {
  PersonFusion fusion(fullMirror());
  SyntheticScene scene;
  for (int f = 0; f < 20; ++f) {
    const SyntheticFrame frame = scene.nextFrame();
    std::vector<SensorFrame> frames = framesOf(frame.inputs, 1);
    // Every sensor also gives a second user 0.3 m off the person (NiTE splitting a body): the
    // three agree, but they lie within the gate of the live track.
    for (SensorFrame& sensor : frames) sensor.users.push_back(userWithSkeleton(5, shifted(frame.truth, {0.3, 0.0, 0.0})));
    fusion.process(frame.stamp, frames);
  }
  EXPECT_EQ(fusion.tracks().size(), 1u);
  EXPECT_GT(fusion.trackingStats().duplicates, 0);
}

TEST(PersonFusion, OneUserOverTwoPeopleCostsNoMoreThanLosingThatSensor) {
  // Two people 0.5 m apart; from frame 40 sensors 0 and 1 merge them into one user (NiTE's
  // merge): one label over both bodies, its skeleton halfway between, 0.25 m off each. Only
  // sensor 2 tells them apart. The fusion must do as well as if sensors 0 and 1 saw nobody.
  SyntheticSceneParams params;
  params.ring_radius = 3.5;
  SyntheticPeople scene(2, 0.5, params);
  PersonFusion merged_fusion(fullMirror()), blind_fusion(fullMirror());
  double merged_error = 0.0, blind_error = 0.0;
  auto error = [&](const std::vector<PersonEstimate>& estimates) {
    double sum = 0.0;
    for (int person = 0; person < 2; ++person) {
      double best = 1e9;
      for (const PersonEstimate& estimate : estimates)
        best = std::min(best, meanJointError(estimate.output.skeleton, scene.truth()[person]));
      sum += best;
    }
    return sum / 2.0;
  };
  for (int f = 0; f < 120; ++f) {
    std::vector<SensorFrame> merged = scene.next(), blind = merged;
    for (int k = 0; k < 2 && f >= 40; ++k) {
      blind[k].users.clear();
      if (merged[k].users.size() != 2) continue;
      SensorUser one = merged[k].users[0];
      const SensorUser& other = merged[k].users[1];
      for (int j = 0; j < kJointCount; ++j) {
        one.skeleton.positions[j] = 0.5 * (one.skeleton.positions[j] + other.skeleton.positions[j]);
      }
      for (size_t i = 0; i < one.mask.pixels.size(); ++i) one.mask.pixels[i] |= other.mask.pixels[i];
      merged[k].users = {one};
    }
    const auto merged_estimates = merged_fusion.process(scene.stamp(), merged);
    const auto blind_estimates = blind_fusion.process(scene.stamp(), blind);
    if (f < 50) continue;
    ASSERT_EQ(merged_estimates.size(), 2u) << "frame " << f;
    merged_error += error(merged_estimates);
    blind_error += error(blind_estimates);
  }
  EXPECT_GT(merged_fusion.trackingStats().ambiguous, 120);
  EXPECT_EQ(merged_fusion.trackingStats().started, 2);
  EXPECT_LT(merged_error, blind_error * 1.05 + 70 * 0.005)
      << "mean error " << merged_error / 70 << " m with the merges, " << blind_error / 70 << " m without the sensors";
}

TEST(PersonFusion, ANewMethodRestartsTheEnginesAndOtherChangesApplyInPlace) {
  PersonFusion fusion(fullMirror());
  SyntheticScene scene;
  for (int f = 0; f < 20; ++f) {
    const SyntheticFrame frame = scene.nextFrame();
    fusion.process(frame.stamp, framesOf(frame.inputs, 1));
  }
  const long frames = fusion.tracks()[0].engine->stats().frames;
  FusionParams params = fullMirror();
  params.observation.mu = 0.2;
  params.kalman.gate = 3.0;
  fusion.setParams(params);  // in place: the engine keeps its history
  EXPECT_EQ(fusion.tracks()[0].engine->stats().frames, frames);
  EXPECT_DOUBLE_EQ(fusion.tracks()[0].engine->params().observation.mu, 0.2);

  params.method = FusionMethod::kKalman0;
  fusion.setParams(params);  // restart: a new engine of the new method, counts kept in the sum
  EXPECT_EQ(fusion.tracks()[0].engine->stats().frames, 0);
  EXPECT_EQ(fusion.engineStats().frames, frames);
  EXPECT_EQ(fusion.tracks()[0].engine->params().method, FusionMethod::kKalman0);

  params.lag = params.window;  // invalid: refused, nothing changes
  EXPECT_THROW(fusion.setParams(params), std::invalid_argument);
  EXPECT_EQ(fusion.params().lag, fullMirror().lag);
  params = fullMirror();
  params.tracking.association_gate = 0.0;
  EXPECT_THROW(fusion.setParams(params), std::invalid_argument);
}

TEST(PersonFusion, SensorFramesOfAGroupAreSpreadBySensorIndex) {
  FrameGrouper<SensorFrame> grouper(3, FrameGrouperParams());
  SensorFrame frame;
  frame.present = true;
  frame.users.resize(2);
  grouper.add(2, 10.0, frame, 10.0);
  grouper.add(0, 10.001, SensorFrame(), 10.0);
  const auto groups = grouper.poll(20.0);
  ASSERT_EQ(groups.size(), 1u);
  const std::vector<SensorFrame> frames = sensorFramesOf(groups[0], 3);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_FALSE(frames[1].present);
  EXPECT_TRUE(frames[2].present);
  EXPECT_EQ(frames[2].users.size(), 2u);
}

TEST(PersonFusion, ASkeletonWithoutPixelsInItsMaskFusesAsIfThatSensorHadNoMask) {
  // From frame 30 on, sensor 1's user keeps its skeleton but its mask has no pixel (a user
  // map that lost the user, or labels the person otherwise): fused exactly as with that mask
  // absent, frame by frame, and counted. With the true mask the output differs (the mask
  // matters, so the equality says something).
  PersonFusion emptied(fullMirror());
  PersonFusion absent(fullMirror());
  PersonFusion masked(fullMirror());
  SyntheticScene scene;
  int differing = 0;
  int compared = 0;
  for (int f = 0; f < 90; ++f) {
    const SyntheticFrame frame = scene.nextFrame();
    const std::vector<SensorFrame> full = framesOf(frame.inputs, 1);
    std::vector<SensorFrame> without_pixels = full;
    std::vector<SensorFrame> without_mask = full;
    if (f >= 30) {
      ASSERT_EQ(without_pixels[1].users.size(), 1u);
      BinaryMask& mask = without_pixels[1].users[0].mask;
      mask = BinaryMask(mask.width, mask.height);
      without_mask[1].users[0].mask = BinaryMask();
    }
    const std::vector<PersonEstimate> a = emptied.process(frame.stamp, without_pixels);
    const std::vector<PersonEstimate> b = absent.process(frame.stamp, without_mask);
    const std::vector<PersonEstimate> c = masked.process(frame.stamp, full);
    ASSERT_EQ(a.size(), b.size()) << "frame " << f;
    ASSERT_EQ(a.size(), c.size()) << "frame " << f;
    if (a.empty()) continue;
    ASSERT_EQ(a[0].output.valid, b[0].output.valid) << "frame " << f;
    for (int j = 0; j < kJointCount; ++j) {
      EXPECT_EQ(a[0].output.skeleton.positions[j], b[0].output.skeleton.positions[j]) << "frame " << f;
      EXPECT_EQ(a[0].output.skeleton.confidences[j], b[0].output.skeleton.confidences[j]) << "frame " << f;
      EXPECT_EQ(a[0].output.smoothed.positions[j], b[0].output.smoothed.positions[j]) << "frame " << f;
    }
    if (f >= 30) {
      ++compared;
      bool same = true;
      for (int j = 0; j < kJointCount; ++j) same &= a[0].output.skeleton.positions[j] == c[0].output.skeleton.positions[j];
      differing += same ? 0 : 1;
    }
  }
  EXPECT_EQ(compared, 60);
  EXPECT_GT(differing, 0);
  EXPECT_EQ(emptied.engineStats().input.empty_masks, 60);
  EXPECT_EQ(absent.engineStats().input.empty_masks, 0);
  EXPECT_EQ(emptied.engineStats().input.rejected_masks, 0);
}

TEST(PersonFusion, SensorsWithoutMasksOrIntrinsicsStartAndKeepTracks) {
  // Every sensor gives skeletons alone and no camera_info (a Kinect under its own tracker): no
  // field of view to say which sensors should see a place, so those with someone there count.
  // Both people get a track of their own from start_frames on, and keep it.
  PersonFusion fusion(fullMirror());
  SyntheticPeople scene = twoPeople();
  std::array<int, 2> first_ids{-1, -1};
  double error_sum[2] = {0.0, 0.0};
  int scored = 0;
  for (int f = 0; f < 120; ++f) {
    std::vector<SensorFrame> frames = scene.next();
    for (SensorFrame& frame : frames) {
      frame.camera = PinholeCamera(CameraIntrinsics(), frame.camera.worldToCamera());
      for (SensorUser& user : frame.users) user.mask = BinaryMask();
    }
    const std::vector<PersonEstimate> estimates = fusion.process(scene.stamp(), frames);
    if (f < fullMirror().tracking.start_frames - 1) {
      EXPECT_TRUE(estimates.empty()) << "frame " << f;
      continue;
    }
    ASSERT_EQ(estimates.size(), 2u) << "frame " << f;
    // Each track by the person whose torso it holds: without masks a track may take a
    // mirrored path for a while (arms and legs 0.4 m off), but it stays with its person.
    std::array<int, 2> ids{-1, -1};
    for (const PersonEstimate& estimate : estimates) {
      for (int person = 0; person < 2; ++person) {
        const double torso_error = (estimate.output.skeleton.positions[kTorso] -
                                    scene.truth()[person].positions[kTorso]).norm();
        if (torso_error < 0.3) ids[person] = estimate.track_id;
      }
    }
    if (first_ids[0] < 0) first_ids = ids;
    EXPECT_EQ(ids, first_ids) << "frame " << f;
    for (const PersonEstimate& estimate : estimates) {
      const int person = estimate.track_id == first_ids[0] ? 0 : 1;
      error_sum[person] += meanJointError(estimate.output.skeleton, scene.truth()[person]);
    }
    ++scored;
  }
  EXPECT_NE(first_ids[0], first_ids[1]);
  EXPECT_EQ(fusion.trackingStats().started, 2);
  EXPECT_EQ(fusion.trackingStats().ended, 0);
  EXPECT_EQ(fusion.engineStats().input.rejected_masks, 0);
  // Measured: 51 mm and 117 mm (the second person, nearer the sensors, goes mirrored in frames
  // 76-89: no silhouette to prefer a sensor's skeleton, the dynamic model alone chooses); with
  // masks both are under 80 mm (TwoPeopleKeepTheirOwnTracksWhateverLabelsTheSensorsGive).
  EXPECT_LT(error_sum[0] / scored, 0.07);
  EXPECT_LT(error_sum[1] / scored, 0.14);

  // A lone sensor's ghost still starts nothing: one of three is no majority.
  PersonFusion lone(fullMirror());
  SyntheticScene single;
  for (int f = 0; f < 20; ++f) {
    const SyntheticFrame frame = single.nextFrame();
    std::vector<SensorFrame> frames = framesOf(frame.inputs, 1);
    const Skeleton standing = walkingSkeleton(0.0);
    const Eigen::Vector3d torso = standing.positions[kTorso];
    frames[0].users.push_back(userWithSkeleton(9, shifted(standing, {-torso.x(), -torso.y(), 0.0})));
    for (SensorFrame& sensor : frames) {
      sensor.camera = PinholeCamera(CameraIntrinsics(), sensor.camera.worldToCamera());
      for (SensorUser& user : sensor.users) user.mask = BinaryMask();
    }
    lone.process(frame.stamp, frames);
  }
  EXPECT_EQ(lone.tracks().size(), 1u);
}
