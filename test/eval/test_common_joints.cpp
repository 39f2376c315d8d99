#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "skeleton_fusion/eval/common_joints.h"
#include "test_skeletons.h"

using namespace skeleton_fusion;
using eval::ScoredFrame;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ScoredFrame frameWith(double stamp, double error) {
  ScoredFrame frame;
  frame.stamp = stamp;
  frame.present = true;
  frame.error.fill(error);
  return frame;
}
}  // namespace

TEST(CommonJoints, CountsOnlyTheJointsBothRowsEstimatedInPairedFrames) {
  // Row frame 0: joint j off by 0.01 (j + 1) m, joint 5 missing; its pair: 0.02 m everywhere
  // but joint 7. Row frame 1: 0.1 m everywhere, its pair 0.05 m. Row frame 2 has no reference
  // frame within the gap.
  ScoredFrame row0 = frameWith(0.0, 0.0), reference0 = frameWith(0.003, 0.02);
  for (int joint = 0; joint < core::kJointCount; ++joint) row0.error[joint] = 0.01 * (joint + 1);
  row0.error[5] = kNaN;
  reference0.error[7] = kNaN;
  const std::vector<ScoredFrame> row = {row0, frameWith(1.0 / 30, 0.1), frameWith(2.0 / 30, 0.3)};
  const std::vector<ScoredFrame> reference = {reference0, frameWith(1.0 / 30 + 0.004, 0.05),
                                              frameWith(5.0, 0.0)};
  const eval::CommonJointsFigures figures = eval::commonJoints(row, reference, "best_sensor", 1.0 / 60);
  EXPECT_EQ(figures.reference, "best_sensor");
  EXPECT_EQ(figures.frames, 2);
  EXPECT_EQ(figures.count, 13 + 15);
  // Row: 0.01 (120 - 6 - 8) + 15 x 0.1 = 2.56 m over 28; reference: 13 x 0.02 + 15 x 0.05.
  EXPECT_NEAR(figures.mpjpe, 2.56 / 28, 1e-12);
  EXPECT_NEAR(figures.reference_mpjpe, 1.01 / 28, 1e-12);

  // The order of the frames does not matter.
  std::vector<ScoredFrame> shuffled_row = row, shuffled_reference = reference;
  std::reverse(shuffled_row.begin(), shuffled_row.end());
  std::swap(shuffled_reference[0], shuffled_reference[2]);
  const eval::CommonJointsFigures again =
      eval::commonJoints(shuffled_row, shuffled_reference, "best_sensor", 1.0 / 60);
  EXPECT_EQ(again.count, figures.count);
  EXPECT_DOUBLE_EQ(again.mpjpe, figures.mpjpe);
}

TEST(CommonJoints, PairsFramesOneToOneAndTheNearer) {
  // Two row frames near one reference frame: the first takes it.
  const eval::CommonJointsFigures one = eval::commonJoints(
      {frameWith(0.0, 0.1), frameWith(0.01, 0.2)}, {frameWith(0.004, 0.05)}, "ref", 1.0 / 60);
  EXPECT_EQ(one.frames, 1);
  EXPECT_NEAR(one.mpjpe, 0.1, 1e-12);
  // Of two reference frames within the gap, the nearer.
  const eval::CommonJointsFigures nearer = eval::commonJoints(
      {frameWith(0.01, 0.1)}, {frameWith(0.0, 0.05), frameWith(0.012, 0.07)}, "ref", 1.0 / 60);
  EXPECT_EQ(nearer.frames, 1);
  EXPECT_NEAR(nearer.reference_mpjpe, 0.07, 1e-12);
  // Nothing in common: NaN, and a bad gap is refused.
  ScoredFrame missing = frameWith(0.0, kNaN);
  missing.present = false;
  EXPECT_TRUE(std::isnan(eval::commonJoints({missing}, {frameWith(0.0, 0.1)}, "ref", 0.01).mpjpe));
  EXPECT_THROW(eval::commonJoints({}, {}, "ref", -1.0), std::invalid_argument);
}

TEST(ScoredFrame, ErrorsPerJointAndTheLabelling) {
  const core::Skeleton truth = eval::test::tPose();
  core::Skeleton estimate = eval::test::shifted(truth, {0.0, 0.03, 0.0});
  estimate.confidences[core::kLeftHand] = 0.0;
  const ScoredFrame frame = eval::scoreFrame(1.5, &estimate, truth, 0.05);
  EXPECT_TRUE(frame.present);
  EXPECT_EQ(frame.labelling, eval::Labelling::kCorrect);
  EXPECT_NEAR(frame.error[core::kHead], 0.03, 1e-12);
  EXPECT_TRUE(std::isnan(frame.error[core::kLeftHand]));
  EXPECT_EQ(eval::scoreFrame(0.0, &(estimate = core::mirrored(truth)), truth, 0.05).labelling,
            eval::Labelling::kSwapped);
  // Only the central joints: as near mirrored as not, ambiguous.
  core::Skeleton central = truth;
  for (int joint = core::kLeftShoulder; joint < core::kJointCount; ++joint) central.confidences[joint] = 0.0;
  EXPECT_EQ(eval::labellingOf(central, truth, 0.05), eval::Labelling::kAmbiguous);
  const ScoredFrame none = eval::scoreFrame(2.0, nullptr, truth, 0.05);
  EXPECT_FALSE(none.present);
  EXPECT_EQ(none.labelling, eval::Labelling::kAmbiguous);
  EXPECT_TRUE(std::isnan(none.error[core::kHead]));
}
