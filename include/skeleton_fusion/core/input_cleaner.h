// The first stage of the fusion: one frame's sensor inputs checked and cleaned, each problem
// named in a warning and counted, nothing thrown. A skeleton's non-finite joints become
// invalid, confidences outside 0..1 are clamped, a skeleton whose torso is behind its own
// camera is dropped; a mask is used only with a valid camera of the same size, and only when
// it holds a pixel of the person (a skeleton whose user has no pixel is fused as from a
// sensor without a mask: no observation term for that sensor and person).
#pragma once

#include <string>
#include <vector>

#include "skeleton_fusion/core/sensor_input.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

struct CleanSensor {
  bool has_skeleton = false;
  Skeleton skeleton;  // NaN joints zeroed and invalid, confidences in 0..1
  bool mask_usable = false;
};

struct InputCounts {
  long invalid_joints = 0;       // NaN or infinite joints ignored
  long clamped_confidences = 0;  // confidences outside 0..1
  long rejected_masks = 0;       // masks whose size does not match the camera, or bad cameras
  long rejected_skeletons = 0;   // skeletons behind their own camera
  long empty_masks = 0;          // skeletons whose mask has no pixel: fused without the mask
};

class InputCleaner {
 public:
  // Fills one CleanSensor per input (the vector keeps its memory from frame to frame) and
  // appends a warning per problem, naming the sensor.
  void clean(const std::vector<SensorInput>& inputs, std::vector<CleanSensor>* sensors,
             std::vector<std::string>* warnings);
  const InputCounts& counts() const { return counts_; }

 private:
  InputCounts counts_;
};

}  // namespace skeleton_fusion::core
