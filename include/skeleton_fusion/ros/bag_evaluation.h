// Offline evaluation of a bag (typically the output of fuse_bag, which copies the ground truth
// and the sensors' skeletons next to the fused ones): every SkeletonArray topic is a row.
//   <sensor>/skeletons          a sensor's raw skeleton, moved to the world frame through the
//                               bag's /tf_static and /tf at its stamp; row "<sensor>"
//   /fusion/skeletons           the fusion's main method; row "fusion"
//   /fusion/<method>/skeletons  each extra method of fuse_bag; row "<method>"
// plus the oracle row "best_sensor". Every skeleton of an array counts, with its user_id: the
// truth's are the people present (an empty array: nobody), a stream's are matched to them per
// frame (eval/evaluation_session.h); an empty array is a frame without an estimate.
// A bag without the truth topic (and without any other SkeletonArray topic that is no row, which
// would be the truth under another name) is a recording without MoCap: every row gets its
// truth-free figures only (result.truth false). The truth's frame_id is not looked up in TF: the
// truth is taken in the world frame, or moved there by the rigid alignment
// (options.evaluation.alignment).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/eval/evaluation_session.h"
#include "skeleton_fusion/ros/evaluation_rows.h"

namespace skeleton_fusion {

struct BagEvaluationOptions {
  std::string bag;
  std::string truth_topic = "/mocap/skeletons";
  std::string world_frame = "world";
  eval::EvaluationOptions evaluation;
};

struct BagEvaluation {
  eval::EvaluationResult result;
  long truth_messages = 0;
  long estimate_messages = 0;
  long no_transform = 0;  // sensor arrays without a transform to the world frame
  bool truth_topic_found = false;
  std::string truth_frame;  // frame_id of the first truth message
};

// Throws std::exception subclasses naming the bag, topic or value at fault; std::invalid_argument
// listing the bag's topics when the truth topic is missing but another SkeletonArray topic that
// is no row is there, or nothing to evaluate (no estimate topic, or, with truth, no estimate at
// an instant the truth covers), or the rigid alignment cannot be made (no truth, too few pairs).
BagEvaluation evaluateBag(const BagEvaluationOptions& options,
                          const std::function<void(long, long)>& progress = nullptr);

}  // namespace skeleton_fusion
