// bench_fusion: per-frame cost of FusionEngine::process on the synthetic scene, and of
// PersonFusion::process (association, track management and one engine per person) on several
// people. Arguments: sensors K, mask width (160 or 640, 4:3), render width, method index;
// people, sensors for the several-people rows. mask_w 0: sensors without masks.
// Targets (issue 2): K = 3 at 160x120 under 200 us; K = 8 at 640x480 under 2 ms, one core.
//   bench_fusion --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <vector>

#include "skeleton_fusion/core/fusion_engine.h"
#include "skeleton_fusion/core/person_fusion.h"
#include "synthetic_scene.h"

namespace sf = skeleton_fusion::core;

namespace {

// mask_width 0: sensors without masks (skeletons alone, the camera's pose without intrinsics).
std::vector<sf::SyntheticFrame> makeFrames(int sensors, int mask_width, int count) {
  sf::SyntheticSceneParams params;
  params.sensor_count = sensors;
  params.mask_width = mask_width > 0 ? mask_width : 160;
  params.mask_height = params.mask_width * 3 / 4;
  sf::SyntheticScene scene(params);
  std::vector<sf::SyntheticFrame> frames;
  for (int i = 0; i < count; ++i) {
    frames.push_back(scene.nextFrame());
    if (mask_width > 0) continue;
    for (sf::SensorInput& input : frames.back().inputs) {
      input.mask = sf::BinaryMask();
      input.camera = sf::PinholeCamera(sf::CameraIntrinsics(), input.camera.worldToCamera());
    }
  }
  return frames;
}

void BM_FusionFrame(benchmark::State& state) {
  const int sensors = static_cast<int>(state.range(0));
  const int mask_width = static_cast<int>(state.range(1));
  const int render_width = static_cast<int>(state.range(2));
  const auto method = static_cast<sf::FusionMethod>(state.range(3));
  const std::vector<sf::SyntheticFrame> frames = makeFrames(sensors, mask_width, 150);

  sf::FusionParams params;
  params.method = method;
  params.window = 10;
  params.render_width = render_width;
  sf::FusionEngine engine(params);
  long index = 0;
  for (auto _ : state) {
    const sf::SyntheticFrame& frame = frames[index % frames.size()];
    const double stamp = index / 30.0;  // keeps increasing across laps of the recorded frames
    benchmark::DoNotOptimize(engine.process(stamp, frame.inputs));
    ++index;
  }
  state.SetLabel(sf::fusionMethodName(method));
}

// Several people 1.2 m apart, each sensor labelling them its own way, full_mirror.
void BM_SeveralPeopleFrame(benchmark::State& state) {
  const int people = static_cast<int>(state.range(0));
  sf::SyntheticSceneParams scene_params;
  scene_params.sensor_count = static_cast<int>(state.range(1));
  scene_params.ring_radius = 4.0;
  sf::SyntheticPeople scene(people, 1.2, scene_params);
  std::vector<std::vector<sf::SensorFrame>> frames;
  for (int i = 0; i < 150; ++i) frames.push_back(scene.next());
  sf::FusionParams params;
  params.method = sf::FusionMethod::kFullMirror;
  sf::PersonFusion fusion(params);
  long index = 0;
  size_t tracks = 0;
  for (auto _ : state) {
    if (index > 0 && index % frames.size() == 0) {
      // The recording starts again elsewhere: new people, not a jump of the old ones.
      state.PauseTiming();
      fusion.reset();
      state.ResumeTiming();
    }
    const double stamp = index / 30.0;
    const auto estimates = fusion.process(stamp, frames[index % frames.size()]);
    tracks = estimates.size();
    ++index;
  }
  state.counters["tracks"] = static_cast<double>(tracks);
}

// The association alone: every sensor's skeletons against the tracks.
void BM_Association(benchmark::State& state) {
  const int people = static_cast<int>(state.range(0));
  sf::SyntheticSceneParams scene_params;
  scene_params.sensor_count = static_cast<int>(state.range(1));
  scene_params.ring_radius = 4.0;
  sf::SyntheticPeople scene(people, 1.2, scene_params);
  const std::vector<sf::SensorFrame> frames = scene.next();
  std::vector<sf::BodyAnchors> tracks;
  for (const sf::Skeleton& truth : scene.truth()) tracks.push_back(sf::bodyAnchors(truth));
  for (auto _ : state) {
    for (const sf::SensorFrame& frame : frames) {
      std::vector<sf::BodyAnchors> skeletons;
      for (const sf::SensorUser& user : frame.users) skeletons.push_back(sf::bodyAnchors(user.skeleton));
      benchmark::DoNotOptimize(sf::associateSkeletons(tracks, skeletons, 0.4));
    }
  }
}

constexpr int kFullMirror = static_cast<int>(sf::FusionMethod::kFullMirror);
constexpr int kFull = static_cast<int>(sf::FusionMethod::kFull);
constexpr int kKalman0 = static_cast<int>(sf::FusionMethod::kKalman0);

}  // namespace

BENCHMARK(BM_FusionFrame)
    ->ArgNames({"K", "mask_w", "render_w", "method"})
    ->Args({1, 160, 160, kFullMirror})
    ->Args({3, 160, 160, kFullMirror})
    ->Args({8, 160, 160, kFullMirror})
    ->Args({1, 640, 160, kFullMirror})
    ->Args({3, 640, 160, kFullMirror})
    ->Args({8, 640, 160, kFullMirror})
    ->Args({8, 640, 640, kFullMirror})
    ->Args({3, 160, 160, kFull})
    ->Args({3, 160, 160, kKalman0})
    ->Args({3, 0, 160, kFullMirror})
    ->Args({8, 0, 160, kFullMirror})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SeveralPeopleFrame)
    ->ArgNames({"people", "K"})
    ->Args({1, 3})
    ->Args({2, 3})
    ->Args({4, 3})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Association)->ArgNames({"people", "K"})->Args({4, 8})->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
