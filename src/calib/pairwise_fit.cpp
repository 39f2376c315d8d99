#include "skeleton_fusion/calib/pairwise_fit.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "skeleton_fusion/core/person_association.h"
#include "skeleton_fusion/eval/percentile.h"

namespace skeleton_fusion::calib {

std::string PairwiseParams::validationError() const {
  std::ostringstream error;
  if (!(min_confidence >= 0.0 && min_confidence <= 1.0)) {
    error << "min_confidence " << min_confidence << " must be in [0, 1]";
  } else if (!(inlier_distance > 0.0)) {
    error << "inlier_distance " << inlier_distance << " m must be above 0";
  } else if (ransac_iterations < 1 || sample_frames < 2) {
    error << "ransac_iterations " << ransac_iterations << " must be at least 1 and sample_frames "
          << sample_frames << " at least 2";
  } else if (!(max_clock_offset >= 0.0) || !(clock_step > 0.0)) {
    error << "max_clock_offset " << max_clock_offset << " s must not be negative and clock_step "
          << clock_step << " s must be above 0";
  } else if (velocity_half_window < 1 || velocity_half_window > 15) {
    error << "velocity_half_window " << velocity_half_window << " captures must be in 1..15";
  } else if (min_frames < 3) {
    error << "min_frames " << min_frames << " must be at least 3";
  } else if (!(pairing.sync_window > 0.0) || !(pairing.max_gap > 0.0)) {
    error << "sync_window " << pairing.sync_window << " s and max_gap " << pairing.max_gap
          << " s must be above 0";
  } else {
    return fit.validationError();
  }
  return error.str();
}

namespace {

core::BodyAnchors anchorsOf(const core::Skeleton& skeleton, double min_confidence) {
  return core::bodyAnchors(confidentJoints(skeleton, min_confidence));
}

core::BodyAnchors moved(core::BodyAnchors anchors, const Eigen::Isometry3d& transform) {
  for (auto& point : anchors.points) point = transform * point;
  return anchors;
}

// The anchors of every frame pair, computed once.
struct FrameAnchors {
  std::vector<core::BodyAnchors> a, b;
};

std::vector<FrameAnchors> anchorsOfPairs(const std::vector<FramePair>& pairs, double min_confidence) {
  std::vector<FrameAnchors> frames;
  frames.reserve(pairs.size());
  for (const FramePair& pair : pairs) {
    FrameAnchors frame;
    for (const UserSkeleton& user : pair.a) frame.a.push_back(anchorsOf(user.skeleton, min_confidence));
    for (const UserSkeleton& user : pair.b) frame.b.push_back(anchorsOf(user.skeleton, min_confidence));
    frames.push_back(std::move(frame));
  }
  return frames;
}

// Greedy one-to-one matching, nearest first, within `gate`: per A user, B's index or -1.
std::vector<int> matchAnchors(const std::vector<core::BodyAnchors>& a, const std::vector<core::BodyAnchors>& b,
                              const Eigen::Isometry3d& b_to_a, double gate, std::vector<double>* distances) {
  std::vector<core::BodyAnchors> b_moved;
  for (const core::BodyAnchors& anchors : b) b_moved.push_back(moved(anchors, b_to_a));
  struct Candidate {
    double distance;
    int i, j;
  };
  std::vector<Candidate> candidates;
  for (size_t i = 0; i < a.size(); ++i) {
    for (size_t j = 0; j < b_moved.size(); ++j) {
      const double distance = core::anchorDistance(a[i], b_moved[j]);
      if (distance <= gate) candidates.push_back({distance, static_cast<int>(i), static_cast<int>(j)});
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& x, const Candidate& y) { return x.distance < y.distance; });
  std::vector<int> match(a.size(), -1);
  std::vector<char> b_taken(b.size(), 0);
  if (distances) distances->assign(a.size(), std::numeric_limits<double>::infinity());
  for (const Candidate& candidate : candidates) {
    if (match[candidate.i] >= 0 || b_taken[candidate.j]) continue;
    match[candidate.i] = candidate.j;
    b_taken[candidate.j] = 1;
    if (distances) (*distances)[candidate.i] = candidate.distance;
  }
  return match;
}

// The anchor pairs (A point, B point) of the matched users of every frame.
void anchorPairs(const std::vector<FrameAnchors>& frames, const Eigen::Isometry3d& b_to_a, double gate,
                 std::vector<Eigen::Vector3d>* source, std::vector<Eigen::Vector3d>* target, long* users) {
  source->clear();
  target->clear();
  *users = 0;
  for (const FrameAnchors& frame : frames) {
    const std::vector<int> match = matchAnchors(frame.a, frame.b, b_to_a, gate, nullptr);
    for (size_t i = 0; i < match.size(); ++i) {
      if (match[i] < 0) continue;
      ++*users;
      const core::BodyAnchors& a = frame.a[i];
      const core::BodyAnchors& b = frame.b[match[i]];
      for (int k = 0; k < core::BodyAnchors::kCount; ++k) {
        if (!a.valid[k] || !b.valid[k]) continue;
        source->push_back(b.points[k]);
        target->push_back(a.points[k]);
      }
    }
  }
}

// m: the points' standard deviation along their second principal axis.
double secondarySpread(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) return 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& point : points) mean += point;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& point : points) covariance += (point - mean) * (point - mean).transpose();
  covariance /= static_cast<double>(points.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  return std::sqrt(std::max(0.0, solver.eigenvalues()(1)));
}

