#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "skeleton_fusion/eval/labelling_recovery.h"

using namespace skeleton_fusion;
using eval::Labelling;
using eval::ScoredFrame;

namespace {
constexpr double kDt = 1.0 / 30;

// Frames at k / 30 s (plus `shift`): 'C' correct, 'S' swapped, 'A' ambiguous, '-' no estimate.
std::vector<ScoredFrame> frames(const std::string& labels, double shift = 0.0) {
  std::vector<ScoredFrame> result;
  for (size_t k = 0; k < labels.size(); ++k) {
    ScoredFrame frame;
    frame.stamp = k * kDt + shift;
    frame.present = labels[k] != '-';
    frame.labelling = labels[k] == 'C'   ? Labelling::kCorrect
                      : labels[k] == 'S' ? Labelling::kSwapped
                                         : Labelling::kAmbiguous;
    result.push_back(frame);
  }
  return result;
}
}  // namespace

TEST(LabellingRecovery, EpisodesRunFromASwapWithACorrectSensorToTheFirstUnswappedEstimate) {
  // Sensor a is correct from frame 2 on, sensor b swapped throughout.
  const std::vector<std::vector<ScoredFrame>> sensors = {frames("SSCCCCCCCC"), frames("SSSSSSSSSS")};
  // Frames 0-1 swapped without a correct sensor: no episode. Frame 2 opens one, frame 3
  // closes it (1 frame). Frame 5 opens one, the missing frame 6 does not close it, frame 7 is
  // still swapped, the ambiguous frame 8 closes it (3 frames).
  const eval::LabellingRecovery recovery =
      eval::labellingRecovery(frames("SSSCCS-SAC"), sensors, 1.0 / 60);
  EXPECT_EQ(recovery.swapped_frames, 5);
  EXPECT_EQ(recovery.swapped_with_correct_sensor, 3);
  ASSERT_EQ(recovery.durations.size(), 2u);
  EXPECT_NEAR(recovery.durations[0], kDt, 1e-12);
  EXPECT_NEAR(recovery.durations[1], 3 * kDt, 1e-12);
  EXPECT_EQ(recovery.unresolved, 0);
  EXPECT_NEAR(recovery.median(), 2 * kDt, 1e-12);
  EXPECT_NEAR(recovery.max(), 3 * kDt, 1e-12);
}

TEST(LabellingRecovery, AnEpisodeOpenAtTheEndLastsToTheLastFrameAndIsUnresolved) {
  const eval::LabellingRecovery recovery =
      eval::labellingRecovery(frames("CSS-"), {frames("CCCC")}, 1.0 / 60);
  ASSERT_EQ(recovery.durations.size(), 1u);
  EXPECT_NEAR(recovery.durations[0], 2 * kDt, 1e-12);  // from frame 1 to the last, frame 3
  EXPECT_EQ(recovery.unresolved, 1);
  EXPECT_NEAR(recovery.median(), 2 * kDt, 1e-12);
}

TEST(LabellingRecovery, ASensorFrameCountsWithinTheWindowOnly) {
  // The sensor's frames 10 ms after the row's: seen with a 1/60 s window, not with 5 ms.
  EXPECT_EQ(eval::labellingRecovery(frames("SC"), {frames("CC", 0.010)}, 1.0 / 60).durations.size(), 1u);
  const eval::LabellingRecovery none = eval::labellingRecovery(frames("SC"), {frames("CC", 0.010)}, 0.005);
  EXPECT_TRUE(none.durations.empty());
  EXPECT_EQ(none.swapped_frames, 1);
  EXPECT_TRUE(std::isnan(none.median()));
  EXPECT_TRUE(std::isnan(none.max()));
  // A sensor frame without estimate is not a correct sensor, whatever its label.
  std::vector<ScoredFrame> absent = frames("CC");
  for (ScoredFrame& frame : absent) frame.present = false;
  EXPECT_TRUE(eval::labellingRecovery(frames("SC"), {absent}, 1.0 / 60).durations.empty());
  EXPECT_THROW(eval::labellingRecovery({}, {}, -0.1), std::invalid_argument);
}
