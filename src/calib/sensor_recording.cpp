#include "skeleton_fusion/calib/sensor_recording.h"

#include <algorithm>
#include <cmath>

namespace skeleton_fusion::calib {

core::Skeleton confidentJoints(const core::Skeleton& skeleton, double min_confidence) {
  core::Skeleton kept = skeleton;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    if (!(kept.confidences[joint] > min_confidence) || !kept.positions[joint].allFinite()) {
      kept.confidences[joint] = 0.0;
    }
  }
  return kept;
}

namespace {

const UserSkeleton* findUser(const Capture& capture, int user_id) {
  for (const UserSkeleton& user : capture.users) {
    if (user.user_id == user_id) return &user;
  }
  return nullptr;
}

// B's users at `t` between captures `before` and `after` (before.stamp <= t <= after.stamp).
std::vector<UserSkeleton> interpolated(const Capture& before, const Capture& after, double t) {
  const double span = after.stamp - before.stamp;
  const double w = span > 0.0 ? (t - before.stamp) / span : 0.0;
  std::vector<UserSkeleton> users;
  for (const UserSkeleton& early : before.users) {
    const UserSkeleton* late = findUser(after, early.user_id);
    if (!late) continue;
    const bool same_labels = core::labelledLike(late->skeleton, early.skeleton);
    if (!same_labels) {
      users.push_back(w < 0.5 ? early : *late);
      continue;
    }
    UserSkeleton user;
    user.user_id = early.user_id;
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      if (!early.skeleton.isValid(joint) || !late->skeleton.isValid(joint)) continue;
      user.skeleton.positions[joint] =
          (1.0 - w) * early.skeleton.positions[joint] + w * late->skeleton.positions[joint];
      user.skeleton.confidences[joint] =
          std::min(early.skeleton.confidences[joint], late->skeleton.confidences[joint]);
    }
    users.push_back(user);
  }
  return users;
}

}  // namespace

std::vector<FramePair> pairCaptures(const SensorRecording& a, const SensorRecording& b,
                                    double offset, const PairingParams& params) {
  std::vector<FramePair> pairs;
  if (b.captures.empty()) return pairs;
  const auto stamp_less = [](const Capture& capture, double t) { return capture.stamp < t; };
  for (const Capture& capture : a.captures) {
    if (capture.users.empty()) continue;
    const double t = capture.stamp + offset;
    const auto after = std::lower_bound(b.captures.begin(), b.captures.end(), t, stamp_less);
    FramePair pair;
    pair.stamp = capture.stamp;
    pair.a = capture.users;
    if (after != b.captures.end() && after != b.captures.begin() &&
        after->stamp - std::prev(after)->stamp <= params.max_gap) {
      pair.b = interpolated(*std::prev(after), *after, t);
    } else {
      const Capture* nearest = nullptr;
      if (after != b.captures.end()) nearest = &*after;
      if (after != b.captures.begin() &&
          (!nearest || t - std::prev(after)->stamp < nearest->stamp - t)) {
        nearest = &*std::prev(after);
      }
      if (nearest && std::abs(nearest->stamp - t) <= params.sync_window) pair.b = nearest->users;
    }
    if (!pair.b.empty()) pairs.push_back(std::move(pair));
  }
  return pairs;
}

}  // namespace skeleton_fusion::calib