// Users matched under b_to_a, over every frame.
long agreeingUsers(const std::vector<FrameAnchors>& frames, const Eigen::Isometry3d& b_to_a, double gate) {
  long count = 0;
  for (const FrameAnchors& frame : frames) {
    for (const int j : matchAnchors(frame.a, frame.b, b_to_a, gate, nullptr)) count += j >= 0 ? 1 : 0;
  }
  return count;
}

// RANSAC over frames on the anchors; false when no hypothesis could be made.
bool ransacAnchors(const std::vector<FrameAnchors>& frames, const PairwiseParams& params,
                   Eigen::Isometry3d* best, long* best_count) {
  std::vector<size_t> usable;
  for (size_t f = 0; f < frames.size(); ++f) {
    if (!frames[f].a.empty() && !frames[f].b.empty()) usable.push_back(f);
  }
  if (usable.size() < static_cast<size_t>(params.sample_frames)) return false;
  std::mt19937 random(params.seed);
  std::uniform_int_distribution<size_t> pick_frame(0, usable.size() - 1);
  *best_count = -1;
  for (int iteration = 0; iteration < params.ransac_iterations; ++iteration) {
    std::vector<Eigen::Vector3d> from, to;
    for (int s = 0; s < params.sample_frames; ++s) {
      const FrameAnchors& frame = frames[usable[pick_frame(random)]];
      const core::BodyAnchors& a = frame.a[std::uniform_int_distribution<size_t>(0, frame.a.size() - 1)(random)];
      const core::BodyAnchors& b = frame.b[std::uniform_int_distribution<size_t>(0, frame.b.size() - 1)(random)];
      for (int k = 0; k < core::BodyAnchors::kCount; ++k) {
        if (!a.valid[k] || !b.valid[k]) continue;
        from.push_back(b.points[k]);
        to.push_back(a.points[k]);
      }
    }
    if (from.size() < 6 || secondarySpread(to) < 0.05) continue;  // frames too close together
    Eigen::Matrix3Xd source(3, static_cast<long>(from.size())), target(3, static_cast<long>(to.size()));
    for (size_t k = 0; k < from.size(); ++k) {
      source.col(static_cast<long>(k)) = from[k];
      target.col(static_cast<long>(k)) = to[k];
    }
    Eigen::Isometry3d hypothesis;
    hypothesis.matrix() = Eigen::umeyama(source, target, false);
    const long count = agreeingUsers(frames, hypothesis, params.inlier_distance);
    if (count > *best_count) {
      *best_count = count;
      *best = hypothesis;
    }
  }
  return *best_count >= 0;
}

