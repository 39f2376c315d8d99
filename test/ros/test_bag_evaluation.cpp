#include <gtest/gtest.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include <deque>

#include "../eval/test_skeletons.h"
#include "skeleton_fusion/eval/evaluation_report.h"
#include "skeleton_fusion/ros/bag_evaluation.h"
#include "skeleton_fusion/ros/bag_fusion.h"
#include "skeleton_fusion/config/fusion_params_file.h"
#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/simulation_bag.h"
#include "truth_error.h"

namespace sf = skeleton_fusion;

namespace {

// A short simulated rig, fused with the main method and kalman0.
std::string fusedBag() {
  static const std::string fused = testing::TempDir() + "bag_evaluation_fused.bag";
  static bool written = false;
  if (!written) {
    sf::SimulationBagOptions simulation;
    simulation.simulation.rig_file = SKELETON_FUSION_SOURCE_DIR "/config/rig_3_xtion.yaml";
    simulation.simulation.errors_file = SKELETON_FUSION_SOURCE_DIR "/config/nite_error_model.yaml";
    simulation.simulation.motions = {"builtin:walk_circle"};
    simulation.simulation.duration = 8.0;
    simulation.output = testing::TempDir() + "bag_evaluation_input.bag";
    sf::writeSimulationBag(simulation);
    sf::BagFusionOptions fusion;
    fusion.input = simulation.output;
    fusion.output = fused;
    fusion.params = sf::loadFusionParamsFile(SKELETON_FUSION_SOURCE_DIR "/config/fusion.yaml");
    fusion.extra_methods = {"kalman0"};
    sf::fuseBag(fusion);
    written = true;
  }
  return fused;
}

// A SkeletonArray with the T-pose of the evaluation tests, stamped `stamp`, in `frame`.
sf::SkeletonArray tPoseArray(double stamp, const std::string& frame) {
  sf::SkeletonArray array;
  array.header.stamp = ros::Time(stamp);
  array.header.frame_id = frame;
  array.skeletons.push_back(sf::toMsg(sf::eval::test::tPose(), 1));
  return array;
}

// A hand-written bag: `topic` -> the stamps of its T-pose messages (in the world frame).
std::string handWrittenBag(const std::string& name,
                           const std::vector<std::pair<std::string, std::vector<double>>>& topics) {
  const std::string path = testing::TempDir() + name;
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (const auto& [topic, stamps] : topics) {
    for (const double stamp : stamps) bag.write(topic, ros::Time(stamp), tPoseArray(stamp, "world"));
  }
  return path;
}

// The std::invalid_argument that evaluating `options` throws (fails the test if none).
std::string evaluationError(const sf::BagEvaluationOptions& options) {
  try {
    sf::evaluateBag(options);
    ADD_FAILURE() << options.bag << ": no exception";
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const sf::eval::ReportRow& row(const sf::eval::EvaluationResult& result, const std::string& name) {
  for (const auto& r : result.rows) {
    if (r.name == name) return r;
  }
  throw std::runtime_error("no row " + name);
}

}  // namespace

TEST(BagEvaluation, EveryTopicIsARowAndTheFusionRowMatchesAnIndependentComputation) {
  sf::BagEvaluationOptions options;
  options.bag = fusedBag();
  options.evaluation.fixed_latency = 0.0;
  const sf::BagEvaluation evaluation = sf::evaluateBag(options);
  const sf::eval::EvaluationResult& result = evaluation.result;
  std::vector<std::string> names;
  for (const auto& r : result.rows) names.push_back(r.name);
  EXPECT_EQ(names, (std::vector<std::string>{"xtion1", "xtion2", "xtion3", "best_sensor",
                                             "kalman0", "fusion"}));
  EXPECT_EQ(evaluation.no_transform, 0);
  EXPECT_GT(evaluation.truth_messages, 900);  // 8 s at 120 Hz
  EXPECT_GT(result.frames, 230);              // 8 s at 30 Hz

  // The MPJPE of /fusion/skeletons by the tests' own interpolation of the truth.
  rosbag::Bag bag(options.bag, rosbag::bagmode::Read);
  std::vector<sf::SkeletonArray::ConstPtr> fused;
  std::deque<sf::SkeletonArray::ConstPtr> truth;
  for (const rosbag::MessageInstance& message : rosbag::View(bag)) {
    auto array = message.instantiate<sf::SkeletonArray>();
    if (!array) continue;
    if (message.getTopic() == "/fusion/skeletons") fused.push_back(array);
    if (message.getTopic() == "/mocap/skeletons") truth.push_back(array);
  }
  const sf::test::TruthError independent = sf::test::errorAgainstTruth(fused, truth);
  EXPECT_NEAR(row(result, "fusion").summary.overall.mpjpe, independent.mean, 1e-4);

  // The oracle is at least as good as each sensor at every threshold.
  for (const char* sensor : {"xtion1", "xtion2", "xtion3"}) {
    for (size_t t = 0; t < 4; ++t) {
      EXPECT_GE(row(result, "best_sensor").summary.overall.within[t] + 1e-12,
                row(result, sensor).summary.overall.within[t])
          << sensor << " threshold " << t;
    }
  }
}

TEST(BagEvaluation, TheSimulatorsClocksShowNoLatency) {
  sf::BagEvaluationOptions options;
  options.bag = fusedBag();
  options.evaluation.latency_search.min_latency = -0.2;
  options.evaluation.latency_search.max_latency = 0.2;
  const sf::BagEvaluation evaluation = sf::evaluateBag(options);
  EXPECT_TRUE(evaluation.result.latency_estimated);
  EXPECT_NEAR(evaluation.result.latency, 0.0, 0.01);
}

TEST(BagEvaluation, AMissingTruthTopicIsNamed) {
  sf::BagEvaluationOptions options;
  options.bag = fusedBag();
  options.truth_topic = "/optitrack/skeletons";
  try {
    sf::evaluateBag(options);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("/optitrack/skeletons"), std::string::npos) << message;
    // The topics it could have meant, with their types.
    for (const char* part : {"the bag's topics: ", "/mocap/skeletons (skeleton_fusion/SkeletonArray, ",
                             "/fusion/skeletons (skeleton_fusion/SkeletonArray, ",
                             "/xtion2/skeletons (", "/tf_static (tf2_msgs/TFMessage, 1 message)"}) {
      EXPECT_TRUE(contains(message, part)) << part << " in " << message;
    }
  }
}

TEST(BagEvaluation, ABagWithOnlyTheTruthHasNothingToEvaluateAndItsTopicsAreNamed) {
  sf::BagEvaluationOptions options;
  options.bag = handWrittenBag("bag_evaluation_truth_only.bag", {{"/mocap/skeletons", {1.0, 1.1, 1.2}}});
  const std::string message = evaluationError(options);
  for (const char* part : {"nothing to evaluate", "no <sensor>/skeletons or /fusion/.../skeletons topic",
                           "the bag's topics: /mocap/skeletons (skeleton_fusion/SkeletonArray, 3 messages)"}) {
    EXPECT_TRUE(contains(message, part)) << part << " in " << message;
  }
}

TEST(BagEvaluation, EstimatesOutsideTheTruthsTimeHaveNothingToEvaluate) {
  // Truth for 0.2 s at t = 1 s, the fusion's estimates 50 s later: nothing can be scored
  // (before, this printed a table of empty rows and exited 0).
  sf::BagEvaluationOptions options;
  options.bag = handWrittenBag("bag_evaluation_apart.bag", {{"/mocap/skeletons", {1.0, 1.1, 1.2}},
                                                            {"/fusion/skeletons", {51.0, 51.1}}});
  options.evaluation.fixed_latency = 0.0;
  const std::string message = evaluationError(options);
  for (const char* part : {"nothing to evaluate", "none of the 2 estimates lies within the ground truth",
                           "3 messages on /mocap/skeletons, 3 with a person",
                           "/fusion/skeletons (skeleton_fusion/SkeletonArray, 2 messages)"}) {
    EXPECT_TRUE(contains(message, part)) << part << " in " << message;
  }
  // The same estimates within the truth's time: evaluated, and exact (the same T-pose). (The
  // truth comes every 0.05 s: 0.1 s is its longest gap interpolated over.)
  options.bag = handWrittenBag("bag_evaluation_together.bag",
                               {{"/mocap/skeletons", {1.0, 1.05, 1.1, 1.15, 1.2}},
                                                               {"/fusion/skeletons", {1.05, 1.15}}});
  const sf::BagEvaluation evaluation = sf::evaluateBag(options);
  EXPECT_EQ(row(evaluation.result, "fusion").summary.frames, 2);
  EXPECT_NEAR(row(evaluation.result, "fusion").summary.overall.mpjpe, 0.0, 1e-9);
}

// Accuracy regression: 8 s of walk_circle on the 3-Xtion rig (seed 1), the default method
// against the oracle and the Kalman baseline. Measured when set (2026-12-13): full_mirror
// 66.7/91.8/96.3/97.8 % within 50/100/150/200 mm, MPJPE 50.8 mm; since the pipeline and its
// departures (2026-12-24): 87.0/97.6/98.9/99.1 %, 28.6 mm; bounds a little below. The
// run is deterministic (seeded simulator, bag time as the clock): a change here is the method's.
TEST(BagEvaluation, AccuracyOfTheDefaultMethodDoesNotRegress) {
  sf::BagEvaluationOptions options;
  options.bag = fusedBag();
  options.evaluation.fixed_latency = 0.0;
  const sf::eval::EvaluationResult result = sf::evaluateBag(options).result;
  const sf::eval::AccuracyFigures& fused = row(result, "fusion").summary.overall;
  const sf::eval::AccuracyFigures& oracle = row(result, "best_sensor").summary.overall;
  const sf::eval::AccuracyFigures& kalman0 = row(result, "kalman0").summary.overall;
  std::printf("fusion within 50/100/150/200 mm: %.1f %.1f %.1f %.1f %%, MPJPE %.1f mm\n",
              100 * fused.within[0], 100 * fused.within[1], 100 * fused.within[2],
              100 * fused.within[3], 1e3 * fused.mpjpe);
  const double minimum[4] = {0.83, 0.95, 0.97, 0.97};
  for (size_t t = 0; t < 4; ++t) {
    EXPECT_GE(fused.within[t], minimum[t]) << "threshold " << t;
    EXPECT_GT(fused.within[t], kalman0.within[t]) << "threshold " << t;
  }
  EXPECT_GT(fused.within[3], oracle.within[3]);
  EXPECT_LT(fused.mpjpe, oracle.mpjpe);
  EXPECT_LT(fused.mpjpe, 0.033);
}

namespace {

// Two people standing still, person 1 a T-pose at the origin, person 2 the same 3 m along x,
// truth (user_id 1 and 2) at 120 Hz for 2 s. At t = 0.1, ..., 1.0 s the fusion has track 1 on
// person 1 (20 mm off) and person 2 on track 2 (40 mm off) for the first four frames, then on
// a new track 3: one identity switch. xtion1 sees both (users 4 and 6, 10 mm off) in its own
// frame, 1 m along x from the world (the bag's /tf_static).
std::string twoPeopleBag() {
  const std::string path = testing::TempDir() + "bag_evaluation_two_people.bag";
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  const auto person = [](int id, double dy, double dx = 0.0) {
    return sf::eval::test::shifted(sf::eval::test::tPose(),
                                   Eigen::Vector3d((id == 1 ? 0.0 : 3.0) + dx, dy, 0.0));
  };
  tf2_msgs::TFMessage tf;
  geometry_msgs::TransformStamped sensor;
  sensor.header.stamp = ros::Time(0.01);
  sensor.header.frame_id = "world";
  sensor.child_frame_id = "xtion1_depth_optical_frame";
  sensor.transform.translation.x = 1.0;
  sensor.transform.rotation.w = 1.0;
  tf.transforms.push_back(sensor);
  bag.write("/tf_static", ros::Time(0.01), tf);
  for (int i = 1; i <= 240; ++i) {
    sf::SkeletonArray truth;
    truth.header.stamp = ros::Time(i / 120.0);
    truth.header.frame_id = "world";
    truth.skeletons = {sf::toMsg(person(1, 0.0), 1), sf::toMsg(person(2, 0.0), 2)};
    bag.write("/mocap/skeletons", truth.header.stamp, truth);
  }
  for (int f = 1; f <= 10; ++f) {
    sf::SkeletonArray fused;
    fused.header.stamp = ros::Time(f / 10.0);
    fused.header.frame_id = "world";
    fused.skeletons = {sf::toMsg(person(1, 0.02), 1), sf::toMsg(person(2, 0.04), f <= 4 ? 2 : 3)};
    bag.write("/fusion/skeletons", fused.header.stamp, fused);
    sf::SkeletonArray seen;
    seen.header.stamp = fused.header.stamp;
    seen.header.frame_id = "xtion1_depth_optical_frame";
    seen.skeletons = {sf::toMsg(person(2, 0.01, -1.0), 6), sf::toMsg(person(1, 0.01, -1.0), 4)};
    bag.write("/xtion1/skeletons", seen.header.stamp, seen);
  }
  return path;
}

const sf::eval::PersonReport& personOf(const sf::eval::ReportRow& row, int id) {
  for (const auto& person : row.people) {
    if (person.person == id) return person;
  }
  throw std::runtime_error("no person " + std::to_string(id) + " in " + row.name);
}

}  // namespace

TEST(BagEvaluation, TwoPeopleAreMatchedPerFrameAndTheIdentitySwitchIsCounted) {
  sf::BagEvaluationOptions options;
  options.bag = twoPeopleBag();
  options.evaluation.fixed_latency = 0.0;
  const sf::BagEvaluation evaluation = sf::evaluateBag(options);
  EXPECT_EQ(evaluation.no_transform, 0);
  const sf::eval::EvaluationResult& result = evaluation.result;
  const sf::eval::ReportRow& fused = row(result, "fusion");
  ASSERT_EQ(fused.people.size(), 2u);
  EXPECT_NEAR(personOf(fused, 1).summary.overall.mpjpe, 0.02, 1e-9);
  EXPECT_NEAR(personOf(fused, 2).summary.overall.mpjpe, 0.04, 1e-9);
  EXPECT_NEAR(fused.summary.overall.mpjpe, 0.03, 1e-9);
  ASSERT_TRUE(fused.tracking.has_value());
  EXPECT_EQ(fused.tracking->truth_count, 20);
  EXPECT_EQ(fused.tracking->id_switches, 1);
  EXPECT_EQ(personOf(fused, 2).tracking->id_switches, 1);
  EXPECT_DOUBLE_EQ(fused.tracking->mota, 0.95);  // 1 - 1 / 20
  // IDTP: person 1 with track 1 (10 frames), person 2 with track 3 (6 of its 10).
  EXPECT_DOUBLE_EQ(fused.tracking->idf1, 32.0 / 40.0);
  EXPECT_EQ(personOf(fused, 2).tracking->identity, 3);
  // The sensor's users, moved to the world through /tf_static, each matched to its person.
  const sf::eval::ReportRow& sensor = row(result, "xtion1");
  EXPECT_NEAR(personOf(sensor, 1).summary.overall.mpjpe, 0.01, 1e-9);
  EXPECT_NEAR(personOf(sensor, 2).summary.overall.mpjpe, 0.01, 1e-9);
  EXPECT_EQ(sensor.tracking->id_switches, 0);
  EXPECT_DOUBLE_EQ(sensor.tracking->mota, 1.0);
  EXPECT_NEAR(personOf(row(result, "best_sensor"), 2).summary.overall.mpjpe, 0.01, 1e-9);
  EXPECT_NEAR(personOf(fused, 2).common->reference_mpjpe, 0.01, 1e-9);
  // The report shows both people and the switch.
  const std::string table = sf::eval::reportTable(result.rows);
  EXPECT_TRUE(contains(table, "fusion (person 2)")) << table;
  const std::string tracking = sf::eval::trackingTable(result.rows);
  EXPECT_TRUE(contains(tracking, "fusion (person 2)")) << tracking;
  const std::string json = sf::eval::reportJson(result.rows, result.latency, result.frames);
  EXPECT_TRUE(contains(json, "\"id_switches\": 1, \"fragmentations\": 0, \"tracks\": 3")) << json;
  EXPECT_TRUE(contains(json, "\"people\": [{\"person\": 1, ")) << json;
}

namespace {

// The fused bag rewritten: the truth moved by `mocap_from_world` into a frame "mocap" that TF
// does not know (an uncalibrated MoCap system), its left and right exchanged when `mirror`;
// without the truth when `drop_truth` (a recording without MoCap). Everything else as it is.
std::string rewrittenBag(const std::string& name, const Eigen::Isometry3d& mocap_from_world,
                         bool mirror, bool drop_truth = false) {
  const std::string path = testing::TempDir() + name;
  rosbag::Bag input(fusedBag(), rosbag::bagmode::Read);
  rosbag::Bag output(path, rosbag::bagmode::Write);
  for (const rosbag::MessageInstance& message : rosbag::View(input)) {
    if (message.getTopic() != "/mocap/skeletons") {
      output.write(message.getTopic(), message.getTime(), message, message.getConnectionHeader());
      continue;
    }
    if (drop_truth) continue;
    sf::SkeletonArray truth = *message.instantiate<sf::SkeletonArray>();
    truth.header.frame_id = "mocap";
    for (sf::Skeleton& skeleton : truth.skeletons) {
      sf::core::Skeleton moved = sf::core::transformed(sf::fromMsg(skeleton), mocap_from_world);
      if (mirror) moved = sf::core::mirrored(moved);
      skeleton = sf::toMsg(moved, skeleton.user_id);
    }
    output.write(message.getTopic(), message.getTime(), truth);
  }
  return path;
}

// A MoCap frame turned 35 degrees about z and 5 about x, 2.4 m along x and 0.8 m up from the world.
Eigen::Isometry3d mocapFromWorld() {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = (Eigen::AngleAxisd(35.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(5.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()))
                           .toRotationMatrix();
  transform.translation() = Eigen::Vector3d(2.4, -0.3, 0.8);
  return transform;
}

double rotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {  // rad
  return Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
}

void expectSameFigures(const sf::eval::EvaluationResult& aligned,
                       const sf::eval::EvaluationResult& calibrated, double mpjpe_tolerance) {
  ASSERT_EQ(aligned.rows.size(), calibrated.rows.size());
  for (size_t index = 0; index < aligned.rows.size(); ++index) {
    const sf::eval::AccuracyFigures& a = aligned.rows[index].summary.overall;
    const sf::eval::AccuracyFigures& c = calibrated.rows[index].summary.overall;
    const std::string& name = calibrated.rows[index].name;
    EXPECT_EQ(aligned.rows[index].name, name);
    std::printf("%-12s MPJPE %.2f mm calibrated, %.2f mm aligned\n", name.c_str(), 1e3 * c.mpjpe,
                1e3 * a.mpjpe);
    EXPECT_NEAR(a.mpjpe, c.mpjpe, mpjpe_tolerance) << name;
    EXPECT_NEAR(a.within[1], c.within[1], 0.02) << name;
    EXPECT_EQ(a.count, c.count) << name;
    EXPECT_NEAR(a.swaps, c.swaps, 0.1 * c.swaps + 5) << name;
  }
}

}  // namespace

TEST(BagEvaluation, RigidAlignmentOfAnUncalibratedMocapFrameGivesTheCalibratedFigures) {
  sf::BagEvaluationOptions options;
  options.bag = fusedBag();
  options.evaluation.fixed_latency = 0.0;
  const sf::eval::EvaluationResult calibrated = sf::evaluateBag(options).result;

  options.bag = rewrittenBag("bag_evaluation_mocap_frame.bag", mocapFromWorld(), false);
  const sf::BagEvaluation unaligned = sf::evaluateBag(options);
  EXPECT_EQ(unaligned.truth_frame, "mocap");
  // Metres off as it is: beyond the matching gate, every person a miss.
  EXPECT_LT(row(unaligned.result, "fusion").summary.overall.within[3], 0.01);

  options.evaluation.alignment.rigid = true;
  const sf::eval::EvaluationResult aligned = sf::evaluateBag(options).result;
  ASSERT_TRUE(aligned.alignment.has_value());
  const sf::eval::AlignmentReport& report = *aligned.alignment;
  EXPECT_EQ(report.reference_row, "xtion1+xtion2+xtion3");  // every sensor row
  EXPECT_FALSE(report.alignment.mirrored);
  EXPECT_EQ(report.rounds, 1);  // the latency is fixed
  EXPECT_GT(report.frames, 3 * 200);
  const Eigen::Isometry3d world_from_mocap = mocapFromWorld().inverse();
  const Eigen::Isometry3d& fitted = report.alignment.fit.transform;
  std::printf("fitted on the sensors: %.3f deg and %.1f mm from the true transform, residual RMS "
              "%.1f mm, %ld of %ld pairs, %ld of %ld frames relabelled\n",
              rotationError(fitted, world_from_mocap) * 180.0 / M_PI,
              1e3 * (fitted.translation() - world_from_mocap.translation()).norm(),
              1e3 * report.alignment.fit.rms, report.alignment.fit.pairs_used,
              report.alignment.fit.pairs_total, report.alignment.relabelled_frames,
              report.alignment.frames);
  EXPECT_LT(rotationError(fitted, world_from_mocap), 0.5 * M_PI / 180.0);
  EXPECT_LT((fitted.translation() - world_from_mocap.translation()).norm(), 0.02);
  EXPECT_LT(report.alignment.rms_as_is, report.alignment.rms_mirrored);
  expectSameFigures(aligned, calibrated, 0.001);

  // The report says it, in the table's header text and in the JSON.
  const std::string text = sf::eval::alignmentText(report);
  EXPECT_TRUE(contains(text, "fitted on xtion1+xtion2+xtion3")) << text;
  EXPECT_TRUE(contains(text, "labelling as is")) << text;
  const std::string json = sf::eval::reportJson(aligned.rows, aligned.latency, aligned.frames,
                                                aligned.truth, aligned.alignment);
  for (const char* part : {"\"truth\": true, \"alignment\": {\"reference_row\": \"xtion1+xtion2+xtion3\", ",
                           "\"mirrored\": false, \"rotation_xyzw\": [", "\"rpy_deg\": [",
                           "\"translation_m\": [", "\"rms_mm\": ", "\"pairs_used\": "}) {
    EXPECT_TRUE(contains(json, part)) << part;
  }
}

TEST(BagEvaluation, RigidAlignmentFindsAMirroredTruthAndTheLatencyWithIt) {
  sf::BagEvaluationOptions options;
  options.bag = fusedBag();
  options.evaluation.fixed_latency = 0.0;
  const sf::eval::EvaluationResult calibrated = sf::evaluateBag(options).result;

  options.bag = rewrittenBag("bag_evaluation_mocap_mirrored.bag", mocapFromWorld(), true);
  options.evaluation.fixed_latency.reset();
  options.evaluation.latency_search.min_latency = -0.2;
  options.evaluation.latency_search.max_latency = 0.2;
  options.evaluation.alignment.rigid = true;
  const sf::eval::EvaluationResult aligned = sf::evaluateBag(options).result;
  ASSERT_TRUE(aligned.alignment.has_value());
  std::printf("mirrored truth: latency %.2f ms after %d rounds, %.3f deg from the true rotation\n",
              1e3 * aligned.latency, aligned.alignment->rounds,
              rotationError(aligned.alignment->alignment.fit.transform, mocapFromWorld().inverse()) *
                  180.0 / M_PI);
  EXPECT_TRUE(aligned.alignment->alignment.mirrored);
  EXPECT_TRUE(aligned.latency_estimated);
  EXPECT_NEAR(aligned.latency, 0.0, 0.01);
  EXPECT_LE(aligned.alignment->rounds, 5);  // fit at 0, search; refit until the latency settles
  EXPECT_LT(rotationError(aligned.alignment->alignment.fit.transform, mocapFromWorld().inverse()),
            0.5 * M_PI / 180.0);
  expectSameFigures(aligned, calibrated, 0.003);
}

TEST(BagEvaluation, RigidAlignmentRefusesWhatItCannotFit) {
  sf::BagEvaluationOptions options;
  options.bag = rewrittenBag("bag_evaluation_mocap_frame_2.bag", mocapFromWorld(), false);
  options.evaluation.fixed_latency = 0.0;
  options.evaluation.alignment.rigid = true;
  options.evaluation.alignment.reference_row = "xtion9";
  const std::string unknown = evaluationError(options);
  EXPECT_TRUE(contains(unknown, "no row xtion9 to fit on (the rows: xtion1, xtion2, xtion3, "
                                "kalman0, fusion)")) << unknown;
  options.evaluation.alignment.reference_row.clear();
  options.bag = twoPeopleBag();
  const std::string people = evaluationError(options);
  EXPECT_TRUE(contains(people, "rigid alignment needs one person in the truth; it has 2 (ids 1, 2)"))
      << people;
}

TEST(BagEvaluation, WithoutTruthEveryRowHasItsTruthFreeFigures) {
  sf::BagEvaluationOptions options;
  options.bag = fusedBag();
  options.evaluation.fixed_latency = 0.0;
  const sf::eval::EvaluationResult with_truth = sf::evaluateBag(options).result;
  EXPECT_TRUE(with_truth.truth);

  options.bag = rewrittenBag("bag_evaluation_no_truth.bag", Eigen::Isometry3d::Identity(), false, true);
  const sf::BagEvaluation evaluation = sf::evaluateBag(options);
  const sf::eval::EvaluationResult& result = evaluation.result;
  EXPECT_FALSE(result.truth);
  EXPECT_FALSE(evaluation.truth_topic_found);
  std::vector<std::string> names;
  for (const auto& r : result.rows) names.push_back(r.name);
  EXPECT_EQ(names, (std::vector<std::string>{"xtion1", "xtion2", "xtion3", "kalman0", "fusion"}));
  EXPECT_GT(result.frames, 230);
  for (const auto& r : result.rows) {
    ASSERT_TRUE(r.truth_free.has_value()) << r.name;
    const sf::eval::TruthFreeFigures& figures = *r.truth_free;
    const bool sensor = r.name.rfind("xtion", 0) == 0;
    EXPECT_EQ(figures.to_sensors.size(), sensor ? 0u : 3u) << r.name;
    std::printf("%-8s jitter %.2f m/s2, bone std %.1f mm", r.name.c_str(),
                figures.steadiness.jitter, 1e3 * figures.steadiness.mean_bone_std);
    for (const auto& distance : figures.to_sensors) {
      std::printf(", to %s %.1f mm", distance.sensor.c_str(), 1e3 * distance.median);
      // The sensors' own error (about 50-110 mm against the truth) bounds it.
      EXPECT_GT(distance.median, 0.01) << r.name << " " << distance.sensor;
      EXPECT_LT(distance.median, 0.2) << r.name << " " << distance.sensor;
      EXPECT_GT(distance.count, 200) << r.name << " " << distance.sensor;
    }
    std::printf("\n");
    // The same stream with or without the truth: the same figures.
    const sf::eval::TruthFreeFigures& same = *row(with_truth, r.name).truth_free;
    EXPECT_DOUBLE_EQ(figures.steadiness.jitter, same.steadiness.jitter) << r.name;
    EXPECT_DOUBLE_EQ(figures.steadiness.mean_bone_std, same.steadiness.mean_bone_std) << r.name;
  }
  // The fusion is steadier than every sensor it fuses.
  for (const char* sensor : {"xtion1", "xtion2", "xtion3"}) {
    EXPECT_LT(row(result, "fusion").truth_free->steadiness.jitter,
              row(result, sensor).truth_free->steadiness.jitter) << sensor;
  }
  const std::string json = sf::eval::reportJson(result.rows, std::nan(""), result.frames,
                                                result.truth, result.alignment);
  EXPECT_TRUE(contains(json, "{\"rows\": [{\"name\": \"xtion1\", \"truth_free\": {\"frames\": "));
  EXPECT_TRUE(contains(json, "\"to_sensors\": {\"xtion1\": {\"median_mm\": "));
  EXPECT_TRUE(contains(json, "\"latency_s\": null, \"frames\": "));
  EXPECT_TRUE(contains(json, "\"truth\": false, \"alignment\": null}"));
  const std::string table = sf::eval::truthFreeTable(result.rows, true);
  EXPECT_TRUE(contains(table, "to_xtion3_mm")) << table;
  EXPECT_TRUE(contains(table, "bone-length std per bone (mm)")) << table;
  EXPECT_TRUE(contains(table, "left_elbow-left_hand")) << table;

  options.evaluation.alignment.rigid = true;
  const std::string message = evaluationError(options);
  EXPECT_TRUE(contains(message, "--align rigid needs the ground truth")) << message;
}
