#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "skeleton_fusion/eval/rigid_alignment.h"
#include "test_skeletons.h"

namespace eval = skeleton_fusion::eval;
namespace core = skeleton_fusion::core;

namespace {

// The transform the tests recover: roll 10, pitch -20, yaw 120 degrees, then (2.2, -1.0, 0.5) m.
Eigen::Isometry3d knownTransform() {
  const double degree = M_PI / 180.0;
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = (Eigen::AngleAxisd(120 * degree, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(-20 * degree, Eigen::Vector3d::UnitY()) *
                        Eigen::AngleAxisd(10 * degree, Eigen::Vector3d::UnitX()))
                           .toRotationMatrix();
  transform.translation() = Eigen::Vector3d(2.2, -1.0, 0.5);
  return transform;
}

double rotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {  // rad
  return Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
}

// `count` points uniform in a 1 m cube about the origin, and their images under `transform`
// with Gaussian noise of `sigma` per axis (seeded).
void noisyPairs(int count, double sigma, const Eigen::Isometry3d& transform, unsigned seed,
                std::vector<Eigen::Vector3d>* source, std::vector<Eigen::Vector3d>* target) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-0.5, 0.5);
  std::normal_distribution<double> noise(0.0, sigma);
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d point(uniform(random), uniform(random), uniform(random));
    source->push_back(point);
    target->push_back(transform * point +
                      Eigen::Vector3d(noise(random), noise(random), noise(random)));
  }
}

// A person walking a circle and turning, with the left hand reaching forward and the knees
// bent forward (so that exchanging left and right is no rotation of the body), as seen by the
// truth; the estimate is the same moved by `transform` with 1 cm noise per axis, mirrored
// (its labels exchanged) when `mirror`.
std::vector<eval::SkeletonPair> walkingPairs(const Eigen::Isometry3d& transform, bool mirror,
                                             unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  core::Skeleton pose = eval::test::tPose();
  pose.positions[core::kLeftHand].y() = 0.25;
  pose.positions[core::kLeftElbow].y() = 0.1;
  pose.positions[core::kLeftKnee].y() = 0.1;
  pose.positions[core::kRightKnee].y() = 0.1;
  std::vector<eval::SkeletonPair> pairs;
  for (int frame = 0; frame < 100; ++frame) {
    const double heading = 0.06 * frame;
    Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
    body.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    body.translation() = Eigen::Vector3d(1.5 * std::cos(heading), 1.5 * std::sin(heading), 0.0);
    eval::SkeletonPair pair;
    pair.truth = core::transformed(pose, body);
    pair.estimate = core::transformed(mirror ? core::mirrored(pair.truth) : pair.truth, transform);
    for (Eigen::Vector3d& position : pair.estimate.positions) {
      position += Eigen::Vector3d(noise(random), noise(random), noise(random));
    }
    pairs.push_back(pair);
  }
  return pairs;
}

std::string thrownBy(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(nothing thrown)";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(RigidAlignment, RecoversAKnownTransformFromNoisyPairsWithinTheExpectedError) {
  // 1000 points in a 1 m cube (std 0.289 m per axis), 10 mm noise per axis. Least squares:
  // the rotation error about each axis has std about sigma / (sqrt(n) * r), r = 0.408 m the RMS
  // distance of the points from an axis: 0.01 / (31.6 * 0.408) = 0.78 mrad; the angle of the
  // error (three such axes) about 1.3 mrad; 4 mrad is three times that. The translation error
  // at the centroid (here the origin within 1 cm) has std sigma / sqrt(n) = 0.32 mm per axis,
  // 0.55 mm in norm: 2 mm is well beyond. The residual RMS is sigma * sqrt(3 - 6 / n) = 17.3 mm.
  const Eigen::Isometry3d truth = knownTransform();
  std::vector<Eigen::Vector3d> source, target;
  noisyPairs(1000, 0.01, truth, 7, &source, &target);
  const eval::RigidFit fit = eval::fitRigidTransform(source, target);
  EXPECT_LT(rotationError(fit.transform, truth), 0.004);
  EXPECT_LT((fit.transform.translation() - truth.translation()).norm(), 0.002);
  EXPECT_NEAR(fit.rms, 0.01 * std::sqrt(3.0), 0.001);
  EXPECT_NEAR(fit.transform.rotation().determinant(), 1.0, 1e-12);
  // 3 times the median of a 3-D Gaussian's norm (1.54 sigma) is 4.6 sigma: almost no pair of
  // pure noise is an outlier (the chi-3 tail beyond 4.6 is 1e-4).
  EXPECT_GE(fit.pairs_used, 995);
  EXPECT_EQ(fit.pairs_total, 1000);
}

