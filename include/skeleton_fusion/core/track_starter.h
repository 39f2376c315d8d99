// New tracks from the sensor skeletons that no track took. Those of different sensors within
// the association gate of each other are one candidate person; a candidate that enough
// sensors see, for start_frames successive frames, becomes a track. A lone sensor's ghost, or
// a skeleton that one sensor places far from where the others see the person, starts nothing.
#pragma once

#include <functional>
#include <vector>

#include "skeleton_fusion/core/person_association.h"
#include "skeleton_fusion/core/tracking_params.h"

namespace skeleton_fusion::core {

struct UnclaimedSkeleton {
  int sensor = 0;  // index of the sensor
  int user = 0;    // index of the user in that sensor's frame
  BodyAnchors anchors;
};

class TrackStarter {
 public:
  explicit TrackStarter(const TrackingParams& params = TrackingParams()) : params_(params) {}

  // This frame's unclaimed skeletons (at most one per sensor goes to a candidate);
  // sensors_required(place): how many sensors must agree at that place. Returns the
  // candidates that start a track now, each as its skeletons of this frame.
  std::vector<std::vector<UnclaimedSkeleton>> update(
      const std::vector<UnclaimedSkeleton>& unclaimed,
      const std::function<int(const Eigen::Vector3d&)>& sensors_required);
  void reset() { candidates_.clear(); }
  void setParams(const TrackingParams& params) { params_ = params; }
  size_t candidateCount() const { return candidates_.size(); }

 private:
  struct Candidate {
    BodyAnchors anchors;  // the mean of its skeletons' in the last frame
    int frames = 0;       // successive frames with enough sensors
  };

  TrackingParams params_;
  std::vector<Candidate> candidates_;
};

// The mean of several skeletons' anchors, point by point over those valid.
BodyAnchors meanAnchors(const std::vector<UnclaimedSkeleton>& skeletons);

}  // namespace skeleton_fusion::core
