#include "skeleton_fusion/sim/nite_error_model.h"
#include "skeleton_fusion/config/yaml_checks.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace skeleton_fusion::sim {

using core::Skeleton;

namespace {

struct ParamField {
  const char* key;
  double NiteErrorParams::*field;
  double min, max;
};

const std::vector<ParamField>& paramFields() {
  static const std::vector<ParamField> fields = {
      {"jitter_at_2m", &NiteErrorParams::jitter_at_2m, 0.0, 1.0},
      {"jitter_axial_ratio", &NiteErrorParams::jitter_axial_ratio, 0.0, 10.0},
      {"jitter_correlation", &NiteErrorParams::jitter_correlation, 0.0, 0.999},
      {"jitter_time_constant", &NiteErrorParams::jitter_time_constant, 0.0, 10.0},
      {"outlier_probability", &NiteErrorParams::outlier_probability, 0.0, 1.0},
      {"outlier_range", &NiteErrorParams::outlier_range, 0.0, 5.0},
      {"bias_hip_out", &NiteErrorParams::bias_hip_out, -0.5, 0.5},
      {"bias_hip_forward", &NiteErrorParams::bias_hip_forward, -0.5, 0.5},
      {"bias_hip_up", &NiteErrorParams::bias_hip_up, -0.5, 0.5},
      {"bias_shoulder_out", &NiteErrorParams::bias_shoulder_out, -0.5, 0.5},
      {"bias_shoulder_forward", &NiteErrorParams::bias_shoulder_forward, -0.5, 0.5},
      {"bias_shoulder_up", &NiteErrorParams::bias_shoulder_up, -0.5, 0.5},
      {"bias_common_std", &NiteErrorParams::bias_common_std, 0.0, 0.5},
      {"bias_sensor_std", &NiteErrorParams::bias_sensor_std, 0.0, 0.5},
      {"bias_other_joints_ratio", &NiteErrorParams::bias_other_joints_ratio, 0.0, 10.0},
      {"burst_rate", &NiteErrorParams::burst_rate, 0.0, 100.0},
      {"burst_min_duration", &NiteErrorParams::burst_min_duration, 0.0, 10.0},
      {"burst_max_duration", &NiteErrorParams::burst_max_duration, 0.0, 10.0},
      {"burst_offset", &NiteErrorParams::burst_offset, 0.0, 5.0},
      {"occlusion_margin", &NiteErrorParams::occlusion_margin, 0.0, 2.0},
      {"hidden_stick_weight", &NiteErrorParams::hidden_stick_weight, 0.0, 1.0},
      {"hidden_collapse_weight", &NiteErrorParams::hidden_collapse_weight, 0.0, 1.0},
      {"hidden_drift", &NiteErrorParams::hidden_drift, 0.0, 1.0},
      {"hidden_confidence", &NiteErrorParams::hidden_confidence, 0.0, 1.0},
      {"mirror_facing_angle", &NiteErrorParams::mirror_facing_angle, 0.0, 180.0},
      {"mirror_probability", &NiteErrorParams::mirror_probability, 0.0, 1.0},
      {"side_view_band", &NiteErrorParams::side_view_band, 0.0, 90.0},
      {"collapse_confidence", &NiteErrorParams::collapse_confidence, 0.0, 1.0},
      {"reacquire_delay", &NiteErrorParams::reacquire_delay, 0.0, 60.0},
      {"detection_delay", &NiteErrorParams::detection_delay, 0.0, 60.0},
      {"occlusion_lost_fraction", &NiteErrorParams::occlusion_lost_fraction, 0.0, 1.0},
      {"occlusion_lost_time", &NiteErrorParams::occlusion_lost_time, 0.0, 60.0},
      {"merge_distance", &NiteErrorParams::merge_distance, 0.0, 2.0},
      {"merge_rate", &NiteErrorParams::merge_rate, 0.0, 100.0},
      {"merge_mean_duration", &NiteErrorParams::merge_mean_duration, 0.01, 600.0},
      {"merge_blend", &NiteErrorParams::merge_blend, 0.0, 1.0},
      {"clock_offset_max", &NiteErrorParams::clock_offset_max, 0.0, 10.0},
      {"stamp_jitter", &NiteErrorParams::stamp_jitter, 0.0, 1.0},
      {"depth_noise_at_2m", &NiteErrorParams::depth_noise_at_2m, 0.0, 1.0},
      {"edge_flip_probability", &NiteErrorParams::edge_flip_probability, 0.0, 1.0},
  };
  return fields;
}

Eigen::Vector3d gaussianVector(std::mt19937* random, double sigma) {
  std::normal_distribution<double> normal(0.0, sigma);
  return {normal(*random), normal(*random), normal(*random)};
}

bool isHipOrShoulder(int joint) {
  return joint == core::kLeftHip || joint == core::kRightHip || joint == core::kLeftShoulder ||
         joint == core::kRightShoulder;
}

// Hands and feet: the joints NiTE's bursts of outliers hit.
bool isExtremity(int joint) {
  return joint == core::kLeftHand || joint == core::kRightHand || joint == core::kLeftFoot ||
         joint == core::kRightFoot;
}

bool isLimbJoint(int joint) {
  return isExtremity(joint) || joint == core::kLeftElbow || joint == core::kRightElbow ||
         joint == core::kLeftKnee || joint == core::kRightKnee;
}

// +1 for a left joint or a central one, -1 for a right one: "out" is away from the mid-line.
double outwardSign(int joint) {
  return joint == core::kRightShoulder || joint == core::kRightElbow ||
                 joint == core::kRightHand || joint == core::kRightHip ||
                 joint == core::kRightKnee || joint == core::kRightFoot
             ? -1.0
             : 1.0;
}

// Each joint's random offset (out, forward, up) with per-axis std `sigma` at the hips and
// shoulders and sigma * other_ratio elsewhere.
std::array<Eigen::Vector3d, core::kJointCount> randomBias(std::mt19937* random, double sigma,
                                                          double other_ratio) {
  std::normal_distribution<double> standard(0.0, 1.0);
  std::array<Eigen::Vector3d, core::kJointCount> bias;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    const double scale = isHipOrShoulder(joint) ? sigma : sigma * other_ratio;
    const double out = standard(*random), forward = standard(*random), up = standard(*random);
    bias[joint] = scale * Eigen::Vector3d(out, forward, up);
  }
  return bias;
}

}  // namespace

