// The parameters of tracking several people (person_fusion.h): which sensor skeleton belongs to
// which track, when a track starts and when it ends.
#pragma once

namespace skeleton_fusion::core {

struct TrackingParams {
  // m; a sensor's skeleton goes to a track only when the mean distance between their
  // label-invariant joints (head, neck, torso, shoulder centre, hip centre) is at most this.
  // Two people stand at least about 0.5 m apart, torso to torso; a track moves 5 cm a frame.
  double association_gate = 0.4;
  // Sensors whose skeletons must agree (within association_gate of each other) for a new
  // track to start; 0: a majority of the sensors that can see that place (at least 1).
  int min_sensors_to_start = 0;
  // Successive frames those sensors must agree before the track starts (a lone ghost skeleton
  // of one frame starts nothing).
  int start_frames = 2;
  // s; a track without any sensor skeleton for longer ends (its id is never reused). The fused
  // estimate itself stops earlier, after FusionParams::max_coast.
  double track_max_coast = 1.0;
  // The most tracks at once (each runs a fusion engine): more people are left untracked.
  int max_tracks = 8;
};

}  // namespace skeleton_fusion::core