// The anchor fit refined on the users agreeing with it (three rounds); throws
// std::invalid_argument as fitRigidTransform.
Eigen::Isometry3d refinedAnchorFit(const std::vector<FrameAnchors>& frames, Eigen::Isometry3d b_to_a,
                                   const PairwiseParams& params, long* users, double* spread) {
  for (int round = 0; round < 3; ++round) {
    std::vector<Eigen::Vector3d> source, target;
    anchorPairs(frames, b_to_a, params.inlier_distance, &source, &target, users);
    *spread = secondarySpread(target);
    eval::RigidFitOptions options = params.fit;
    options.min_pairs = std::max<long>(options.min_pairs, 3 * params.min_frames);
    b_to_a = eval::fitRigidTransform(source, target, options).transform;
  }
  return b_to_a;
}

// Every joint of the users matched under b_to_a, B's skeleton in the labelling nearer A's.
struct JointPairs {
  std::vector<Eigen::Vector3d> source, target;  // B's points, A's points
  std::vector<int> joints;
  long users = 0, mirrored = 0;
};

JointPairs jointPairs(const std::vector<FramePair>& pairs, const Eigen::Isometry3d& b_to_a,
                      const PairwiseParams& params) {
  JointPairs result;
  for (const FramePair& pair : pairs) {
    std::vector<core::BodyAnchors> anchors_a, anchors_b;
    for (const UserSkeleton& user : pair.a) anchors_a.push_back(anchorsOf(user.skeleton, params.min_confidence));
    for (const UserSkeleton& user : pair.b) anchors_b.push_back(anchorsOf(user.skeleton, params.min_confidence));
    const std::vector<int> match = matchAnchors(anchors_a, anchors_b, b_to_a, params.inlier_distance, nullptr);
    for (size_t i = 0; i < match.size(); ++i) {
      if (match[i] < 0) continue;
      ++result.users;
      const core::Skeleton skeleton_a = confidentJoints(pair.a[i].skeleton, params.min_confidence);
      const core::Skeleton skeleton_b = confidentJoints(pair.b[match[i]].skeleton, params.min_confidence);
      const bool mirror = !core::labelledLike(core::transformed(skeleton_b, b_to_a), skeleton_a);
      result.mirrored += mirror ? 1 : 0;
      const core::Skeleton chosen = mirror ? core::mirrored(skeleton_b) : skeleton_b;
      for (int joint = 0; joint < core::kJointCount; ++joint) {
        if (!skeleton_a.isValid(joint) || !chosen.isValid(joint)) continue;
        result.source.push_back(chosen.positions[joint]);
        result.target.push_back(skeleton_a.positions[joint]);
        result.joints.push_back(joint);
      }
    }
  }
  return result;
}

// The residual of the pair at `offset`: the joints matched under b_to_a (within twice the
// inlier distance), refitted (a time offset of a steady walk is partly a rotation or a
// translation: only the refit residual tells it from the swinging limbs), as the mean of
// min(r, inlier distance)^2.
double offsetCost(const SensorRecording& a, const SensorRecording& b, double offset,
                  const Eigen::Isometry3d& b_to_a, const PairwiseParams& params) {
  const JointPairs joints = jointPairs(pairCaptures(a, b, offset, params.pairing), b_to_a, params);
  const double gate = 2.0 * params.inlier_distance;
  std::vector<long> kept;
  for (size_t k = 0; k < joints.source.size(); ++k) {
    if ((b_to_a * joints.source[k] - joints.target[k]).norm() <= gate) kept.push_back(static_cast<long>(k));
  }
  if (kept.size() < 10) return std::numeric_limits<double>::infinity();
  Eigen::Matrix3Xd source(3, static_cast<long>(kept.size())), target(3, static_cast<long>(kept.size()));
  for (size_t k = 0; k < kept.size(); ++k) {
    source.col(static_cast<long>(k)) = joints.source[kept[k]];
    target.col(static_cast<long>(k)) = joints.target[kept[k]];
  }
  Eigen::Isometry3d refit;
  refit.matrix() = Eigen::umeyama(source, target, false);
  double sum = 0.0;
  const double cap = params.inlier_distance * params.inlier_distance;
  for (size_t k = 0; k < kept.size(); ++k) {
    sum += std::min(cap, (refit * source.col(static_cast<long>(k)) - target.col(static_cast<long>(k))).squaredNorm());
  }
  return sum / static_cast<double>(kept.size());
}

