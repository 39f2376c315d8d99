#include "skeleton_fusion/sim/nite_error_model.h"

#include <yaml-cpp/yaml.h>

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
    : params_(params), camera_(camera), min_range_(min_range), max_range_(max_range),
      random_(seed) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument("NiteErrorModel: " + error);
  std::uniform_real_distribution<double> offset(-params.clock_offset_max, params.clock_offset_max);
  clock_offset_ = offset(random_);
  jitter_.fill(Eigen::Vector3d::Zero());
  drift_.fill(Eigen::Vector3d::Zero());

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

  std::seed_seq burst_seed{seed, 0xb0257u};
  burst_random_.seed(burst_seed);
  burst_end_.fill(-std::numeric_limits<double>::infinity());
  burst_shift_.fill(Eigen::Vector3d::Zero());
}

bool NiteErrorModel::inBurst(int joint, double t) const { return t < burst_end_[joint]; }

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

void NiteErrorModel::updateBursts(double t, double dt) {
  if (params_.burst_rate <= 0.0 || dt <= 0.0) return;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> standard(0.0, 1.0);
  const double onset = 1.0 - std::exp(-params_.burst_rate * dt);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    if (!isExtremity(joint) || inBurst(joint, t)) continue;
    if (unit(burst_random_) >= onset) continue;
    const double duration = params_.burst_min_duration +
                            unit(burst_random_) * (params_.burst_max_duration - params_.burst_min_duration);
    burst_end_[joint] = t + duration;
    Eigen::Vector3d direction(standard(burst_random_), standard(burst_random_), standard(burst_random_));
    if (direction.norm() < 1e-12) direction = Eigen::Vector3d::UnitX();
    const double length = params_.burst_offset * (0.5 + 0.5 * unit(burst_random_));
    burst_shift_[joint] = length * direction.normalized();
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

NiteOutput NiteErrorModel::observe(double t, const Skeleton& truth, const DepthImage& depth) {
  NiteOutput output;
  // Tracking: lost out of view; regained after a delay in view, as a new user.
  const bool in_view = torsoInView(truth);
  if (!in_view) {
    if (tracked_) ++user_id_;
    tracked_ = false;
    in_view_ = false;
    output.user_id = user_id_;
    return output;
  }
  if (!in_view_) {
    in_view_ = true;
    in_view_since_ = t;
  }
  const bool first_sight = !tracked_ && user_id_ == 1;
  if (!tracked_ && (first_sight || t - in_view_since_ >= params_.reacquire_delay)) tracked_ = true;
  output.user_id = user_id_;
  if (!tracked_) return output;
  output.tracked = true;
  // Time since this tracker's previous tracked frame: the AR(1) coefficient and burst onsets.
  const double dt = observed_ ? t - last_time_ : 0.0;
  const bool first_tracked_frame = !observed_;
  observed_ = true;
  last_time_ = t;
  updateBursts(t, dt);

  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> symmetric(-1.0, 1.0);
  const core::CameraIntrinsics& k = camera_.intrinsics();

  // Which joints this sensor cannot see: outside the image, or behind a nearer surface.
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
      drift_[joint].setZero();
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
    drift_[joint] += gaussianVector(&random_, params_.hidden_drift);
    Eigen::Vector3d estimate = biased.positions[joint];
    if (nearest >= 0) {
      estimate += params_.hidden_stick_weight * (biased.positions[nearest] - estimate);
    }
    if (isLimbJoint(joint) && params_.hidden_collapse_weight > 0.0) {
      estimate += params_.hidden_collapse_weight * (biased.positions[core::kTorso] - estimate);
    }
    measured.positions[joint] = estimate + drift_[joint];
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
  if (turned_away && !turned_away_) mirroring_ = unit(random_) < params_.mirror_probability;
  turned_away_ = turned_away;
  if (turned_away && mirroring_) {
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
    Eigen::Vector3d step = gaussianVector(&random_, sigma);
    step.z() *= params_.jitter_axial_ratio;
    jitter_[joint] = rho * jitter_[joint] + innovation * step;
    measured.positions[joint] += jitter_[joint];
    if (unit(random_) < params_.outlier_probability) {
      measured.positions[joint] += params_.outlier_range *
                                   Eigen::Vector3d(symmetric(random_), symmetric(random_), symmetric(random_));
    }
    if (inBurst(joint, t)) measured.positions[joint] += burst_shift_[joint];
  }
  output.skeleton = measured;
  return output;
}

}  // namespace skeleton_fusion::sim
