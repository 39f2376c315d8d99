// A skeleton with its id, and one frame of a stream of them: the evaluation's unit of input.
#pragma once

#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::eval {

// A skeleton with its id: a ground-truth person's, a fusion track's or a sensor's user label.
struct IdentifiedSkeleton {
  int id = 0;
  core::Skeleton skeleton;
};

// A stream's skeletons at one stamp (s); none: the stream estimated nobody then.
struct StreamFrame {
  double stamp = 0.0;
  std::vector<IdentifiedSkeleton> skeletons;
};

}  // namespace skeleton_fusion::eval
