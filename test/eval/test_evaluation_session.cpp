#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "synthetic_scene.h"
#include "skeleton_fusion/eval/evaluation_session.h"
#include "test_skeletons.h"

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
// missing every 10th frame. The truth moved by `mocap_from_world` (an uncalibrated MoCap
// frame), or none at all when `with_truth` is false.
EvaluationSession makeSession(const EvaluationOptions& options, double sensor_delay,
                              const Eigen::Isometry3d& mocap_from_world = Eigen::Isometry3d::Identity(),
                              bool with_truth = true) {
  EvaluationSession session(options);
  for (int i = 0; i <= 1200 && with_truth; ++i) {
    session.addTruth(i / 120.0, core::transformed(core::walkingSkeleton(i / 120.0), mocap_from_world));
  }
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

namespace {

using eval::IdentifiedSkeleton;

// Two people standing still: person 1 a T-pose at the origin, person 2 the same 3 m along x;
// truth at 120 Hz for 2 s. At t = 0.1, ..., 1.0 s:
//   fusion   track 7 on person 1, 20 mm off; track 8 on person 2, 60 mm off, for the first
//            five frames only; a ghost track 9 at x = 10 m in the third frame
//   xtion1   user 1 on person 1, 30 mm off; user 2 on person 2, 10 mm off
//   xtion2   user 5 on person 1, 10 mm off; nobody else
core::Skeleton personAt(int person, double dy) {
  return eval::test::shifted(eval::test::tPose(),
                             Eigen::Vector3d(person == 1 ? 0.0 : 3.0, dy, 0.0));
}

EvaluationSession twoPeopleSession(const EvaluationOptions& options) {
  EvaluationSession session(options);
  for (int i = 0; i <= 240; ++i) {
    session.addTruth(i / 120.0, std::vector<IdentifiedSkeleton>{{1, personAt(1, 0.0)},
                                                                {2, personAt(2, 0.0)}});
  }
  for (int f = 1; f <= 10; ++f) {
    const double t = f / 10.0;
    std::vector<IdentifiedSkeleton> fused{{7, personAt(1, 0.02)}};
    if (f <= 5) fused.push_back({8, personAt(2, 0.06)});
    if (f == 3) fused.push_back({9, eval::test::shifted(eval::test::tPose(), {10.0, 0.0, 0.0})});
    session.addEstimates("fusion", false, t, fused);
    session.addEstimates("xtion1", true, t, {{1, personAt(1, 0.03)}, {2, personAt(2, 0.01)}});
    session.addEstimates("xtion2", true, t, {{5, personAt(1, 0.01)}});
  }
  return session;
}

const eval::PersonReport& personOf(const eval::ReportRow& row, int person) {
  for (const auto& p : row.people) {
    if (p.person == person) return p;
  }
  throw std::runtime_error("no person " + std::to_string(person) + " in " + row.name);
}

}  // namespace

TEST(EvaluationSession, SeveralPeopleArePerPersonRowsAgainstAHandComputation) {
  EvaluationOptions options;
  options.fixed_latency = 0.0;
  const eval::EvaluationResult result = twoPeopleSession(options).result();
  ASSERT_EQ(result.rows.size(), 4u);  // xtion1, xtion2, best_sensor, fusion
  EXPECT_EQ(result.frames, 10);
  const eval::ReportRow& fused = row(result, "fusion");
  ASSERT_EQ(fused.people.size(), 2u);
  // Person 1: every joint 20 mm off. Person 2: 60 mm off in 5 frames, missed in 5.
  const eval::AccuracyFigures& one = personOf(fused, 1).summary.overall;
  const eval::AccuracyFigures& two = personOf(fused, 2).summary.overall;
  EXPECT_NEAR(one.mpjpe, 0.02, 1e-9);
  EXPECT_DOUBLE_EQ(one.within[0], 1.0);
  EXPECT_EQ(one.misses, 0);
  EXPECT_NEAR(two.mpjpe, 0.06, 1e-9);
  EXPECT_DOUBLE_EQ(two.within[0], 0.0);
  EXPECT_DOUBLE_EQ(two.within[1], 0.5);
  EXPECT_EQ(two.misses, 75);
  // Overall: both people's 300 truth joints pooled; the ghost changes no accuracy figure.
  const eval::AccuracyFigures& all = fused.summary.overall;
  EXPECT_EQ(all.count, 300);
  EXPECT_EQ(all.misses, 75);
  EXPECT_DOUBLE_EQ(all.within[0], 0.5);
  EXPECT_DOUBLE_EQ(all.within[1], 0.75);
  EXPECT_NEAR(all.mpjpe, (150 * 0.02 + 75 * 0.06) / 225, 1e-9);
  // Tracking: GT 20, TP 15, FN 5, FP 1 (the ghost), no switch: MOTA = 1 - 6 / 20; IDTP 15 of
  // 20 truth and 16 estimates: IDF1 = 30 / 36.
  ASSERT_TRUE(fused.tracking.has_value());
  EXPECT_EQ(fused.tracking->truth_count, 20);
  EXPECT_EQ(fused.tracking->matches, 15);
  EXPECT_EQ(fused.tracking->misses, 5);
  EXPECT_EQ(fused.tracking->false_positives, 1);
  EXPECT_EQ(fused.tracking->false_tracks, 1);
  EXPECT_EQ(fused.tracking->id_switches, 0);
  EXPECT_DOUBLE_EQ(fused.tracking->mota, 0.7);
  EXPECT_DOUBLE_EQ(fused.tracking->idf1, 30.0 / 36.0);
  EXPECT_EQ(personOf(fused, 2).tracking->identity, 8);

  // The oracle per person, from the users matched to that person: person 1 is xtion2's
  // (10 mm, not xtion1's 30), person 2 xtion1's (10 mm; xtion2 does not see them).
  const eval::ReportRow& best = row(result, "best_sensor");
  EXPECT_FALSE(best.tracking.has_value());
  EXPECT_NEAR(personOf(best, 1).summary.overall.mpjpe, 0.01, 1e-9);
  EXPECT_NEAR(personOf(best, 2).summary.overall.mpjpe, 0.01, 1e-9);
  EXPECT_EQ(best.summary.overall.misses, 0);
  // A sensor's users are tracks too: xtion2 misses person 2 throughout.
  const eval::ReportRow& second = row(result, "xtion2");
  EXPECT_EQ(personOf(second, 2).summary.overall.misses, 150);
  EXPECT_DOUBLE_EQ(second.tracking->mota, 0.5);
  EXPECT_NEAR(personOf(row(result, "xtion1"), 1).summary.overall.mpjpe, 0.03, 1e-9);
  // Common joints against the oracle, per person and pooled.
  ASSERT_TRUE(personOf(fused, 2).common.has_value());
  EXPECT_EQ(personOf(fused, 2).common->count, 75);
  EXPECT_NEAR(personOf(fused, 2).common->mpjpe, 0.06, 1e-9);
  EXPECT_NEAR(personOf(fused, 2).common->reference_mpjpe, 0.01, 1e-9);
  EXPECT_EQ(fused.common->count, 225);
  EXPECT_NEAR(fused.common->mpjpe, (150 * 0.02 + 75 * 0.06) / 225, 1e-9);
  EXPECT_NEAR(fused.common->reference_mpjpe, 0.01, 1e-9);
}

TEST(EvaluationSession, ASkeletonBeyondTheGateIsAFalsePositiveAndThePersonMissed) {
  EvaluationOptions options;
  options.fixed_latency = 0.0;
  const auto session = [&options]() {
    EvaluationSession s(options);
    for (int i = 0; i <= 120; ++i) s.addTruth(i / 120.0, eval::test::tPose());
    const core::Skeleton far = eval::test::shifted(eval::test::tPose(), {0.0, 0.6, 0.0});
    for (int f = 1; f <= 5; ++f) s.addEstimate("fusion", false, f / 10.0, &far);
    return s.result();
  };
  const eval::EvaluationResult gated = session();
  const eval::ReportRow& fused = row(gated, "fusion");
  EXPECT_TRUE(fused.people.empty());  // one person: no per-person section
  EXPECT_EQ(fused.summary.overall.misses, 75);
  EXPECT_TRUE(std::isnan(fused.summary.overall.mpjpe));
  EXPECT_EQ(fused.tracking->false_positives, 5);
  EXPECT_EQ(fused.tracking->false_tracks, 1);
  EXPECT_DOUBLE_EQ(fused.tracking->mota, -1.0);  // 1 - (5 + 5) / 5
  options.match_gate = 1.0;  // wide enough: scored as before, 600 mm off
  const eval::EvaluationResult wide = session();
  EXPECT_NEAR(row(wide, "fusion").summary.overall.mpjpe, 0.6, 1e-9);
  EXPECT_EQ(row(wide, "fusion").tracking->matches, 5);
  options.match_gate = 0.0;
  EXPECT_THROW(EvaluationSession{options}, std::invalid_argument);
}

TEST(EvaluationSession, AnEmptyTruthSampleMeansNobodyThereSoEveryTrackIsFalse) {
  EvaluationOptions options;
  options.fixed_latency = 0.0;
  EvaluationSession session(options);
  for (int i = 0; i <= 120; ++i) session.addTruth(i / 120.0, std::vector<IdentifiedSkeleton>{});
  const core::Skeleton someone = eval::test::tPose();
  for (int f = 1; f <= 4; ++f) session.addEstimate("fusion", false, f / 10.0, &someone);
  const eval::ReportRow fused = row(session.result(), "fusion");
  EXPECT_EQ(fused.tracking->frames, 4);
  EXPECT_EQ(fused.tracking->truth_count, 0);
  EXPECT_EQ(fused.tracking->false_positives, 4);
  EXPECT_TRUE(std::isnan(fused.tracking->mota));
  EXPECT_EQ(fused.summary.overall.count, 0);
}

TEST(EvaluationSession, RigidAlignmentMovesTheTruthOnceForEveryRowAndAbsorbsItsReferencesOffset) {
  // The truth in a frame turned 90 degrees about z and 3 m away. Fitted on xtion1 alone (a
  // constant 30 mm offset along y, a rigid move), the fit takes that offset in: xtion1 scores
  // 0, and the exact fusion the 30 mm, against the same moved truth.
  Eigen::Isometry3d mocap_from_world = Eigen::Isometry3d::Identity();
  mocap_from_world.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  mocap_from_world.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);
  EvaluationOptions options;
  options.fixed_latency = 0.0;
  options.alignment.rigid = true;
  options.alignment.reference_row = "xtion1";
  const eval::EvaluationResult result = makeSession(options, 0.0, mocap_from_world).result();
  ASSERT_TRUE(result.alignment.has_value());
  EXPECT_EQ(result.alignment->reference_row, "xtion1");
  EXPECT_EQ(result.alignment->frames, 240);
  EXPECT_EQ(result.alignment->rounds, 1);
  EXPECT_FALSE(result.alignment->alignment.mirrored);
  EXPECT_EQ(result.alignment->alignment.relabelled_frames, 0);
  EXPECT_NEAR(result.alignment->alignment.fit.rms, 0.0, 1e-9);
  Eigen::Isometry3d expected = mocap_from_world.inverse();
  expected.pretranslate(Eigen::Vector3d(0.0, 0.03, 0.0));
  EXPECT_TRUE(result.alignment->alignment.fit.transform.isApprox(expected, 1e-9));
  EXPECT_NEAR(row(result, "xtion1").summary.overall.mpjpe, 0.0, 1e-9);
  EXPECT_NEAR(row(result, "full_mirror").summary.overall.mpjpe, 0.03, 1e-9);
  EXPECT_TRUE(row(result, "full_mirror").truth_free.has_value());
  EXPECT_FALSE(row(result, "best_sensor").truth_free.has_value());

  // On the fusion instead: it scores 0, xtion1 the 30 mm.
  options.alignment.reference_row = "full_mirror";
  const eval::EvaluationResult on_fusion = makeSession(options, 0.0, mocap_from_world).result();
  EXPECT_NEAR(row(on_fusion, "full_mirror").summary.overall.mpjpe, 0.0, 1e-9);
  EXPECT_NEAR(row(on_fusion, "xtion1").summary.overall.mpjpe, 0.03, 1e-9);
}