std::string NiteErrorParams::validationError() const {
  for (const ParamField& field : paramFields()) {
    const double value = this->*field.field;
    if (!(value >= field.min && value <= field.max)) {
      std::ostringstream error;
      error << field.key << " = " << value << " is outside " << field.min << ".." << field.max;
      return error.str();
    }
  }
  if (burst_min_duration > burst_max_duration) {
    std::ostringstream error;
    error << "burst_min_duration = " << burst_min_duration << " is above burst_max_duration = "
          << burst_max_duration;
    return error.str();
  }
  return "";
}

NiteErrorParams parseNiteErrorParams(const std::string& yaml_text, const std::string& source) {
  NiteErrorParams params;
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw std::runtime_error(source + ": not valid YAML: " + error.what());
  }
  if (root.IsNull()) return params;
  if (!root.IsMap()) throw std::runtime_error(source + ": must be a map of parameters");
  if (const auto duplicate = findDuplicateKey(root)) throw std::runtime_error(source + ": " + describe(*duplicate));
  bool correlation_given = false;
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    const ParamField* match = nullptr;
    for (const ParamField& field : paramFields()) {
      if (key == field.key) match = &field;
    }
    if (match == nullptr) {
      throw std::runtime_error(source + ": line " + std::to_string(entry.first.Mark().line + 1) +
                               ": unknown key '" + key + "'");
    }
    try {
      params.*(match->field) = entry.second.as<double>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(source + ": line " + std::to_string(entry.second.Mark().line + 1) +
                               ": " + key + " is not a number");
    }
    correlation_given = correlation_given || key == "jitter_correlation";
  }
  if (correlation_given && params.jitter_time_constant > 0.0) {
    throw std::runtime_error(source + ": jitter_correlation and jitter_time_constant = " +
                             std::to_string(params.jitter_time_constant) +
                             " s both set the jitter's correlation: give one of them");
  }
  const std::string error = params.validationError();
  if (!error.empty()) throw std::runtime_error(source + ": " + error);
  return params;
}

