#include "skeleton_fusion/core/person_fusion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>

namespace skeleton_fusion::core {

namespace {

// m; NiTE tracks people between about 0.5 and 4.5 m from the sensor (Kinect v1 / Xtion class).
constexpr double kNearestTracked = 0.5;
constexpr double kFarthestTracked = 4.5;

// A user's mask that covers more than this share of where another track's body would show
// (and its own would not) holds both people: NiTE merged them.
constexpr double kMergedShare = 0.5;
constexpr int kLeastEvidencePixels = 30;
// An ambiguous skeleton's joints count as NiTE's inferred ones (below kTrackedConfidence).
constexpr double kMergedConfidence = 0.5;

// tan of half the horizontal and vertical field of view of the Xtion (58 x 45 degrees), the
// narrowest of the depth sensors in use (Kinect v2 70 x 60, Azure Kinect NFOV 75 x 65).
constexpr double kNarrowestHalfFovTan[2] = {0.5543, 0.4142};

// OpenCV's view of a mask's pixels (no copy).
cv::Mat pixelsOf(const BinaryMask& mask) {
  return cv::Mat(mask.height, mask.width, CV_8UC1, const_cast<uint8_t*>(mask.pixels.data()));
}

}  // namespace

PersonFusion::PersonFusion(const FusionParams& params) : params_(params), starter_(params.tracking) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument(error);
}

std::vector<PersonEstimate> PersonFusion::process(double stamp,
                                                  const std::vector<SensorFrame>& frames) {
  // A stamp far back is a bag looping or a clock reset: the people are not where they were.
  if (has_last_stamp_ && stamp < last_stamp_ - params_.max_jump_back) reset();
  if (!has_last_stamp_ || stamp > last_stamp_) last_stamp_ = stamp;
  has_last_stamp_ = true;

  for (Track& track : tracks_) track.user_of_sensor.resize(frames.size(), 0);
  everyone_.resize(frames.size());
  for (size_t s = 0; s < frames.size(); ++s) everyonesPixels(frames[s], &everyone_[s]);
  associate(frames, &claims_);
  startTracks(stamp, frames, &claims_);

  std::vector<PersonEstimate> estimates;
  estimates.reserve(tracks_.size());
  inputs_.resize(frames.size());
  for (size_t t = 0; t < tracks_.size(); ++t) {
    Track& track = tracks_[t];
    std::vector<UnclaimedSkeleton> seen;  // this frame's skeletons of the person
    // The joints some clear (not ambiguous) skeleton of this person tracks this frame.
    tracked_clearly_.fill(false);
    for (size_t s = 0; s < frames.size(); ++s) {
      for (size_t u = 0; u < claims_[s].size(); ++u) {
        if (claims_[s][u].track != static_cast<int>(t) || claims_[s][u].ambiguous) continue;
        const Skeleton& skeleton = frames[s].users[u].skeleton;
        for (int j = 0; j < kJointCount; ++j)
          tracked_clearly_[j] = tracked_clearly_[j] || skeleton.confidences[j] >= kTrackedConfidence;
      }
    }
    for (size_t s = 0; s < frames.size(); ++s) {
      inputFor(static_cast<int>(t), frames[s], static_cast<int>(s), claims_[s], &inputs_[s]);
      if (inputs_[s].has_skeleton) seen.push_back({static_cast<int>(s), 0, bodyAnchors(inputs_[s].skeleton)});
    }
    PersonEstimate estimate{track.id, track.engine->process(stamp, inputs_)};
    if (!seen.empty()) track.last_seen = std::max(track.last_seen, stamp);
    if (estimate.output.valid) {
      track.anchors = bodyAnchors(estimate.output.skeleton);
      track.estimate = estimate.output.skeleton;
      track.has_estimate = true;
    } else if (!seen.empty()) {
      track.anchors = meanAnchors(seen);
    }
    estimates.push_back(std::move(estimate));
  }

  // Tracks nobody has seen for too long end; their last estimate is not returned.
  for (size_t t = tracks_.size(); t-- > 0;) {
    if (stamp - tracks_[t].last_seen > params_.tracking.track_max_coast) {
      estimates.erase(estimates.begin() + t);
      endTrack(t);
    }
  }
  return estimates;
}