// The offset of least cost on a grid over +-max_clock_offset, 5 clock_steps apart: a first
// guess, within a frame or so (the cost is a little lower where B's two captures are averaged).
double coarseOffset(const SensorRecording& a, const SensorRecording& b, const Eigen::Isometry3d& b_to_a,
                    const PairwiseParams& params) {
  const double step = 5.0 * params.clock_step;
  const int steps = static_cast<int>(std::floor(params.max_clock_offset / step));
  double best = 0.0, best_cost = std::numeric_limits<double>::infinity();
  for (int k = -steps; k <= steps; ++k) {
    const double cost = offsetCost(a, b, k * step, b_to_a, params);
    if (cost < best_cost) {
      best_cost = cost;
      best = k * step;
    }
  }
  return best;
}

// One joint seen by both: A's point at A's stamp, B's at B's nearest capture, B's velocity
// there and how much later than A's instant (plus the offset) that capture is.
struct TimedCorrespondence {
  Eigen::Vector3d a, b, b_velocity;
  double b_stamp, a_stamp;
};

// B's joints at its capture `k` with their velocities: per joint, the least-squares slope over
// the captures within velocity_half_window of k (the same user in the same labelling, no gap
// above max_gap), at least one on each side. Two neighbours alone (a central difference) give
// a velocity so noisy that the offset's fit is pulled towards the instants where B's capture
// and A's coincide (where the velocity's noise does not count): by a quarter of their phase
// difference, up to 4 ms, on the simulated walk. Seven captures cut that noise's variance
// about tenfold, and smooth a limb's 1 Hz swing by 6 % only, the same either way in time.
bool velocitySkeleton(const SensorRecording& b, size_t k, const UserSkeleton& user, const PairwiseParams& params,
                      core::Skeleton* velocity) {
  const size_t half = static_cast<size_t>(params.velocity_half_window);
  std::vector<std::pair<double, core::Skeleton>> around;  // stamp relative to k's, joints
  around.emplace_back(0.0, confidentJoints(user.skeleton, params.min_confidence));
  const auto reach = [&](int direction) {
    for (size_t step = 1; step <= half; ++step) {
      if (direction < 0 && step > k) return;
      const size_t j = direction < 0 ? k - step : k + step;
      const size_t previous = direction < 0 ? j + 1 : j - 1;
      if (j >= b.captures.size() || std::abs(b.captures[j].stamp - b.captures[previous].stamp) > params.pairing.max_gap) return;
      const UserSkeleton* same = nullptr;
      for (const auto& u : b.captures[j].users) same = u.user_id == user.user_id ? &u : same;
      if (!same) return;
      const core::Skeleton joints = confidentJoints(same->skeleton, params.min_confidence);
      if (!core::labelledLike(joints, user.skeleton)) return;
      around.emplace_back(b.captures[j].stamp - b.captures[k].stamp, joints);
    }
  };
  reach(-1);
  reach(+1);
  *velocity = core::Skeleton();
  bool any = false;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    double before = 0, after = 0, n = 0, t_sum = 0, tt_sum = 0;
    Eigen::Vector3d p_sum = Eigen::Vector3d::Zero(), tp_sum = Eigen::Vector3d::Zero();
    for (const auto& [t, skeleton] : around) {
      if (!skeleton.isValid(joint)) continue;
      before += t < 0.0 ? 1 : 0;
      after += t > 0.0 ? 1 : 0;
      n += 1;
      t_sum += t;
      tt_sum += t * t;
      p_sum += skeleton.positions[joint];
      tp_sum += t * skeleton.positions[joint];
    }
    const double spread = tt_sum - t_sum * t_sum / n;
    if (before == 0 || after == 0 || !(spread > 0.0)) continue;
    velocity->positions[joint] = (tp_sum - t_sum * p_sum / n) / spread;
    velocity->confidences[joint] = 1.0;
    any = true;
  }
  return any;
}

