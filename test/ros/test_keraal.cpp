// Real data: the three KERAAL recordings of ../shared/data/real/keraal (one Kinect v2 under
// Microsoft's body tracker, and an optical MoCap system of rigid targets strapped on the body
// segments, no timestamps, no calibration between the two), end to end as a user would run
// them: import_skeletons (Kinect and MoCap into one bag), fuse_bag (the one mask-less Kinect:
// Kalman filter, hypotheses and dynamic model, no observation term), evaluate --align rigid
// (the MoCap frame fitted to the world, latency searched). Skipped when the data is absent.
//
// The floor of these figures is the targets' placement, not the tracker: the hand and foot
// targets sit on the back of the hand and the instep, the chest target on the sternum, a few
// centimetres from the joint centres the Kinect estimates (config/import_format_vicon_keraal.yaml).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "skeleton_fusion/config/fusion_params_file.h"
#include "skeleton_fusion/ros/bag_evaluation.h"
#include "skeleton_fusion/ros/bag_fusion.h"
#include "skeleton_fusion/ros/import_bag.h"
#include "package_data.h"
#include "temp_dir.h"

namespace sf = skeleton_fusion;

namespace {

using sf::test::keraalDirectory;

std::string configFile(const std::string& name) { return sf::test::packageConfigFile(name); }

struct RowFigures {
  double mpjpe_mm = 0.0;
  double jitter = 0.0;       // m/s^2
  double bone_std_mm = 0.0;
  double missed = 0.0;       // fraction of the truth's joints
};

struct ExerciseFigures {
  std::map<std::string, RowFigures> rows;  // kinect, kalman0, fusion
  double alignment_rms_mm = 0.0;
  bool mirrored = false;
  double latency_ms = 0.0;
};

// One exercise (CTK, ELK, RTK) imported, fused and evaluated.
ExerciseFigures runExercise(const std::filesystem::path& data, const std::string& exercise,
                            const sf::test::TempDir& dir) {
  const sf::import::ImportFormat kinect = sf::import::loadImportFormat(configFile("import_format_kinect_v2_keraal.yaml"));
  const sf::import::ImportFormat vicon = sf::import::loadImportFormat(configFile("import_format_vicon_keraal.yaml"));
  sf::import::RecordingTiming timing;
  timing.duration = 6.5;  // both files span one interval of about 6.5 s (the README there)
  const std::string stem = "G3-%s-" + exercise + "-P1T1-Unknown-C-0.txt";
  auto file = [&](const char* system) {
    char name[128];
    std::snprintf(name, sizeof(name), stem.c_str(), system);
    return (data / name).string();
  };
  const sf::import::Recording camera = sf::import::readRecording(kinect, file("Kinect"), timing);
  const sf::import::Recording mocap = sf::import::readRecording(vicon, file("Vicon"), timing);
  EXPECT_TRUE(camera.bad_rows.empty()) << exercise;
  EXPECT_TRUE(mocap.bad_rows.empty()) << exercise;

  sf::ImportBagOptions import;
  import.output = dir.path(exercise + ".bag");
  import.sensor = "kinect";
  sf::writeImportBag(camera, kinect.output, import);
  import.append = true;
  sf::writeImportBag(mocap, vicon.output, import);

  sf::BagFusionOptions fusion;
  fusion.input = import.output;
  fusion.output = dir.path(exercise + "_fused.bag");
  fusion.params = sf::loadFusionParamsFile(configFile("fusion.yaml"));
  fusion.extra_methods = {"kalman0"};
  const sf::BagFusionSummary fused = sf::fuseBag(fusion);
  EXPECT_EQ(fused.sensors_without_masks, (std::vector<std::string>{"kinect"}));
  EXPECT_EQ(fused.tracking.started, 1) << exercise;

  sf::BagEvaluationOptions evaluation;
  evaluation.bag = fusion.output;
  evaluation.evaluation.alignment.rigid = true;  // no calibration between Kinect and MoCap
  const sf::eval::EvaluationResult result = sf::evaluateBag(evaluation).result;
  ExerciseFigures figures;
  EXPECT_TRUE(result.truth);
  if (result.alignment) {
    figures.alignment_rms_mm = 1e3 * result.alignment->alignment.fit.rms;
    figures.mirrored = result.alignment->alignment.mirrored;
  }
  figures.latency_ms = 1e3 * result.latency;
  for (const sf::eval::ReportRow& row : result.rows) {
    const sf::eval::AccuracyFigures& overall = row.summary.overall;
    RowFigures& out = figures.rows[row.name];
    out.mpjpe_mm = 1e3 * overall.mpjpe;
    out.jitter = overall.jitter;
    out.bone_std_mm = 1e3 * overall.bone_std;
    out.missed = overall.count > 0 ? static_cast<double>(overall.misses) / overall.count : 1.0;
  }
  return figures;
}

}  // namespace

TEST(Keraal, TheFusedMasklessKinectIsSteadierAndNoWorseThanTheRawKinect) {
  const std::filesystem::path data = keraalDirectory();
  if (!std::filesystem::is_directory(data)) GTEST_SKIP() << "no KERAAL sample at " << data;
  sf::test::TempDir dir;
  std::printf("%-4s %-8s %9s %9s %9s %8s   alignment\n", "ex.", "row", "MPJPE mm", "jitter", "bone std", "missed");
  for (const std::string exercise : {"CTK", "ELK", "RTK"}) {
    const ExerciseFigures figures = runExercise(data, exercise, dir);
    ASSERT_EQ(figures.rows.count("kinect") + figures.rows.count("fusion") + figures.rows.count("kalman0"), 3u);
    for (const char* name : {"kinect", "kalman0", "fusion"}) {
      const RowFigures& row = figures.rows.at(name);
      std::printf("%-4s %-8s %9.1f %9.2f %9.1f %7.1f%%   RMS %.1f mm, %s, latency %.1f ms\n",
                  exercise.c_str(), name, row.mpjpe_mm, row.jitter, row.bone_std_mm,
                  100.0 * row.missed, figures.alignment_rms_mm,
                  figures.mirrored ? "mirrored" : "as is", figures.latency_ms);
    }
    const RowFigures& raw = figures.rows.at("kinect");
    const RowFigures& fusion = figures.rows.at("fusion");
    // Measured (this test's printout): raw Kinect 88.9 / 118.3 / 116.5 mm (CTK / ELK / RTK)
    // against the targets, jitter 9.1 / 14.0 / 10.1 m/s^2; the fusion 88.9 / 119.4 / 116.9 mm,
    // jitter 5.5 / 9.1 / 6.6 m/s^2 (kalman0 alone: 89.1 / 162.0 / 119.4 mm).
    EXPECT_GT(raw.mpjpe_mm, 60.0) << exercise;   // the targets' placement: a floor of centimetres
    EXPECT_LT(raw.mpjpe_mm, 140.0) << exercise;  // beyond: the import or the alignment is wrong
    EXPECT_LT(figures.alignment_rms_mm, 140.0) << exercise;
    EXPECT_FALSE(figures.mirrored) << exercise;  // the Kinect's left is the person's
    EXPECT_LT(fusion.jitter, raw.jitter) << exercise;
    EXPECT_LE(fusion.mpjpe_mm, raw.mpjpe_mm + 5.0) << exercise;
    EXPECT_LT(fusion.missed, 0.02) << exercise;  // the first frame, before the track starts
  }
}
