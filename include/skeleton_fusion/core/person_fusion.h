// One fusion engine per tracked person, behind an association step that says which sensor
// input belongs to which person. For now the association knows one person: every sensor's
// input is that person (the driver picks, per sensor, the user it follows), passed on without
// a copy, and the person keeps track id 1 for the life of the component. Ids, TF frame names
// and markers are per track already, so that the several-people issue only has to replace
// the association in process().
#pragma once

#include <memory>
#include <vector>

#include "skeleton_fusion/core/fusion_engine.h"

namespace skeleton_fusion::core {

struct PersonEstimate {
  int track_id = 0;
  FusionOutput output;
};

class PersonFusion {
 public:
  // Throws std::invalid_argument when params are not usable.
  explicit PersonFusion(const FusionParams& params);

  // Fuses one instant. `inputs` holds one entry per sensor (has_skeleton false and an empty
  // mask for a sensor absent from this instant). Returns one estimate per track, valid or not
  // (an invalid one may still carry warnings about the input).
  std::vector<PersonEstimate> process(double stamp, const std::vector<SensorInput>& inputs);

  // Every parameter may change; a new method or window restarts the engines (the trellis and
  // filters depend on them), anything else is applied in place. Throws std::invalid_argument
  // (and keeps the old parameters) when params are not usable.
  void setParams(const FusionParams& params);
  const FusionParams& params() const { return params_; }
  void reset();

  struct Track {
    int id;
    std::unique_ptr<FusionEngine> engine;
  };
  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  FusionParams params_;
  std::vector<Track> tracks_;
};

// The inputs of one grouped instant spread over `sensor_count` slots by sensor index
// (Group: core::FrameGrouper<SensorInput>::Group); absent sensors stay empty. The frames are
// moved out of the group (a mask is tens of kilobytes, three to sixteen of them a frame).
template <typename Group>
std::vector<SensorInput> sensorInputsOf(Group&& group, int sensor_count) {
  std::vector<SensorInput> inputs(sensor_count);
  for (auto& member : group.members) inputs[member.first] = std::move(member.second);
  return inputs;
}

}  // namespace skeleton_fusion::core
