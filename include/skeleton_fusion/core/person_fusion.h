// The fusion of everybody the sensors see: an association step per frame says which sensor
// skeleton is which person (person_association.h), new tracks start from the skeletons no
// track took (track_starter.h), and each track runs its own fusion engine on the skeletons and
// user masks of exactly its person, the other people's pixels being occluders (observation_model.h)
// rather than background. Track ids are new integers, never reused while the object lives.
// TrackingParams (FusionParams::tracking) say when tracks start and end.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "skeleton_fusion/core/fusion_engine.h"
#include "skeleton_fusion/core/person_association.h"
#include "skeleton_fusion/core/silhouette_renderer.h"
#include "skeleton_fusion/core/track_starter.h"

namespace skeleton_fusion::core {

struct PersonEstimate {
  int track_id = 0;
  FusionOutput output;
};

struct TrackingStats {
  long started = 0;     // tracks started
  long ended = 0;       // tracks ended (no skeleton for longer than track_max_coast, or a reset)
  long associated = 0;  // sensor skeletons given to a track
  long rejected = 0;    // sensor skeletons no track took and that started none (yet)
  long ambiguous = 0;   // of those, skeletons of one NiTE user over two people (taken as guessed)
  long duplicates = 0;  // candidates refused for lying within the gate of a live track
  long over_capacity = 0;  // candidates refused because max_tracks were alive
};

class PersonFusion {
 public:
  // Throws std::invalid_argument when params are not usable.
  explicit PersonFusion(const FusionParams& params);

  // Fuses one instant. `frames` holds one entry per sensor (present false for a sensor absent
  // from this instant). Returns one estimate per live track, valid or not (an invalid one may
  // still carry warnings about the input).
  std::vector<PersonEstimate> process(double stamp, const std::vector<SensorFrame>& frames);

  // Every parameter may change; a new method or window restarts the engines (the trellis and
  // filters depend on them), anything else is applied in place. Throws std::invalid_argument
  // (and keeps the old parameters) when params are not usable.
  void setParams(const FusionParams& params);
  const FusionParams& params() const { return params_; }
  // Ends every track (their ids are not reused).
  void reset();

  struct Track {
    int id = 0;
    std::unique_ptr<FusionEngine> engine;
    BodyAnchors anchors;     // where the person was last: the fused estimate, else the sensors'
    bool has_estimate = false;
    Skeleton estimate;       // the last valid fused estimate
    double last_seen = 0.0;  // stamp of the last frame with a sensor skeleton of this person
    std::vector<int> user_of_sensor;  // per sensor, its label of this person (0: none yet)
  };
  const std::vector<Track>& tracks() const { return tracks_; }
  const TrackingStats& trackingStats() const { return stats_; }
  // The engines' counts summed over every track, ended ones included.
  FusionStats engineStats() const;

 private:
  // Which track takes a sensor's user this frame.
  struct Claim {
    int track = -1;          // index into tracks_; -1: none (it may start a track)
    bool ambiguous = false;  // one NiTE user over two people (see associate())
  };
  // Per sensor, per user: the track that takes the user's skeleton this frame.
  void associate(const std::vector<SensorFrame>& frames, std::vector<std::vector<Claim>>* claims);
  void startTracks(double stamp, const std::vector<SensorFrame>& frames,
                   std::vector<std::vector<Claim>>* claims);
  // Whether a user's mask covers most of where `other`'s body would show beside `own`'s (the
  // tracks' last estimates rendered into the sensor): one NiTE user over two people.
  bool maskCoversOtherPerson(const PinholeCamera& camera, const BinaryMask& mask, const Track& own,
                             const Track& other);
  // How many sensors must agree for a track to start at `place`: a majority of those whose
  // image and range hold it (a sensor without intrinsics: the Xtion's field of view assumed).
  int sensorsRequired(const std::vector<SensorFrame>& frames, const Eigen::Vector3d& place) const;
  // What track `track` is given of sensor `sensor`'s frame.
  void inputFor(int track, const SensorFrame& frame, int sensor,
                const std::vector<Claim>& claims, SensorInput* input);
  void endTrack(size_t index);

  FusionParams params_;
  std::vector<Track> tracks_;
  TrackStarter starter_;
  int next_track_id_ = 1;
  bool has_last_stamp_ = false;
  double last_stamp_ = 0.0;
  TrackingStats stats_;
  FusionStats ended_engine_stats_;  // of the tracks that ended

  // Per-frame scratch.
  std::vector<std::vector<Claim>> claims_;
  std::array<bool, kJointCount> tracked_clearly_{};  // of the track being given its inputs
  std::vector<BinaryMask> everyone_;  // per sensor, everybody's pixels
  SilhouetteRenderer renderer_;
  BinaryMask own_silhouette_, other_silhouette_;
  std::vector<SensorInput> inputs_;
};

// The union of the masks of every user of a sensor's frame, at the first mask's size (masks of
// another size are left out); empty when none has one or the sensor is absent.
void everyonesPixels(const SensorFrame& frame, BinaryMask* everyone);

// The captures of one grouped instant spread over `sensor_count` slots by sensor index
// (Group: core::FrameGrouper<SensorFrame>::Group); absent sensors stay absent. The frames are
// moved out of the group (a mask is tens of kilobytes, three to sixteen of them a frame).
template <typename Group>
std::vector<SensorFrame> sensorFramesOf(Group&& group, int sensor_count) {
  std::vector<SensorFrame> frames(sensor_count);
  for (auto& member : group.members) frames[member.first] = std::move(member.second);
  return frames;
}

}  // namespace skeleton_fusion::core