TEST(RigidAlignment, ExactPairsAreFittedExactlyAndTheRollPitchYawIsRecovered) {
  const Eigen::Isometry3d truth = knownTransform();
  std::vector<Eigen::Vector3d> source, target;
  noisyPairs(50, 0.0, truth, 3, &source, &target);
  const eval::RigidFit fit = eval::fitRigidTransform(source, target);
  EXPECT_LT(rotationError(fit.transform, truth), 1e-9);
  EXPECT_LT((fit.transform.translation() - truth.translation()).norm(), 1e-9);
  EXPECT_LT(fit.rms, 1e-9);
  EXPECT_EQ(fit.pairs_used, 50);  // none beyond the 1 cm floor
  EXPECT_EQ(fit.iterations, 1);
  const Eigen::Vector3d rpy = eval::rollPitchYaw(fit.transform.rotation()) * 180.0 / M_PI;
  EXPECT_NEAR(rpy.x(), 10.0, 1e-7);
  EXPECT_NEAR(rpy.y(), -20.0, 1e-7);
  EXPECT_NEAR(rpy.z(), 120.0, 1e-7);
}

TEST(RigidAlignment, OutliersAreRejected) {
  // 10 % of the targets thrown 0.5 m away: all beyond 3 x the median (about 15 mm) are left
  // out, and the fit is as good as on the clean pairs; one plain least-squares fit is not.
  const Eigen::Isometry3d truth = knownTransform();
  std::vector<Eigen::Vector3d> source, target;
  noisyPairs(1000, 0.01, truth, 11, &source, &target);
  std::mt19937 random(5);
  std::normal_distribution<double> direction(0.0, 1.0);
  for (size_t i = 0; i < target.size(); i += 10) {
    const Eigen::Vector3d away(direction(random), direction(random), direction(random));
    target[i] += 0.5 * away.normalized();
  }
  const eval::RigidFit fit = eval::fitRigidTransform(source, target);
  EXPECT_LE(fit.pairs_used, 900);  // the 100 outliers are out...
  EXPECT_GE(fit.pairs_used, 895);  // ...and hardly any inlier
  EXPECT_LT(rotationError(fit.transform, truth), 0.004);
  EXPECT_LT((fit.transform.translation() - truth.translation()).norm(), 0.002);
  EXPECT_NEAR(fit.rms, 0.01 * std::sqrt(3.0), 0.0015);
  EXPECT_GT(fit.iterations, 1);

  eval::RigidFitOptions once;
  once.max_iterations = 1;
  const eval::RigidFit plain = eval::fitRigidTransform(source, target, once);
  EXPECT_EQ(plain.pairs_used, 1000);
  EXPECT_GT(plain.rms, 0.15);  // sqrt(0.1 * 0.5^2) = 0.158 m from the outliers alone
}

TEST(RigidAlignment, TheMirroredLabellingIsDetectedAndBothAreRecovered) {
  const Eigen::Isometry3d truth = knownTransform();
  for (const bool mirror : {false, true}) {
    const eval::SkeletonAlignment alignment = eval::alignSkeletons(walkingPairs(truth, mirror, 2));
    EXPECT_EQ(alignment.mirrored, mirror);
    EXPECT_LT(rotationError(alignment.fit.transform, truth), 0.005) << mirror;
    EXPECT_LT((alignment.fit.transform.translation() - truth.translation()).norm(), 0.005);
    // The right labelling fits to the noise (17 mm), the wrong one is decimetres off.
    const double right = mirror ? alignment.rms_mirrored : alignment.rms_as_is;
    const double wrong = mirror ? alignment.rms_as_is : alignment.rms_mirrored;
    EXPECT_NEAR(right, 0.01 * std::sqrt(3.0), 0.002) << mirror;
    EXPECT_GT(wrong, 0.05) << mirror;
    EXPECT_EQ(alignment.fit.pairs_total, 100 * core::kJointCount);
  }
  // The aligned truth is the estimate but for the noise.
  const std::vector<eval::SkeletonPair> pairs = walkingPairs(truth, true, 2);
  const eval::SkeletonAlignment alignment = eval::alignSkeletons(pairs);
  EXPECT_LT(core::meanJointDistance(eval::alignedTruth(pairs[0].truth, alignment), pairs[0].estimate),
            0.05);
}

