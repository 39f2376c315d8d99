#include "skeleton_fusion/sim/nite_error_model.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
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
      {"jitter_correlation", &NiteErrorParams::jitter_correlation, 0.0, 0.999},
      {"outlier_probability", &NiteErrorParams::outlier_probability, 0.0, 1.0},
      {"outlier_range", &NiteErrorParams::outlier_range, 0.0, 5.0},
      {"occlusion_margin", &NiteErrorParams::occlusion_margin, 0.0, 2.0},
      {"hidden_stick_weight", &NiteErrorParams::hidden_stick_weight, 0.0, 1.0},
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
                               double min_range, double max_range, unsigned seed)
    : params_(params), camera_(camera), min_range_(min_range), max_range_(max_range),
      random_(seed) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument("NiteErrorModel: " + error);
  std::uniform_real_distribution<double> offset(-params.clock_offset_max, params.clock_offset_max);
  clock_offset_ = offset(random_);
  jitter_.fill(Eigen::Vector3d::Zero());
  drift_.fill(Eigen::Vector3d::Zero());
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

  // Hidden joints stick towards the nearest visible joint and drift.
  Skeleton measured = camera_truth;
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
    Eigen::Vector3d estimate = camera_truth.positions[joint];
    if (nearest >= 0) {
      estimate += params_.hidden_stick_weight * (camera_truth.positions[nearest] - estimate);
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

  // Jitter (AR(1), stationary std growing with depth^2) and outliers.
  const double rho = params_.jitter_correlation;
  const double innovation = std::sqrt(1.0 - rho * rho);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    const double z = std::max(0.1, measured.positions[joint].z());
    const double sigma = params_.jitter_at_2m * (z / 2.0) * (z / 2.0);
    jitter_[joint] = rho * jitter_[joint] + innovation * gaussianVector(&random_, sigma);
    measured.positions[joint] += jitter_[joint];
    if (unit(random_) < params_.outlier_probability) {
      measured.positions[joint] += params_.outlier_range *
                                   Eigen::Vector3d(symmetric(random_), symmetric(random_), symmetric(random_));
    }
  }
  output.skeleton = measured;
  return output;
}

}  // namespace skeleton_fusion::sim