NiteErrorParams loadNiteErrorParams(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot be read");
  std::stringstream text;
  text << file.rdbuf();
  return parseNiteErrorParams(text.str(), path);
}

NiteErrorModel::NiteErrorModel(const NiteErrorParams& params, const core::PinholeCamera& camera,
                               double min_range, double max_range, unsigned seed,
                               unsigned run_seed)
    : params_(params), camera_(camera), min_range_(min_range), max_range_(max_range), seed_(seed),
      random_(seed) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument("NiteErrorModel: " + error);
  std::uniform_real_distribution<double> offset(-params.clock_offset_max, params.clock_offset_max);
  clock_offset_ = offset(random_);

  // The bias: fixed part, the part common to the run's sensors, this sensor's own part.
  std::seed_seq common_seed{run_seed, 0xb1a5u};
  std::seed_seq own_seed{seed, 0xb1a5u, 1u};
  std::mt19937 common_random(common_seed), own_random(own_seed);
  const auto common = randomBias(&common_random, params.bias_common_std, params.bias_other_joints_ratio);
  const auto own = randomBias(&own_random, params.bias_sensor_std, params.bias_other_joints_ratio);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    bias_[joint] = common[joint] + own[joint];
    const bool hip = joint == core::kLeftHip || joint == core::kRightHip;
    const bool shoulder = joint == core::kLeftShoulder || joint == core::kRightShoulder;
    if (hip) bias_[joint] += Eigen::Vector3d(params.bias_hip_out, params.bias_hip_forward, params.bias_hip_up);
    if (shoulder) {
      bias_[joint] += Eigen::Vector3d(params.bias_shoulder_out, params.bias_shoulder_forward,
                                      params.bias_shoulder_up);
    }
  }
  std::seed_seq merge_seed{seed, 0x3e26eu};
  merge_random_.seed(merge_seed);
}

NiteErrorModel::PersonTrack& NiteErrorModel::track(int person) {
  if (person < 0) throw std::invalid_argument("NiteErrorModel: person " + std::to_string(person));
  while (static_cast<int>(tracks_.size()) <= person) {
    const unsigned index = static_cast<unsigned>(tracks_.size());
    PersonTrack fresh;
    fresh.jitter.fill(Eigen::Vector3d::Zero());
    fresh.drift.fill(Eigen::Vector3d::Zero());
    std::seed_seq own_seed{seed_, 0x9e250u, index};
    fresh.own_random.seed(own_seed);
    // Person 0's burst stream is the one a single person's tracker always had.
    if (index == 0) {
      std::seed_seq burst_seed{seed_, 0xb0257u};
      fresh.burst_random.seed(burst_seed);
    } else {
      std::seed_seq burst_seed{seed_, 0xb0257u, index};
      fresh.burst_random.seed(burst_seed);
    }
    fresh.burst_end.fill(-std::numeric_limits<double>::infinity());
    fresh.burst_shift.fill(Eigen::Vector3d::Zero());
    tracks_.push_back(std::move(fresh));
  }
  return tracks_[person];
}

std::mt19937& NiteErrorModel::randomOf(int person) {
  return person == 0 ? random_ : track(person).own_random;
}

uint16_t NiteErrorModel::userId(int person) const {
  return person >= 0 && person < static_cast<int>(tracks_.size()) && tracks_[person].present
             ? tracks_[person].user_id
             : 0;
}

uint16_t NiteErrorModel::newUserId() {
  // 1..255 (the user map is 8-bit), cycling, skipping the ids of the people present.
  for (int attempt = 0; attempt < 255; ++attempt) {
    const uint16_t id = next_user_id_;
    next_user_id_ = next_user_id_ >= 255 ? 1 : next_user_id_ + 1;
    bool in_use = false;
    for (const PersonTrack& other : tracks_) in_use = in_use || (other.present && other.user_id == id);
    if (!in_use) return id;
  }
  throw std::logic_error("NiteErrorModel: no free user id");
}

