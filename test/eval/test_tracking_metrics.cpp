#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "skeleton_fusion/eval/tracking_metrics.h"

using skeleton_fusion::eval::PersonTracking;
using skeleton_fusion::eval::TrackingAccumulator;
using skeleton_fusion::eval::TrackingFigures;

namespace {
constexpr double kFar = 3.0;  // m, beyond the gate

Eigen::MatrixXd matrix(std::initializer_list<std::initializer_list<double>> rows) {
  Eigen::MatrixXd cost(rows.size(), rows.size() ? rows.begin()->size() : 0);
  int r = 0;
  for (const auto& row : rows) {
    int c = 0;
    for (double value : row) cost(r, c++) = value;
    ++r;
  }
  return cost;
}

const PersonTracking& person(const std::vector<PersonTracking>& people, int id) {
  for (const PersonTracking& p : people) {
    if (p.person == id) return p;
  }
  throw std::runtime_error("no person " + std::to_string(id));
}
}  // namespace

// People 1 and 2 over 10 frames; person 2 on track 20 throughout, person 1 on track 10 for
// frames 0-2, then on a new track 30 (frames 3-9): one identity switch, at frame 3.
// MOTA = 1 - (FN 0 + FP 0 + IDSW 1) / GT 20 = 0.95. IDF1: person 1 co-occurs 3 frames with
// track 10 and 7 with 30, person 2 10 with 20; the best one-to-one identities are 1-30 and
// 2-20, IDTP = 17, IDF1 = 2 * 17 / (20 + 20) = 0.85.
TEST(TrackingMetrics, AnIdentitySwitchAtAKnownFrame) {
  TrackingAccumulator tracking;
  for (int frame = 0; frame < 10; ++frame) {
    const int first = frame < 3 ? 10 : 30;
    const std::vector<int> matched =
        tracking.addFrame({1, 2}, {first, 20}, matrix({{0.05, kFar}, {kFar, 0.15}}));
    EXPECT_EQ(matched, (std::vector<int>{0, 1})) << "frame " << frame;
  }
  const TrackingFigures f = tracking.figures();
  EXPECT_EQ(f.frames, 10);
  EXPECT_EQ(f.truth_count, 20);
  EXPECT_EQ(f.estimate_count, 20);
  EXPECT_EQ(f.matches, 20);
  EXPECT_EQ(f.misses, 0);
  EXPECT_EQ(f.false_positives, 0);
  EXPECT_EQ(f.id_switches, 1);
  EXPECT_EQ(f.fragmentations, 0);
  EXPECT_EQ(f.tracks, 3);
  EXPECT_EQ(f.false_tracks, 0);
  EXPECT_DOUBLE_EQ(f.mota, 0.95);
  EXPECT_NEAR(f.motp, 0.10, 1e-12);  // (10 x 0.05 + 10 x 0.15) / 20
  EXPECT_EQ(f.id_true_positives, 17);
  EXPECT_DOUBLE_EQ(f.idf1, 0.85);
  EXPECT_DOUBLE_EQ(f.idp, 0.85);
  EXPECT_DOUBLE_EQ(f.idr, 0.85);
  const std::vector<PersonTracking> people = tracking.people();
  ASSERT_EQ(people.size(), 2u);
  EXPECT_EQ(person(people, 1).id_switches, 1);
  EXPECT_EQ(person(people, 1).identity, 30);
  EXPECT_EQ(person(people, 1).identity_frames, 7);
  EXPECT_EQ(person(people, 2).id_switches, 0);
  EXPECT_EQ(person(people, 2).identity, 20);
  EXPECT_EQ(person(people, 2).matched, 10);
}

// One person, 10 frames: track 10 on frames 0-2 and 5-9, nothing on 3-4 (two misses, one
// fragmentation, no switch: the same track resumes), and a ghost track 99 far from everyone
// on frames 6 and 7 (two false positives, one false track).
// MOTA = 1 - (2 + 2 + 0) / 10 = 0.6; IDTP = 8, IDF1 = 16 / (10 + 10) = 0.8.
TEST(TrackingMetrics, AMissedPersonAFragmentationAndAFalseTrack) {
  TrackingAccumulator tracking;
  for (int frame = 0; frame < 10; ++frame) {
    if (frame == 3 || frame == 4) {
      EXPECT_EQ(tracking.addFrame({1}, {}, Eigen::MatrixXd(1, 0)), std::vector<int>{-1});
    } else if (frame == 6 || frame == 7) {
      EXPECT_EQ(tracking.addFrame({1}, {99, 10}, matrix({{2.0, 0.1}})), std::vector<int>{1});
    } else {
      EXPECT_EQ(tracking.addFrame({1}, {10}, matrix({{0.1}})), std::vector<int>{0});
    }
  }
  const TrackingFigures f = tracking.figures();
  EXPECT_EQ(f.truth_count, 10);
  EXPECT_EQ(f.estimate_count, 10);
  EXPECT_EQ(f.matches, 8);
  EXPECT_EQ(f.misses, 2);
  EXPECT_EQ(f.false_positives, 2);
  EXPECT_EQ(f.id_switches, 0);
  EXPECT_EQ(f.fragmentations, 1);
  EXPECT_EQ(f.tracks, 2);
  EXPECT_EQ(f.false_tracks, 1);
  EXPECT_DOUBLE_EQ(f.mota, 0.6);
  EXPECT_DOUBLE_EQ(f.idf1, 0.8);
  EXPECT_DOUBLE_EQ(f.idp, 0.8);
  EXPECT_DOUBLE_EQ(f.idr, 0.8);
  const PersonTracking one = tracking.people().at(0);
  EXPECT_EQ(one.present, 10);
  EXPECT_EQ(one.missed, 2);
  EXPECT_EQ(one.fragmentations, 1);
}