void PersonFusion::associate(const std::vector<SensorFrame>& frames,
                             std::vector<std::vector<Claim>>* claims) {
  std::vector<BodyAnchors> track_anchors;
  for (const Track& track : tracks_) track_anchors.push_back(track.anchors);
  claims->resize(frames.size());
  std::vector<BodyAnchors> skeletons;
  std::vector<int> skeleton_user;
  for (size_t s = 0; s < frames.size(); ++s) {
    std::vector<Claim>& claim = (*claims)[s];
    claim.assign(frames[s].present ? frames[s].users.size() : 0, Claim());
    skeletons.clear();
    skeleton_user.clear();
    for (size_t u = 0; u < claim.size(); ++u) {
      if (!frames[s].users[u].has_skeleton) continue;
      skeletons.push_back(bodyAnchors(frames[s].users[u].skeleton));
      skeleton_user.push_back(static_cast<int>(u));
    }
    const std::vector<int> track_of =
        associateSkeletons(track_anchors, skeletons, params_.tracking.association_gate);
    // NiTE may take two people close together for one user: one label over both, its skeleton
    // pulled between them, while this sensor gives the other person no user of their own. Such
    // a skeleton is ambiguous: its track takes it as guessed joints (NiTE's inferred
    // confidence), without its mask, and it starts no track.
    std::vector<bool> track_served(tracks_.size(), false);
    for (int track : track_of)
      if (track >= 0) track_served[track] = true;
    const double gate = params_.tracking.association_gate;
    for (size_t k = 0; k < track_of.size(); ++k) {
      Claim& taken = claim[skeleton_user[k]];
      taken.track = track_of[k];
      const int taken_by = taken.track;
      if (taken_by < 0) continue;
      for (size_t other = 0; other < tracks_.size(); ++other) {
        if (static_cast<int>(other) == taken_by || track_served[other]) continue;
        const double distance = anchorDistance(skeletons[k], track_anchors[other]);
        if (distance > 2.0 * gate) continue;
        const SensorUser& user = frames[s].users[skeleton_user[k]];
        const bool merged = user.mask.empty()
                                ? distance <= gate
                                : maskCoversOtherPerson(frames[s].camera, user.mask,
                                                        tracks_[taken_by], tracks_[other]);
        if (merged) {
          taken.ambiguous = true;
          break;
        }
      }
      ++(taken.ambiguous ? stats_.ambiguous : stats_.associated);
    }
  }
}

bool PersonFusion::maskCoversOtherPerson(const PinholeCamera& camera, const BinaryMask& mask,
                                         const Track& own, const Track& other) {
  if (!own.has_estimate || !other.has_estimate) return false;
  own_silhouette_ = renderer_.renderMask(own.estimate, camera);
  other_silhouette_ = renderer_.renderMask(other.estimate, camera);
  if (own_silhouette_.width != mask.width || own_silhouette_.height != mask.height) return false;
  // Where the other person would show and this one would not.
  cv::Mat others_own_pixels;
  cv::bitwise_and(pixelsOf(other_silhouette_), 1 - pixelsOf(own_silhouette_), others_own_pixels);
  const int exclusive = cv::countNonZero(others_own_pixels);
  // Too little of them shows beside this person (hidden behind, or far off): no evidence.
  if (exclusive < kLeastEvidencePixels) return false;
  cv::Mat covered;
  cv::bitwise_and(others_own_pixels, pixelsOf(mask), covered);
  return cv::countNonZero(covered) > kMergedShare * exclusive;
}

void PersonFusion::startTracks(double stamp, const std::vector<SensorFrame>& frames,
                               std::vector<std::vector<Claim>>* claims) {
  std::vector<UnclaimedSkeleton> unclaimed;
  for (size_t s = 0; s < frames.size(); ++s) {
    for (size_t u = 0; u < (*claims)[s].size(); ++u) {
      const SensorUser& user = frames[s].users[u];
      if (!user.has_skeleton || (*claims)[s][u].track >= 0) continue;
      unclaimed.push_back({static_cast<int>(s), static_cast<int>(u), bodyAnchors(user.skeleton)});
    }
  }
  if (unclaimed.empty() && starter_.candidateCount() == 0) return;
  const auto started = starter_.update(unclaimed, [&](const Eigen::Vector3d& place) {
    return sensorsRequired(frames, place);
  });
  long claimed = 0;
  for (const std::vector<UnclaimedSkeleton>& group : started) {
    const BodyAnchors anchors = meanAnchors(group);
    // Within the gate of a live track, it is that person seen twice by one sensor (the other
    // skeleton took the track), not a new person.
    bool duplicate = false;
    for (const Track& track : tracks_)
      duplicate |= anchorDistance(anchors, track.anchors) <= params_.tracking.association_gate;
    if (duplicate) {
      ++stats_.duplicates;
      continue;
    }
    if (static_cast<int>(tracks_.size()) >= params_.tracking.max_tracks) {
      ++stats_.over_capacity;
      continue;
    }
    Track track;
    track.id = next_track_id_++;
    track.engine = std::make_unique<FusionEngine>(params_);
    track.anchors = anchors;
    track.last_seen = stamp;
    track.user_of_sensor.assign(frames.size(), 0);
    const int index = static_cast<int>(tracks_.size());
    for (const UnclaimedSkeleton& member : group) (*claims)[member.sensor][member.user].track = index;
    claimed += static_cast<long>(group.size());
    tracks_.push_back(std::move(track));
    ++stats_.started;
  }
  stats_.associated += claimed;
  stats_.rejected += static_cast<long>(unclaimed.size()) - claimed;
}