bool NiteErrorModel::inBurst(int joint, double t) const {
  return !tracks_.empty() && t < tracks_[0].burst_end[joint];
}

std::array<Eigen::Vector3d, core::kJointCount> NiteErrorModel::cameraBias(
    const Skeleton& truth) const {
  // Body frame of the truth: forward from core::facingDirection (shoulders and hips), up z.
  Eigen::Vector3d forward = core::facingDirection(truth);
  if (forward.norm() < 1e-9) forward = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d left = up.cross(forward);
  const Eigen::Matrix3d to_camera = camera_.worldToCamera().linear();
  std::array<Eigen::Vector3d, core::kJointCount> result;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    const Eigen::Vector3d& b = bias_[joint];
    result[joint] = to_camera * (outwardSign(joint) * b.x() * left + b.y() * forward + b.z() * up);
  }
  return result;
}

void NiteErrorModel::updateBursts(PersonTrack* track, double t, double dt) {
  if (params_.burst_rate <= 0.0 || dt <= 0.0) return;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> standard(0.0, 1.0);
  std::mt19937& random = track->burst_random;
  const double onset = 1.0 - std::exp(-params_.burst_rate * dt);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    if (!isExtremity(joint) || t < track->burst_end[joint]) continue;
    if (unit(random) >= onset) continue;
    const double duration = params_.burst_min_duration +
                            unit(random) * (params_.burst_max_duration - params_.burst_min_duration);
    track->burst_end[joint] = t + duration;
    Eigen::Vector3d direction(standard(random), standard(random), standard(random));
    if (direction.norm() < 1e-12) direction = Eigen::Vector3d::UnitX();
    const double length = params_.burst_offset * (0.5 + 0.5 * unit(random));
    track->burst_shift[joint] = length * direction.normalized();
  }
}

double NiteErrorModel::stamp(double t) {
  std::normal_distribution<double> jitter(0.0, params_.stamp_jitter);
  return t + clock_offset_ + (params_.stamp_jitter > 0.0 ? jitter(random_) : 0.0);
}

bool NiteErrorModel::torsoInView(const Skeleton& truth) const {
  const Eigen::Vector3d torso = camera_.toCamera(truth.positions[core::kTorso]);
  if (torso.z() < min_range_ || torso.z() > max_range_) return false;
  const Eigen::Vector2d pixel = camera_.projectCameraPoint(torso);
  const core::CameraIntrinsics& k = camera_.intrinsics();
  return pixel.x() >= 0.0 && pixel.x() <= k.width - 1 && pixel.y() >= 0.0 &&
         pixel.y() <= k.height - 1;
}

void NiteErrorModel::startMerges(double dt, const std::vector<PersonView>& people) {
  // Merges in progress end when the two move apart, or at the rate 1 / merge_mean_duration.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto torsoDistance = [&people](int a, int b) {
    return (people[a].truth.positions[core::kTorso] - people[b].truth.positions[core::kTorso]).norm();
  };
  std::vector<int> view_of(tracks_.size(), -1);
  for (size_t i = 0; i < people.size(); ++i) view_of[people[i].person] = static_cast<int>(i);
  for (size_t p = 0; p < tracks_.size(); ++p) {
    PersonTrack& dominant = tracks_[p];
    if (dominant.merged_with < 0) continue;
    const int a = view_of[p], b = view_of[dominant.merged_with];
    const bool apart = a < 0 || b < 0 || torsoDistance(a, b) >= params_.merge_distance ||
                       !torsoInView(people[a].truth) || !torsoInView(people[b].truth);
    if (apart || unit(merge_random_) < 1.0 - std::exp(-dt / params_.merge_mean_duration)) {
      if (b >= 0) tracks_[dominant.merged_with].merged_into = -1;
      dominant.merged_with = -1;
    }
  }
  if (params_.merge_rate <= 0.0 || dt <= 0.0) return;
  const double onset = 1.0 - std::exp(-params_.merge_rate * dt);
  for (size_t a = 0; a < people.size(); ++a) {
    for (size_t b = a + 1; b < people.size(); ++b) {
      PersonTrack& first = tracks_[people[a].person];
      PersonTrack& second = tracks_[people[b].person];
      const bool free = first.merged_with < 0 && first.merged_into < 0 && second.merged_with < 0 &&
                        second.merged_into < 0;
      if (!free || torsoDistance(a, b) >= params_.merge_distance) continue;
      if (!torsoInView(people[a].truth) || !torsoInView(people[b].truth)) continue;
      if (unit(merge_random_) >= onset) continue;
      // The user that stays: a tracked one before one not yet tracked, else the more visible.
      const bool first_stays = first.tracked != second.tracked
                                   ? first.tracked
                                   : people[a].visible_pixels >= people[b].visible_pixels;
      const int stays = first_stays ? people[a].person : people[b].person;
      const int absorbed = first_stays ? people[b].person : people[a].person;
      tracks_[stays].merged_with = absorbed;
      tracks_[absorbed].merged_into = stays;
    }
  }
}

