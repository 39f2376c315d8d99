// Which row of the evaluation a SkeletonArray topic is, for the live node and the bag tool:
//   <sensor>/skeletons          a sensor's raw skeleton; row "<sensor>"
//   fusion/skeletons            the fusion's main method; row "fusion"
//   fusion/<method>/skeletons   each extra method of fuse_bag; row "<method>"
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/eval/evaluation_session.h"

namespace skeleton_fusion {

// The row a SkeletonArray topic is and whether it is a sensor's; an empty name when the topic
// is not a row (the truth, mocap/..., not .../skeletons).
std::pair<std::string, bool> evaluationRowOf(const std::string& topic, const std::string& truth_topic);

// Every skeleton of the array with its user_id (a person, a track or a sensor's user), in the
// array's order, moved by `to_world` (null: as they are).
std::vector<eval::IdentifiedSkeleton> identifiedSkeletonsOf(const SkeletonArray& array,
                                                            const Eigen::Isometry3d* to_world);

}  // namespace skeleton_fusion