TEST(EvaluationSession, WithoutTruthEachStreamHasItsTruthFreeFiguresOnly) {
  const eval::EvaluationResult result =
      makeSession(EvaluationOptions(), 0.0, Eigen::Isometry3d::Identity(), false).result();
  EXPECT_FALSE(result.truth);
  ASSERT_EQ(result.rows.size(), 3u);  // no best_sensor: it needs the truth
  EXPECT_EQ(result.rows[2].name, "full_mirror");
  EXPECT_EQ(result.frames, 240);
  const eval::TruthFreeFigures& fused = *result.rows[2].truth_free;
  EXPECT_EQ(fused.frames, 240);
  EXPECT_EQ(fused.skeleton_frames, 216);
  ASSERT_EQ(fused.to_sensors.size(), 2u);
  EXPECT_NEAR(fused.to_sensors[0].median, 0.03, 1e-9);
  // xtion2: 10 mm on the 96 even frames the fusion has, 120 mm on the 120 odd ones: median 120.
  EXPECT_EQ(fused.to_sensors[1].count, 216);
  EXPECT_NEAR(fused.to_sensors[1].median, 0.12, 1e-9);
  EXPECT_TRUE(result.rows[0].truth_free->to_sensors.empty());
  // The truth-free rows are the same with the truth.
  EvaluationOptions options;
  options.fixed_latency = 0.0;
  const eval::EvaluationResult with_truth = makeSession(options, 0.0).result();
  EXPECT_DOUBLE_EQ(row(with_truth, "xtion2").truth_free->steadiness.jitter,
                   result.rows[1].truth_free->steadiness.jitter);
}