void NiteErrorModel::updateTracking(double t, const PersonView& view) {
  PersonTrack& person = tracks_[view.person];
  // Lost out of view, when merged into another user, or when mostly hidden for a while.
  const bool occluded = view.visible_fraction < params_.occlusion_lost_fraction;
  if (occluded && !person.occluded) person.occluded_since = t;
  person.occluded = occluded;
  const bool lost = !torsoInView(view.truth) || person.merged_into >= 0 ||
                    (occluded && t - person.occluded_since >= params_.occlusion_lost_time);
  if (lost) {
    if (person.tracked) {
      person.user_id = newUserId();
      person.delay = params_.reacquire_delay;
    }
    person.tracked = false;
    person.trackable = false;
    return;
  }
  if (occluded && !person.tracked) {  // too little of them to be found
    person.trackable = false;
    return;
  }
  if (!person.trackable) {
    person.trackable = true;
    person.trackable_since = t;
  }
  if (!person.tracked && t - person.trackable_since >= person.delay) person.tracked = true;
}

NiteFrame NiteErrorModel::observe(double t, const std::vector<PersonView>& people,
                                  const DepthImage& depth) {
  const double dt = has_frame_ ? t - last_frame_time_ : 0.0;
  has_frame_ = true;
  last_frame_time_ = t;
  // People who left: their users end.
  std::vector<bool> here(tracks_.size(), false);
  for (const PersonView& view : people) {
    track(view.person);
    here.resize(tracks_.size(), false);
    if (here[view.person]) {
      throw std::invalid_argument("NiteErrorModel: person " + std::to_string(view.person) +
                                  " given twice in one frame");
    }
    here[view.person] = true;
  }
  for (size_t p = 0; p < tracks_.size(); ++p) {
    PersonTrack& gone = tracks_[p];
    if (here[p] || !gone.present) continue;
    if (gone.merged_with >= 0) tracks_[gone.merged_with].merged_into = -1;
    if (gone.merged_into >= 0) tracks_[gone.merged_into].merged_with = -1;
    gone.present = gone.tracked = gone.trackable = gone.occluded = false;
    gone.merged_with = gone.merged_into = -1;
    gone.user_id = 0;
  }
  // Newcomers get the sensor's next ids, the nearest first.
  std::vector<const PersonView*> newcomers;
  for (const PersonView& view : people) {
    if (!tracks_[view.person].present) newcomers.push_back(&view);
  }
  std::stable_sort(newcomers.begin(), newcomers.end(), [this](const PersonView* a, const PersonView* b) {
    return camera_.toCamera(a->truth.positions[core::kTorso]).z() <
           camera_.toCamera(b->truth.positions[core::kTorso]).z();
  });
  for (const PersonView* view : newcomers) {
    PersonTrack& person = tracks_[view->person];
    person.present = true;
    person.user_id = newUserId();
    person.delay = view->present_from_start ? 0.0 : params_.detection_delay;
  }

  startMerges(dt, people);
  for (const PersonView& view : people) updateTracking(t, view);

  NiteFrame frame;
  for (const PersonView& view : people) {
    const PersonTrack& person = tracks_[view.person];
    frame.labels.push_back(person.merged_into >= 0 ? tracks_[person.merged_into].user_id : person.user_id);
  }
  for (const PersonView& view : people) {
    if (!tracks_[view.person].tracked) continue;
    const int other = tracks_[view.person].merged_with;
    const PersonView* merged = nullptr;
    for (const PersonView& candidate : people) {
      if (candidate.person == other) merged = &candidate;
    }
    Skeleton truth = view.truth;
    if (merged != nullptr) {
      // One skeleton for two people: the one who stays pulled towards the other.
      for (int joint = 0; joint < core::kJointCount; ++joint) {
        truth.positions[joint] += params_.merge_blend * (merged->truth.positions[joint] - truth.positions[joint]);
      }
    }
    NiteOutput output = measure(t, view.person, truth, depth);
    output.merged_person = merged != nullptr ? other : -1;
    frame.users.push_back(output);
  }
  std::sort(frame.users.begin(), frame.users.end(),
            [](const NiteOutput& a, const NiteOutput& b) { return a.user_id < b.user_id; });
  return frame;
}