TEST(RigidAlignment, OnlyJointsValidInBothArePaired) {
  std::vector<eval::SkeletonPair> pairs = walkingPairs(knownTransform(), false, 4);
  for (eval::SkeletonPair& pair : pairs) {
    // A truth joint of confidence 0 and an estimate joint that is NaN: far off, never used.
    pair.truth.confidences[core::kHead] = 0.0;
    pair.truth.positions[core::kHead] += Eigen::Vector3d(5.0, 5.0, 5.0);
    pair.estimate.positions[core::kLeftFoot] = Eigen::Vector3d::Constant(std::nan(""));
  }
  const eval::SkeletonAlignment alignment = eval::alignSkeletons(pairs);
  EXPECT_EQ(alignment.fit.pairs_total, 100 * (core::kJointCount - 2));
  EXPECT_LT(rotationError(alignment.fit.transform, knownTransform()), 0.005);
  EXPECT_FALSE(alignment.mirrored);
}

TEST(RigidAlignment, DegenerateInputIsRefusedSayingWhy) {
  // Points on a line (1 mm of noise across it, below the 20 mm needed).
  std::vector<Eigen::Vector3d> source, target;
  std::mt19937 random(1);
  std::normal_distribution<double> noise(0.0, 0.001);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d point(0.01 * i + noise(random), noise(random), noise(random));
    source.push_back(point);
    target.push_back(knownTransform() * point);
  }
  const std::string collinear = thrownBy([&] { eval::fitRigidTransform(source, target); });
  EXPECT_TRUE(contains(collinear, "100 source points given lie on a line")) << collinear;
  EXPECT_TRUE(contains(collinear, "the rotation about it is undetermined")) << collinear;

  source.resize(5);
  target.resize(5);
  const std::string few = thrownBy([&] { eval::fitRigidTransform(source, target); });
  EXPECT_TRUE(contains(few, "5 point pairs given, at least 10 are needed")) << few;

  target.pop_back();
  const std::string sizes = thrownBy([&] { eval::fitRigidTransform(source, target); });
  EXPECT_TRUE(contains(sizes, "5 source points but 4 target points")) << sizes;

  const std::string none = thrownBy([&] { eval::alignSkeletons({}); });
  EXPECT_TRUE(contains(none, "0 point pairs given")) << none;

  eval::RigidFitOptions bad;
  bad.outlier_factor = 0.5;
  const std::string options = thrownBy([&] { eval::fitRigidTransform(source, source, bad); });
  EXPECT_TRUE(contains(options, "outlier_factor 0.5 must be finite and above 1")) << options;
}

TEST(RigidAlignment, FramesSwappedOneByOneAreRelabelledAndDoNotPullTheFit) {
  // Every fourth frame with the estimate's left and right exchanged, as NiTE does in back
  // views: the labelling as a whole stays as is, the 25 frames are taken exchanged and the fit
  // keeps every pair; without relabelling, their lateral joints (25 frames x 12) are outliers.
  const Eigen::Isometry3d truth = knownTransform();
  std::vector<eval::SkeletonPair> pairs = walkingPairs(truth, false, 6);
  for (size_t f = 0; f < pairs.size(); f += 4) pairs[f].estimate = core::mirrored(pairs[f].estimate);
  const eval::SkeletonAlignment alignment = eval::alignSkeletons(pairs);
  EXPECT_FALSE(alignment.mirrored);
  EXPECT_EQ(alignment.frames, 100);
  EXPECT_EQ(alignment.relabelled_frames, 25);
  EXPECT_LT(rotationError(alignment.fit.transform, truth), 0.005);
  EXPECT_LT((alignment.fit.transform.translation() - truth.translation()).norm(), 0.005);
  EXPECT_NEAR(alignment.fit.rms, 0.01 * std::sqrt(3.0), 0.002);

  eval::RigidFitOptions no_relabelling;
  no_relabelling.relabel_rounds = 0;
  const eval::SkeletonAlignment plain = eval::alignSkeletons(pairs, no_relabelling);
  EXPECT_EQ(plain.relabelled_frames, 0);
  EXPECT_GE(alignment.fit.pairs_used, 1495);
  EXPECT_LE(plain.fit.pairs_used, 1500 - 250);
}
