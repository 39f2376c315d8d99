// A small synthetic scene for the engine's tests and the benchmark: a person walking
// a circle, watched by sensors on a ring, each giving a NiTE-like skeleton (jitter growing with
// the square of distance, outlier joints, left/right swaps when the person turns away, the far
// leg collapsing onto the near one when seen side-on) and a user mask (the true body rendered
// with slightly wider shapes than the fusion's own): ROS-free and data-free, lighter than
// the rig simulator (sim/); its errors depend only on the truth and the seed, never the fusion.
#pragma once

#include <random>
#include <vector>

#include "skeleton_fusion/core/fusion_engine.h"
#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

// The walking person at time t (seconds): a 1.75 m body walking a circle of radius 1 m about
// the world origin at 0.5 m/s, swinging arms and legs; z is up, the floor is z = 0.
Skeleton walkingSkeleton(double t);

// The skeleton with every joint moved by `offset`.
Skeleton shifted(const Skeleton& skeleton, const Eigen::Vector3d& offset);


// `count` Xtion-like sensors (58 x 45 degree field of view) on a ring of `radius` metres at
// 1.2 m height, all looking at the ring's centre, the first on the +x axis.
std::vector<PinholeCamera> ringOfCameras(int count, double radius, int width, int height);

struct SyntheticSceneParams {
  int sensor_count = 3;
  double ring_radius = 3.0;          // m
  int mask_width = 160;              // user mask resolution
  int mask_height = 120;
  double rate = 30.0;                // Hz
  unsigned seed = 1;
  double jitter_at_2m = 0.015;       // m, per-axis std of joint jitter at 2 m (grows with z^2)
  double outlier_probability = 0.03; // per joint and frame
  double outlier_range = 0.4;        // m, outliers are uniform in a cube of this half-size
  double mirror_probability = 0.8;   // chance that a turned-away person comes mirrored
  double mask_radius_scale = 1.15;   // the real body is a bit wider than the fusion's cylinders
};

struct SyntheticFrame {
  double stamp = 0.0;
  Skeleton truth;
  std::vector<SensorInput> inputs;  // one per sensor, skeletons in the world frame
};

class SyntheticScene {
 public:
  explicit SyntheticScene(const SyntheticSceneParams& params = SyntheticSceneParams());
  // Frames must be asked for in order (the sensors' swap state runs forward in time).
  SyntheticFrame nextFrame();
  const std::vector<PinholeCamera>& cameras() const { return cameras_; }

 private:
  Skeleton sensorSkeleton(int sensor, const Skeleton& truth);

  SyntheticSceneParams params_;
  std::vector<PinholeCamera> cameras_;
  SilhouetteRenderer mask_renderer_;
  std::mt19937 random_;
  std::vector<bool> turned_away_;
  std::vector<bool> mirroring_;
  long frame_index_ = 0;
};

// Several people walking the synthetic scene's circle side by side, person p shifted by
// p * spacing along x (each with its own seed), as captures of every user: each sensor labels
// them its own way (sensor k calls person p  (p * 5 + k) % 250 + 1, so labels differ between
// sensors), masks rendered from the truth, overlaps going to the lower person index.
class SyntheticPeople {
 public:
  SyntheticPeople(int people, double spacing, const SyntheticSceneParams& params = SyntheticSceneParams());
  // visible[p] false: person p is out of every sensor's sight in this frame (empty: all seen).
  std::vector<SensorFrame> next(const std::vector<bool>& visible = {});
  double stamp() const { return stamp_; }
  const std::vector<Skeleton>& truth() const { return truth_; }
  int userId(int sensor, int person) const { return (person * 5 + sensor) % 250 + 1; }

 private:
  std::vector<SyntheticScene> scenes_;
  double spacing_;
  SilhouetteRenderer renderer_;
  double stamp_ = 0.0;
  std::vector<Skeleton> truth_;
};

}  // namespace skeleton_fusion::core