NiteOutput NiteErrorModel::observe(double t, const Skeleton& truth, const DepthImage& depth) {
  PersonView view;
  view.truth = truth;
  const NiteFrame frame = observe(t, std::vector<PersonView>{view}, depth);
  if (!frame.users.empty()) return frame.users.front();
  NiteOutput untracked;
  untracked.user_id = frame.labels.front();
  return untracked;
}

NiteOutput NiteErrorModel::measure(double t, int person_index, const Skeleton& truth,
                                   const DepthImage& depth) {
  PersonTrack& person = tracks_[person_index];
  std::mt19937& random = randomOf(person_index);
  NiteOutput output;
  output.tracked = true;
  output.user_id = person.user_id;
  output.person = person_index;
  // Time since this person's previous tracked frame: the AR(1) coefficient and burst onsets.
  const double dt = person.observed ? t - person.last_time : 0.0;
  const bool first_tracked_frame = !person.observed;
  person.observed = true;
  person.last_time = t;
  updateBursts(&person, t, dt);

  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> symmetric(-1.0, 1.0);
  const core::CameraIntrinsics& k = camera_.intrinsics();

  // Which joints this sensor cannot see: outside the image, or behind a nearer surface (the
  // body itself or another person).
  Skeleton camera_truth;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    camera_truth.positions[joint] = camera_.toCamera(truth.positions[joint]);
    camera_truth.confidences[joint] = 1.0;
    const Eigen::Vector3d& p = camera_truth.positions[joint];
    bool hidden = true;
    if (p.z() > 0.0) {
      const Eigen::Vector2d pixel = camera_.projectCameraPoint(p);
      const int u = static_cast<int>(std::lround(pixel.x()));
      const int v = static_cast<int>(std::lround(pixel.y()));
      if (u >= 0 && u < k.width && v >= 0 && v < k.height) {
        const float surface = depth.at(u, v);
        hidden = surface > 0.0f && surface < p.z() - params_.occlusion_margin;
      }
    }
    output.hidden[joint] = hidden;
  }

  // NiTE's joint centres: the truth moved by this sensor's bias.
  Skeleton biased = camera_truth;
  const auto bias = cameraBias(truth);
  for (int joint = 0; joint < core::kJointCount; ++joint) biased.positions[joint] += bias[joint];

  // Hidden joints stick towards the nearest visible joint and drift; a hidden limb joint then
  // folds towards the torso.
  Skeleton measured = biased;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    if (!output.hidden[joint]) {
      person.drift[joint].setZero();
      continue;
    }
    int nearest = -1;
    double nearest_distance = 1e18;
    for (int other = 0; other < core::kJointCount; ++other) {
      if (other == joint || output.hidden[other]) continue;
      const double distance = (camera_truth.positions[other] - camera_truth.positions[joint]).norm();
      if (distance < nearest_distance) {
        nearest_distance = distance;
        nearest = other;
      }
    }
    person.drift[joint] += gaussianVector(&random, params_.hidden_drift);
    Eigen::Vector3d estimate = biased.positions[joint];
    if (nearest >= 0) {
      estimate += params_.hidden_stick_weight * (biased.positions[nearest] - estimate);
    }
    if (isLimbJoint(joint) && params_.hidden_collapse_weight > 0.0) {
      estimate += params_.hidden_collapse_weight * (biased.positions[core::kTorso] - estimate);
    }
    measured.positions[joint] = estimate + person.drift[joint];
    measured.confidences[joint] = params_.hidden_confidence;
  }

  // Orientation of the torso to this sensor, horizontally.
  Eigen::Vector3d facing = (truth.positions[core::kLeftShoulder] -
                            truth.positions[core::kRightShoulder]).cross(Eigen::Vector3d::UnitZ());
  Eigen::Vector3d to_sensor = camera_.position() - truth.positions[core::kTorso];
  facing.z() = 0.0;
  to_sensor.z() = 0.0;
  double angle = 0.0;
  if (facing.norm() > 1e-9 && to_sensor.norm() > 1e-9) {
    angle = std::acos(std::max(-1.0, std::min(1.0, facing.normalized().dot(to_sensor.normalized())))) *
            180.0 / M_PI;
  }

  // Seen from the side, the far leg collapses onto the near one.
  if (std::abs(angle - 90.0) < params_.side_view_band) {
    const bool left_is_near = camera_truth.positions[core::kLeftHip].z() <
                              camera_truth.positions[core::kRightHip].z();
    const int near_knee = left_is_near ? core::kLeftKnee : core::kRightKnee;
    const int near_foot = left_is_near ? core::kLeftFoot : core::kRightFoot;
    const int far_knee = left_is_near ? core::kRightKnee : core::kLeftKnee;
    const int far_foot = left_is_near ? core::kRightFoot : core::kLeftFoot;
    measured.positions[far_knee] = measured.positions[near_knee];
    measured.positions[far_foot] = measured.positions[near_foot];
    measured.confidences[far_knee] = params_.collapse_confidence;
    measured.confidences[far_foot] = params_.collapse_confidence;
  }

  // Turned away: NiTE assumes a frontal user and may swap left and right, decided once each
  // time the person turns away from this sensor.
  const bool turned_away = angle > params_.mirror_facing_angle;
  if (turned_away && !person.turned_away) person.mirroring = unit(random) < params_.mirror_probability;
  person.turned_away = turned_away;
  if (turned_away && person.mirroring) {
    measured = core::mirrored(measured);
    output.mirrored = true;
  }

  // Jitter (AR(1), stationary std growing with depth^2, axial_ratio times larger along the
  // optical axis), outliers, bursts. With a time constant the first frame draws from the
  // stationary distribution.
  double rho = params_.jitter_correlation;
  if (params_.jitter_time_constant > 0.0) {
    rho = first_tracked_frame ? 0.0 : std::exp(-std::max(0.0, dt) / params_.jitter_time_constant);
  }
  const double innovation = std::sqrt(1.0 - rho * rho);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    const double z = std::max(0.1, measured.positions[joint].z());
    const double sigma = params_.jitter_at_2m * (z / 2.0) * (z / 2.0);
    Eigen::Vector3d step = gaussianVector(&random, sigma);
    step.z() *= params_.jitter_axial_ratio;
    person.jitter[joint] = rho * person.jitter[joint] + innovation * step;
    measured.positions[joint] += person.jitter[joint];
    if (unit(random) < params_.outlier_probability) {
      measured.positions[joint] += params_.outlier_range *
                                   Eigen::Vector3d(symmetric(random), symmetric(random), symmetric(random));
    }
    if (t < person.burst_end[joint]) measured.positions[joint] += person.burst_shift[joint];
  }
  output.skeleton = measured;
  return output;
}

}  // namespace skeleton_fusion::sim