std::vector<TimedCorrespondence> timedCorrespondences(const SensorRecording& a, const SensorRecording& b,
                                                      double offset, const Eigen::Isometry3d& b_to_a,
                                                      const PairwiseParams& params) {
  std::vector<TimedCorrespondence> result;
  const auto stamp_less = [](const Capture& capture, double t) { return capture.stamp < t; };
  for (const Capture& capture : a.captures) {
    if (capture.users.empty()) continue;
    const double t = capture.stamp + offset;
    auto it = std::lower_bound(b.captures.begin(), b.captures.end(), t, stamp_less);
    if (it != b.captures.begin() && (it == b.captures.end() || t - std::prev(it)->stamp < it->stamp - t)) --it;
    if (it == b.captures.end() || std::abs(it->stamp - t) > params.pairing.max_gap) continue;
    const size_t k = static_cast<size_t>(it - b.captures.begin());
    const std::vector<int> match =
        matchUsers(capture.users, it->users, b_to_a, params.inlier_distance, params.min_confidence);
    for (size_t i = 0; i < match.size(); ++i) {
      if (match[i] < 0) continue;
      const UserSkeleton& user = it->users[match[i]];
      core::Skeleton velocity;
      if (!velocitySkeleton(b, k, user, params, &velocity)) continue;
      const core::Skeleton skeleton_a = confidentJoints(capture.users[i].skeleton, params.min_confidence);
      core::Skeleton skeleton_b = confidentJoints(user.skeleton, params.min_confidence);
      if (!core::labelledLike(core::transformed(skeleton_b, b_to_a), skeleton_a)) {
        skeleton_b = core::mirrored(skeleton_b);
        velocity = core::mirrored(velocity);
      }
      for (int joint = 0; joint < core::kJointCount; ++joint) {
        if (!skeleton_a.isValid(joint) || !skeleton_b.isValid(joint) || !velocity.isValid(joint)) continue;
        result.push_back({skeleton_a.positions[joint], skeleton_b.positions[joint], velocity.positions[joint],
                          it->stamp, capture.stamp});
      }
    }
  }
  return result;
}

