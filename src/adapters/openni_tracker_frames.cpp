#include "skeleton_fusion/adapters/openni_tracker_frames.h"

#include <algorithm>

namespace skeleton_fusion::adapters {

namespace {
std::string withoutLeadingSlash(const std::string& name) {
  return !name.empty() && name.front() == '/' ? name.substr(1) : name;
}
}  // namespace

std::optional<TrackerFrameName> parseTrackerFrame(const std::string& child_frame,
                                                  const std::string& tf_prefix,
                                                  const std::vector<std::string>& source_joints) {
  const std::string frame = withoutLeadingSlash(child_frame);
  const std::string prefix = withoutLeadingSlash(tf_prefix);
  if (frame.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  const std::string rest = frame.substr(prefix.size());
  const size_t underscore = rest.rfind('_');
  if (underscore == std::string::npos || underscore + 1 == rest.size()) return std::nullopt;
  const std::string digits = rest.substr(underscore + 1);
  if (digits.size() > 5 || !std::all_of(digits.begin(), digits.end(),
                                        [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  const int user_id = std::stoi(digits);
  if (user_id < 1 || user_id > 65535) return std::nullopt;
  const auto joint = std::find(source_joints.begin(), source_joints.end(),
                               rest.substr(0, underscore));
  if (joint == source_joints.end()) return std::nullopt;
  return TrackerFrameName{static_cast<int>(joint - source_joints.begin()), user_id};
}

void TrackerFrameCollector::add(const TrackerFrameName& name, const Eigen::Vector3d& position,
                                double stamp) {
  if (name.source_joint < 0 || name.source_joint >= source_count_) return;
  std::vector<Joint>& joints = users_[name.user_id];
  joints.resize(source_count_);
  Joint& joint = joints[name.source_joint];
  if (joint.seen && stamp < joint.stamp) return;
  joint.position = position;
  joint.stamp = stamp;
  joint.seen = true;
}

std::vector<TrackerFrameCollector::UserSkeleton> TrackerFrameCollector::skeletons(
    const core::JointMap& map, double now, double max_age) {
  std::vector<UserSkeleton> out;
  for (auto user = users_.begin(); user != users_.end();) {
    std::vector<Eigen::Vector3d> positions(source_count_, Eigen::Vector3d::Zero());
    std::vector<double> confidences(source_count_, 0.0);
    double newest = 0.0;
    bool fresh = false;
    for (int joint = 0; joint < source_count_; ++joint) {
      const Joint& seen = user->second[joint];
      if (!seen.seen || now - seen.stamp > max_age) continue;
      positions[joint] = seen.position;
      confidences[joint] = 1.0;
      newest = fresh ? std::max(newest, seen.stamp) : seen.stamp;
      fresh = true;
    }
    if (!fresh) {
      user = users_.erase(user);
      continue;
    }
    out.push_back({static_cast<uint16_t>(user->first),
                   core::applyJointMap(map, positions, confidences), newest});
    ++user;
  }
  return out;
}

}  // namespace skeleton_fusion::adapters
