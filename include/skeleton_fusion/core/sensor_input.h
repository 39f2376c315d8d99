// One sensor's view of one person in one frame, as the fusion engine of that person takes it,
// and one sensor's capture of every person, as every source (the drivers, the simulator, a bag)
// hands it to the fusion of several people (person_fusion.h).
#pragma once

#include <string>
#include <vector>

#include "skeleton_fusion/core/binary_mask.h"
#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

// One sensor's view of the person in this frame.
struct SensorInput {
  bool has_skeleton = false;
  Skeleton skeleton;     // world frame
  PinholeCamera camera;  // world -> optical pose; intrinsics at the mask's resolution
  BinaryMask mask;       // this person's pixels; empty when the sensor gives none
  // Other people's pixels in this sensor (neither this person nor background: the silhouette
  // is not scored there, see observation_model.h); empty when there are none, else the mask's size.
  BinaryMask occluders;
  std::string name;      // the sensor's, for messages; empty: its index names it
};

// One person as one sensor sees it, under the sensor's own label.
struct SensorUser {
  int user_id = 0;            // the sensor's label of this user (NiTE's user id), > 0
  bool has_skeleton = false;  // NiTE may segment a user before (or without) a skeleton
  Skeleton skeleton;          // world frame
  BinaryMask mask;            // this user's pixels; empty when the sensor gives none
};

// One sensor's capture of everybody it sees: what the fusion of several people takes.
struct SensorFrame {
  bool present = false;       // false: the sensor has no capture at this instant
  PinholeCamera camera;       // world -> optical pose; intrinsics at the masks' resolution
  std::string name;           // the sensor's, for messages; empty: its index names it
  std::vector<SensorUser> users;
};

}  // namespace skeleton_fusion::core