// The pose and the clock offset together, by Gauss-Newton on B's captures as they are (no
// interpolation, whose averaging of two noisy captures would pull the offset to half a frame):
// A point = T (B point + B velocity (A stamp + offset - B stamp)), T and offset linearised
// about the current ones, Huber weights beyond max(3 x median, 2 cm), at most 10 rounds.
// Returns the final robust cost (mean of the Huber-limited squared residuals; +infinity when
// too few points).
double refineOffsetAndPose(const SensorRecording& a, const SensorRecording& b, const PairwiseParams& params,
                           Eigen::Isometry3d* b_to_a, double* offset) {
  double cost = std::numeric_limits<double>::infinity();
  for (int round = 0; round < 10; ++round) {
    const std::vector<TimedCorrespondence> points = timedCorrespondences(a, b, *offset, *b_to_a, params);
    if (points.size() < 30) return std::numeric_limits<double>::infinity();
    const Eigen::Matrix3d rotation = b_to_a->linear();
    std::vector<double> norms(points.size());
    std::vector<Eigen::Vector3d> errors(points.size()), moved(points.size());
    for (size_t k = 0; k < points.size(); ++k) {
      const TimedCorrespondence& p = points[k];
      const Eigen::Vector3d b_now = p.b + p.b_velocity * (p.a_stamp + *offset - p.b_stamp);
      moved[k] = *b_to_a * b_now;
      errors[k] = p.a - moved[k];
      norms[k] = errors[k].norm();
    }
    const double limit = std::max(3.0 * eval::median(norms), 0.02);
    cost = 0.0;
    for (const double norm : norms) cost += std::min(norm, limit) * std::min(norm, limit);
    cost /= static_cast<double>(norms.size());
    Eigen::Matrix<double, 7, 7> normal = Eigen::Matrix<double, 7, 7>::Zero();
    Eigen::Matrix<double, 7, 1> gradient = Eigen::Matrix<double, 7, 1>::Zero();
    for (size_t k = 0; k < points.size(); ++k) {
      const double weight = norms[k] <= limit ? 1.0 : limit / norms[k];
      Eigen::Matrix<double, 3, 7> jacobian;
      // d(moved)/d(omega) for moved = exp(omega) (R b + t) ... about the origin of A's frame.
      const Eigen::Vector3d& y = moved[k];
      jacobian.block<3, 3>(0, 0) << 0, y.z(), -y.y(), -y.z(), 0, y.x(), y.y(), -y.x(), 0;
      jacobian.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity();
      jacobian.col(6) = rotation * points[k].b_velocity;
      normal += weight * jacobian.transpose() * jacobian;
      gradient += weight * jacobian.transpose() * errors[k];
    }
    const Eigen::Matrix<double, 7, 1> step = normal.ldlt().solve(gradient);
    if (!step.allFinite()) return cost;
    const Eigen::Vector3d omega = step.head<3>();
    Eigen::Isometry3d update = Eigen::Isometry3d::Identity();
    if (omega.norm() > 0.0) update.linear() = Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
    update.translation() = step.segment<3>(3);
    *b_to_a = update * *b_to_a;
    *offset += step(6);
    if (std::abs(*offset) > params.max_clock_offset + 0.05) return std::numeric_limits<double>::infinity();
    if (std::abs(step(6)) < 1e-5 && omega.norm() < 1e-6) break;
  }
  return cost;
}

}  // namespace

std::vector<int> matchUsers(const std::vector<UserSkeleton>& a, const std::vector<UserSkeleton>& b,
                            const Eigen::Isometry3d& b_to_a, double gate, double min_confidence,
                            std::vector<double>* distances) {
  std::vector<core::BodyAnchors> anchors_a, anchors_b;
  for (const UserSkeleton& user : a) anchors_a.push_back(anchorsOf(user.skeleton, min_confidence));
  for (const UserSkeleton& user : b) anchors_b.push_back(anchorsOf(user.skeleton, min_confidence));
  return matchAnchors(anchors_a, anchors_b, b_to_a, gate, distances);
}