// A gap after which another track takes the person: a fragmentation and a switch. A person
// absent for a while (not missed) and taken back by its track: neither.
TEST(TrackingMetrics, AbsenceIsNotAFragmentationButASwitchAcrossAGapCounts) {
  TrackingAccumulator tracking;
  tracking.addFrame({1, 2}, {10, 20}, matrix({{0.1, kFar}, {kFar, 0.1}}));
  tracking.addFrame({1, 2}, {20}, matrix({{kFar}, {0.1}}));       // 1 missed (track 10 gone)
  tracking.addFrame({2}, {20}, matrix({{0.1}}));                   // 1 absent
  tracking.addFrame({1, 2}, {11, 20}, matrix({{0.1, kFar}, {kFar, 0.1}}));  // 1 on track 11
  tracking.addFrame({2}, {20}, matrix({{0.1}}));                   // 2 only ...
  tracking.addFrame({2}, {}, Eigen::MatrixXd(1, 0));               // ... missed
  tracking.addFrame({1}, {11}, matrix({{0.1}}));                   // 2 absent: not resumed
  tracking.addFrame({2}, {20}, matrix({{0.1}}));                   // 2 resumed by 20
  const std::vector<PersonTracking> people = tracking.people();
  EXPECT_EQ(person(people, 1).id_switches, 1);     // 10 -> 11 across its miss
  EXPECT_EQ(person(people, 1).fragmentations, 1);  // its miss between two matches
  EXPECT_EQ(person(people, 2).id_switches, 0);
  EXPECT_EQ(person(people, 2).fragmentations, 1);  // missed once, then resumed
  EXPECT_EQ(person(people, 2).present, 7);
  EXPECT_EQ(tracking.figures().fragmentations, 2);
}

// CLEAR MOT keeps the previous frame's correspondences while they stay within the gate: two
// people close together whose cheapest assignment flips in frame 1 keep their tracks.
TEST(TrackingMetrics, CorrespondencesWithinTheGateAreKept) {
  TrackingAccumulator tracking;
  EXPECT_EQ(tracking.addFrame({1, 2}, {10, 20}, matrix({{0.1, 0.4}, {0.4, 0.1}})),
            (std::vector<int>{0, 1}));
  // The least-cost assignment alone would take 1-20 and 2-10 (0.2 against 0.6).
  EXPECT_EQ(tracking.addFrame({1, 2}, {10, 20}, matrix({{0.3, 0.1}, {0.1, 0.3}})),
            (std::vector<int>{0, 1}));
  // Beyond the gate the correspondence breaks: 1 goes to 20, 2 to 10 (two switches).
  EXPECT_EQ(tracking.addFrame({1, 2}, {10, 20}, matrix({{0.6, 0.1}, {0.1, 0.6}})),
            (std::vector<int>{1, 0}));
  const TrackingFigures f = tracking.figures();
  EXPECT_EQ(f.id_switches, 2);
  EXPECT_NEAR(f.motp, (0.1 + 0.1 + 0.3 + 0.3 + 0.1 + 0.1) / 6, 1e-12);
}

TEST(TrackingMetrics, TheGateDecidesAndNoJointInCommonNeverMatches) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TrackingAccumulator tracking(0.5);
  EXPECT_EQ(tracking.addFrame({1}, {10}, matrix({{0.49}})), std::vector<int>{0});
  EXPECT_EQ(tracking.addFrame({1}, {10}, matrix({{0.51}})), std::vector<int>{-1});
  EXPECT_EQ(tracking.addFrame({1}, {10}, matrix({{nan}})), std::vector<int>{-1});
  TrackingAccumulator wide(1.0);
  EXPECT_EQ(wide.addFrame({1}, {10}, matrix({{0.51}})), std::vector<int>{0});
  const TrackingFigures f = tracking.figures();
  EXPECT_EQ(f.matches, 1);
  EXPECT_EQ(f.misses, 2);
  EXPECT_EQ(f.false_positives, 2);
  EXPECT_DOUBLE_EQ(f.mota, 1.0 - 4.0 / 3.0);  // MOTA can be negative
}

TEST(TrackingMetrics, NothingGivenHasNoRatios) {
  const TrackingFigures f = TrackingAccumulator().figures();
  EXPECT_EQ(f.frames, 0);
  EXPECT_TRUE(std::isnan(f.mota));
  EXPECT_TRUE(std::isnan(f.idf1));
  EXPECT_TRUE(std::isnan(f.motp));
}

TEST(TrackingMetrics, BadGateAndSizesAreNamed) {
  for (double gate : {0.0, -1.0, std::numeric_limits<double>::infinity()}) {
    try {
      TrackingAccumulator tracking(gate);
      FAIL() << "no exception for " << gate;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("match gate"), std::string::npos) << error.what();
    }
  }
  TrackingAccumulator tracking;
  try {
    tracking.addFrame({1, 2}, {10}, matrix({{0.1}}));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("1 x 1 for 2 people and 1 skeletons"),
              std::string::npos)
        << error.what();
  }
}
