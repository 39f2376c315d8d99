#include "skeleton_fusion/ros/evaluation_rows.h"

#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/topic_names.h"

namespace skeleton_fusion {

std::pair<std::string, bool> evaluationRowOf(const std::string& topic, const std::string& truth_topic) {
  if (withoutLeadingSlash(topic) == withoutLeadingSlash(truth_topic)) return {"", false};
  const std::string stem = skeletonsTopicStem(topic);
  if (stem.empty() || stem == "mocap") return {"", false};
  if (stem == "fusion") return {"fusion", false};
  if (stem.rfind("fusion/", 0) == 0) return {stem.substr(7), false};
  return {stem, true};
}

std::vector<eval::IdentifiedSkeleton> identifiedSkeletonsOf(const SkeletonArray& array,
                                                            const Eigen::Isometry3d* to_world) {
  std::vector<eval::IdentifiedSkeleton> skeletons;
  for (const Skeleton& message : array.skeletons) {
    const core::Skeleton skeleton = fromMsg(message);
    skeletons.push_back({static_cast<int>(message.user_id),
                         to_world ? core::transformed(skeleton, *to_world) : skeleton});
  }
  return skeletons;
}

}  // namespace skeleton_fusion