PairwiseFit fitSensorPair(const SensorRecording& a, const SensorRecording& b, const PairwiseParams& params) {
  const std::string invalid = params.validationError();
  if (!invalid.empty()) throw std::invalid_argument("calibration: " + invalid);
  PairwiseFit result;
  const std::string pair_name = a.name + " and " + b.name;
  std::vector<FrameAnchors> frames =
      anchorsOfPairs(pairCaptures(a, b, 0.0, params.pairing), params.min_confidence);
  for (const FrameAnchors& frame : frames) result.frames_seen += (!frame.a.empty() && !frame.b.empty()) ? 1 : 0;
  const auto too_few = [&](long count) {
    std::ostringstream problem;
    problem << pair_name << " agree on " << count << " views of a person (" << result.frames_seen
            << " frames with someone in both), at least " << params.min_frames
            << " are needed: stay longer where both see you";
    result.problem = problem.str();
    return result;
  };
  const auto degenerate = [&](double spread) {
    std::ostringstream problem;
    problem << "the person hardly moved while " << pair_name << " both saw them (their body's "
            << "centre line spread " << std::lround(spread * 1e3) << " mm across itself, at least "
            << std::lround(params.min_spread * 1e3) << " mm needed): the rotation about the vertical "
            << "is not observable; walk around in the area both see";
    result.spread = spread;
    result.problem = problem.str();
    return result;
  };
  {
    std::vector<Eigen::Vector3d> seen;  // A's anchors of the frames both saw someone in
    for (const FrameAnchors& frame : frames) {
      if (frame.b.empty()) continue;
      for (const core::BodyAnchors& anchors : frame.a) {
        for (int k = 0; k < core::BodyAnchors::kCount; ++k) {
          if (anchors.valid[k]) seen.push_back(anchors.points[k]);
        }
      }
    }
    if (result.frames_seen >= params.min_frames && secondarySpread(seen) < params.min_spread) {
      return degenerate(secondarySpread(seen));
    }
  }
  Eigen::Isometry3d b_to_a;
  long count = 0;
  if (!ransacAnchors(frames, params, &b_to_a, &count)) return too_few(0);
  if (count < params.min_frames) return too_few(count);
  try {
    b_to_a = refinedAnchorFit(frames, b_to_a, params, &count, &result.spread);
    if (params.max_clock_offset > 0.0) {
      // From no offset and from the grid's best: the one that ends with the lower cost.
      double best_cost = std::numeric_limits<double>::infinity();
      Eigen::Isometry3d best_pose = b_to_a;
      double best_offset = 0.0;
      for (const double start : {0.0, coarseOffset(a, b, b_to_a, params)}) {
        Eigen::Isometry3d pose = b_to_a;
        double offset = start;
        const double cost = refineOffsetAndPose(a, b, params, &pose, &offset);
        if (cost < best_cost && std::abs(offset) <= params.max_clock_offset) {
          best_cost = cost;
          best_pose = pose;
          best_offset = offset;
        }
      }
      b_to_a = best_pose;
      result.clock_offset = best_offset;
      frames = anchorsOfPairs(pairCaptures(a, b, result.clock_offset, params.pairing), params.min_confidence);
      b_to_a = refinedAnchorFit(frames, b_to_a, params, &count, &result.spread);
    }
  } catch (const std::invalid_argument&) {
    return too_few(count);
  }
  if (count < params.min_frames) return too_few(count);
  if (result.spread < params.min_spread) return degenerate(result.spread);

  // Limbs: every joint of the agreeing users, B in the labelling nearer A's.
  const JointPairs joints = jointPairs(pairCaptures(a, b, result.clock_offset, params.pairing), b_to_a, params);
  const std::vector<Eigen::Vector3d>& source = joints.source;
  const std::vector<Eigen::Vector3d>& target = joints.target;
  result.frames = joints.users;
  result.mirrored = joints.mirrored;
  eval::RigidFit fit;
  try {
    fit = eval::fitRigidTransform(source, target, params.fit);
  } catch (const std::invalid_argument&) {
    return too_few(result.frames);
  }
  result.b_to_a = fit.transform;
  std::vector<double> residuals(source.size());
  for (size_t k = 0; k < source.size(); ++k) residuals[k] = (fit.transform * source[k] - target[k]).norm();
  const double threshold = std::max(params.fit.outlier_factor * eval::median(residuals), params.fit.outlier_floor);
  std::vector<double> kept;
  for (size_t k = 0; k < source.size(); ++k) {
    if (residuals[k] > threshold) continue;
    result.correspondences.push_back({target[k], source[k], joints.joints[k]});
    kept.push_back(residuals[k]);
  }
  std::sort(kept.begin(), kept.end());
  result.median = eval::percentile(kept, 0.5);
  result.p95 = eval::percentile(kept, 0.95);
  result.ok = true;
  return result;
}

}  // namespace skeleton_fusion::calib