int PersonFusion::sensorsRequired(const std::vector<SensorFrame>& frames,
                                  const Eigen::Vector3d& place) const {
  if (params_.tracking.min_sensors_to_start > 0) return params_.tracking.min_sensors_to_start;
  int seeing = 0;
  for (const SensorFrame& frame : frames) {
    if (!frame.present) continue;
    const Eigen::Vector3d in_camera = frame.camera.toCamera(place);
    if (in_camera.z() < kNearestTracked || in_camera.z() > kFarthestTracked) continue;
    const CameraIntrinsics& intrinsics = frame.camera.intrinsics();
    if (intrinsics.width <= 0) {
      // A sensor without masks (and camera_info): within the narrowest field of view of the
      // depth sensors in use (the Xtion's), it surely sees the place.
      if (std::abs(in_camera.x()) <= kNarrowestHalfFovTan[0] * in_camera.z() &&
          std::abs(in_camera.y()) <= kNarrowestHalfFovTan[1] * in_camera.z()) {
        ++seeing;
      }
      continue;
    }
    const Eigen::Vector2d pixel = frame.camera.projectCameraPoint(in_camera);
    if (pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() < intrinsics.width && pixel.y() < intrinsics.height) {
      ++seeing;
    }
  }
  return std::max(1, seeing / 2 + 1);
}

void PersonFusion::inputFor(int track_index, const SensorFrame& frame, int sensor,
                            const std::vector<Claim>& claims, SensorInput* input) {
  Track& track = tracks_[track_index];
  input->has_skeleton = false;
  input->mask = BinaryMask();
  input->occluders = BinaryMask();
  input->name = frame.name;
  input->camera = frame.camera;
  if (!frame.present) return;
  // The user of this person in this sensor: the one whose skeleton it took, else the label it
  // had (NiTE may segment a user in frames without a skeleton).
  int mine = -1;
  for (size_t u = 0; u < claims.size(); ++u)
    if (claims[u].track == track_index) mine = static_cast<int>(u);
  if (mine < 0 && track.user_of_sensor[sensor] > 0) {
    for (size_t u = 0; u < frame.users.size(); ++u)
      if (!frame.users[u].has_skeleton && frame.users[u].user_id == track.user_of_sensor[sensor]) {
        mine = static_cast<int>(u);
      }
  }
  if (mine < 0) return;
  const SensorUser& user = frame.users[mine];
  track.user_of_sensor[sensor] = user.user_id;
  if (claims[mine].ambiguous) {
    // Pulled towards the other person, yet often the best there is of this one (a sensor that
    // tells them apart may see this one hidden behind the other): it gives only the joints no
    // clear skeleton tracks, as guessed ones.
    input->has_skeleton = true;
    input->skeleton = user.skeleton;
    for (int j = 0; j < kJointCount; ++j) {
      double& confidence = input->skeleton.confidences[j];
      confidence = tracked_clearly_[j] ? 0.0 : std::min(confidence, kMergedConfidence);
    }
    return;  // its mask holds two people
  }
  input->has_skeleton = claims[mine].track == track_index;
  if (input->has_skeleton) input->skeleton = user.skeleton;
  input->mask = user.mask;
  // The others' pixels: everybody's but this user's (a subset of everybody's).
  const BinaryMask& everyone = everyone_[sensor];
  int masks = 0;
  for (const SensorUser& other : frame.users) masks += other.mask.empty() ? 0 : 1;
  if (masks < 2 || user.mask.empty() || everyone.width != user.mask.width ||
      everyone.height != user.mask.height) {
    return;
  }
  input->occluders = BinaryMask(everyone.width, everyone.height);
  cv::Mat occluders = pixelsOf(input->occluders);
  cv::bitwise_xor(pixelsOf(everyone), pixelsOf(user.mask), occluders);
}

void everyonesPixels(const SensorFrame& frame, BinaryMask* everyone) {
  *everyone = BinaryMask();
  if (!frame.present) return;
  for (const SensorUser& user : frame.users) {
    if (user.mask.empty()) continue;
    if (everyone->empty()) {
      *everyone = user.mask;
    } else if (user.mask.width == everyone->width && user.mask.height == everyone->height) {
      cv::Mat pixels = pixelsOf(*everyone);
      cv::bitwise_or(pixels, pixelsOf(user.mask), pixels);
    }
  }
}

void PersonFusion::endTrack(size_t index) {
  addStats(tracks_[index].engine->stats(), &ended_engine_stats_);
  tracks_.erase(tracks_.begin() + index);
  ++stats_.ended;
}

FusionStats PersonFusion::engineStats() const {
  FusionStats total = ended_engine_stats_;
  for (const Track& track : tracks_) addStats(track.engine->stats(), &total);
  return total;
}

void PersonFusion::setParams(const FusionParams& params) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument(error);
  const bool restart = params.method != params_.method || params.window != params_.window;
  for (Track& track : tracks_) {
    if (restart) {
      addStats(track.engine->stats(), &ended_engine_stats_);
      track.engine = std::make_unique<FusionEngine>(params);
    } else {
      track.engine->setParams(params);
    }
  }
  starter_.setParams(params.tracking);
  params_ = params;
}

void PersonFusion::reset() {
  while (!tracks_.empty()) endTrack(tracks_.size() - 1);
  starter_.reset();
  has_last_stamp_ = false;
}

}  // namespace skeleton_fusion::core
