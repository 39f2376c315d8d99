#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "synthetic_scene.h"
#include "skeleton_fusion/eval/evaluation_session.h"

using namespace skeleton_fusion;
using eval::EvaluationOptions;
using eval::EvaluationSession;

namespace {

core::Skeleton shifted(core::Skeleton skeleton, double dy) {
  for (auto& position : skeleton.positions) position.y() += dy;
  return skeleton;
}

const eval::ReportRow& row(const eval::EvaluationResult& result, const std::string& name) {
  for (const auto& r : result.rows) {
    if (r.name == name) return r;
  }
  throw std::runtime_error("no row " + name);
}

// 10 s of a walking person, truth at 120 Hz; two sensors at 30 Hz: xtion1 always 30 mm off,
// xtion2 120 mm off except on even frames where it is 10 mm off; a fusion stream exact but
// missing every 10th frame.
EvaluationSession makeSession(const EvaluationOptions& options, double sensor_delay) {
  EvaluationSession session(options);
  for (int i = 0; i <= 1200; ++i) session.addTruth(i / 120.0, core::walkingSkeleton(i / 120.0));
  for (int f = 30; f < 270; ++f) {
    const double t = f / 30.0;
    const core::Skeleton one = shifted(core::walkingSkeleton(t), 0.03);
    const core::Skeleton two = shifted(core::walkingSkeleton(t), f % 2 == 0 ? 0.01 : 0.12);
    // The sensors' clock runs sensor_delay late: a capture of time t is stamped t + delay.
    session.addEstimate("xtion1", true, t + sensor_delay, &one);
    session.addEstimate("xtion2", true, t + sensor_delay, &two);
    const core::Skeleton exact = core::walkingSkeleton(t);
    session.addEstimate("full_mirror", false, t + sensor_delay, f % 10 == 0 ? nullptr : &exact);
  }
  return session;
}

}  // namespace

TEST(EvaluationSession, RowsInOrderWithTheOracleChoosingPerInstant) {
  EvaluationOptions options;
  options.fixed_latency = 0.0;
  const eval::EvaluationResult result = makeSession(options, 0.0).result();
  ASSERT_EQ(result.rows.size(), 4u);
  EXPECT_EQ(result.rows[0].name, "xtion1");
  EXPECT_EQ(result.rows[1].name, "xtion2");
  EXPECT_EQ(result.rows[2].name, "best_sensor");
  EXPECT_EQ(result.rows[3].name, "full_mirror");
  EXPECT_EQ(result.frames, 240);
  EXPECT_FALSE(result.latency_estimated);

  EXPECT_NEAR(row(result, "xtion1").summary.overall.mpjpe, 0.03, 1e-9);
  EXPECT_NEAR(row(result, "xtion2").summary.overall.mpjpe, 0.065, 1e-9);  // half 10, half 120 mm
  // The oracle takes xtion2 (10 mm) on even frames and xtion1 (30 mm) on odd ones.
  const eval::AccuracyFigures& best = row(result, "best_sensor").summary.overall;
  EXPECT_NEAR(best.mpjpe, 0.02, 1e-9);
  EXPECT_DOUBLE_EQ(best.within[0], 1.0);  // all within 50 mm
  EXPECT_EQ(best.misses, 0);
  // The fusion's missing frames (1 in 10) count beyond every threshold.
  const eval::AccuracyFigures& fused = row(result, "full_mirror").summary.overall;
  EXPECT_NEAR(fused.within[0], 0.9, 1e-12);
  EXPECT_NEAR(fused.mpjpe, 0.0, 1e-9);
  EXPECT_EQ(fused.misses, 24 * 15);
}

TEST(EvaluationSession, CommonJointsAgainstTheOracleAndLabellingOfTheOtherRows) {
  EvaluationOptions options;
  options.fixed_latency = 0.0;
  const eval::EvaluationResult result = makeSession(options, 0.0).result();
  // The fusion misses frames 30, 40, ... (even ones, where the oracle is 10 mm off): of the
  // 240 frame pairs, the 216 both have count, 96 even (10 mm) and 120 odd (30 mm) for the
  // oracle, 0 for the fusion.
  const eval::ReportRow& fused = row(result, "full_mirror");
  ASSERT_TRUE(fused.common.has_value());
  EXPECT_EQ(fused.common->reference, "best_sensor");
  EXPECT_EQ(fused.common->frames, 240);
  EXPECT_EQ(fused.common->count, 216 * 15);
  EXPECT_NEAR(fused.common->mpjpe, 0.0, 1e-9);
  EXPECT_NEAR(fused.common->reference_mpjpe, (96 * 0.01 + 120 * 0.03) / 216, 1e-9);
  // A sensor against the oracle: every frame.
  const eval::ReportRow& one = row(result, "xtion1");
  ASSERT_TRUE(one.common.has_value());
  EXPECT_NEAR(one.common->mpjpe, 0.03, 1e-9);
  EXPECT_NEAR(one.common->reference_mpjpe, 0.02, 1e-9);
  EXPECT_FALSE(row(result, "best_sensor").common.has_value());
  // Labelling: for the fusion and the oracle, not for the sensors; nothing swapped here.
  EXPECT_FALSE(one.labelling.has_value());
  ASSERT_TRUE(fused.labelling.has_value());
  EXPECT_EQ(fused.labelling->swapped_frames, 0);
  EXPECT_TRUE(fused.labelling->durations.empty());
  EXPECT_TRUE(row(result, "best_sensor").labelling.has_value());
}

// The same walk seen by two sensors with zero-mean noise (20 mm per axis, seeded) stamped
// `sensor_delay` late, and an exact fusion stream stamped as late.
EvaluationSession noisySession(const EvaluationOptions& options, double sensor_delay) {
  const unsigned seed = 7;
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 0.02);
  EvaluationSession session(options);
  for (int i = 0; i <= 1200; ++i) session.addTruth(i / 120.0, core::walkingSkeleton(i / 120.0));
  for (int f = 30; f < 270; ++f) {
    const double t = f / 30.0;
    for (const char* sensor : {"xtion1", "xtion2"}) {
      core::Skeleton seen = core::walkingSkeleton(t);
      for (auto& position : seen.positions) {
        position += Eigen::Vector3d(noise(random), noise(random), noise(random));
      }
      session.addEstimate(sensor, true, t + sensor_delay, &seen);
    }
    const core::Skeleton exact = core::walkingSkeleton(t);
    session.addEstimate("full_mirror", false, t + sensor_delay, &exact);
  }
  return session;
}

TEST(EvaluationSession, LatencyIsEstimatedFromTheSensorsAndAppliedToEveryRow) {
  EvaluationOptions options;
  options.latency_search.min_latency = -0.2;
  options.latency_search.max_latency = 0.2;
  const eval::EvaluationResult result = noisySession(options, 0.06).result();
  EXPECT_TRUE(result.latency_estimated);
  EXPECT_NEAR(result.latency, 0.06, 0.005);
  // Scored with the latency found, the exact fusion stream is exact again.
  EXPECT_LT(row(result, "full_mirror").summary.overall.mpjpe, 0.005);

  options.fixed_latency = 0.0;  // not compensated: the walking motion makes it an error
  const eval::EvaluationResult raw = noisySession(options, 0.06).result();
  EXPECT_GT(row(raw, "full_mirror").summary.overall.mpjpe, 0.02);
}

TEST(EvaluationSession, BadOptionsAreNamed) {
  EvaluationOptions options;
  options.sensor_sync_window = 0.0;
  try {
    EvaluationSession session(options);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("sensor_sync_window"), std::string::npos);
  }
}
