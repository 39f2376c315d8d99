#include "synthetic_scene.h"

#include <cmath>

namespace skeleton_fusion::core {

namespace {
constexpr double kWalkRadius = 1.0;   // m
constexpr double kWalkSpeed = 0.5;    // m/s
constexpr double kStepFrequency = 0.9;  // gait cycles per second

BodyRadii widened(double scale) {
  BodyRadii radii;
  radii.head *= scale;
  radii.neck *= scale;
  radii.torso_half_depth *= scale;
  radii.torso_margin *= scale;
  radii.upper_arm *= scale;
  radii.forearm *= scale;
  radii.thigh *= scale;
  radii.shank *= scale;
  return radii;
}
}  // namespace

Skeleton shifted(const Skeleton& skeleton, const Eigen::Vector3d& offset) {
  Skeleton result = skeleton;
  for (auto& position : result.positions) position += offset;
  return result;
}

Skeleton walkingSkeleton(double t) {
  const double angle = kWalkSpeed / kWalkRadius * t;
  const Eigen::Vector3d centre(kWalkRadius * std::cos(angle), kWalkRadius * std::sin(angle), 0.0);
  const Eigen::Vector3d forward(-std::sin(angle), std::cos(angle), 0.0);  // counter-clockwise
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d left = up.cross(forward);
  const double phase = 2.0 * M_PI * kStepFrequency * t;
  const double bob = 0.02 * std::cos(2.0 * phase);

  Skeleton s;
  auto at = [&](double f, double l, double z) { return centre + f * forward + l * left + z * up; };
  s.positions[kHead] = at(0.02, 0.0, 1.65 + bob);
  s.positions[kNeck] = at(0.0, 0.0, 1.48 + bob);
  s.positions[kTorso] = at(0.0, 0.0, 1.20 + bob);
  s.positions[kLeftShoulder] = at(0.0, 0.18, 1.45 + bob);
  s.positions[kRightShoulder] = at(0.0, -0.18, 1.45 + bob);
  s.positions[kLeftHip] = at(0.0, 0.10, 0.95 + bob);
  s.positions[kRightHip] = at(0.0, -0.10, 0.95 + bob);
  // Arms swing against the legs; every 8 s the left arm rises to wave for 2 s.
  const double wave = std::fmod(t, 8.0) > 6.0 ? std::sin(M_PI * (std::fmod(t, 8.0) - 6.0) / 2.0) : 0.0;
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    const double swing = -sign * 0.35 * std::sin(phase);
    const int shoulder = side == 0 ? kLeftShoulder : kRightShoulder;
    const int elbow = side == 0 ? kLeftElbow : kRightElbow;
    const int hand = side == 0 ? kLeftHand : kRightHand;
    const double raise = side == 0 ? wave * 2.4 : 0.0;  // radians of arm elevation
    const double elevation = swing * (1.0 - wave) + raise;
    const Eigen::Vector3d lateral = sign * left * (0.05 + 0.25 * std::sin(std::min(raise, 1.5)));
    const Eigen::Vector3d upper_dir =
        (std::sin(elevation) * forward - std::cos(elevation) * up + lateral).normalized();
    s.positions[elbow] = s.positions[shoulder] + 0.29 * upper_dir;
    const double forearm_bend = 0.3 + 0.3 * std::max(0.0, std::sin(elevation));
    const Eigen::Vector3d fore_dir =
        (std::sin(elevation + forearm_bend) * forward - std::cos(elevation + forearm_bend) * up +
         lateral)
            .normalized();
    s.positions[hand] = s.positions[elbow] + 0.27 * fore_dir;

    const int hip = side == 0 ? kLeftHip : kRightHip;
    const int knee = side == 0 ? kLeftKnee : kRightKnee;
    const int foot = side == 0 ? kLeftFoot : kRightFoot;
    const double thigh_angle = sign * 0.4 * std::sin(phase);
    const double knee_bend = 0.5 * std::max(0.0, std::sin(phase + sign * M_PI / 2.0 + M_PI));
    s.positions[knee] =
        s.positions[hip] + 0.44 * (std::sin(thigh_angle) * forward - std::cos(thigh_angle) * up);
    s.positions[foot] = s.positions[knee] + 0.42 * (std::sin(thigh_angle - knee_bend) * forward -
                                                    std::cos(thigh_angle - knee_bend) * up);
  }
  s.confidences.fill(1.0);
  return s;
}

std::vector<PinholeCamera> ringOfCameras(int count, double radius, int width, int height) {
  const CameraIntrinsics intrinsics =
      intrinsicsFromFieldOfView(58.0 * M_PI / 180.0, 45.0 * M_PI / 180.0, width, height);
  std::vector<PinholeCamera> cameras;
  for (int k = 0; k < count; ++k) {
    const double angle = 2.0 * M_PI * k / count;
    const Eigen::Vector3d position(radius * std::cos(angle), radius * std::sin(angle), 1.2);
    cameras.push_back(PinholeCamera::lookingAt(intrinsics, position, Eigen::Vector3d(0, 0, 0.9)));
  }
  return cameras;
}

SyntheticScene::SyntheticScene(const SyntheticSceneParams& params)
    : params_(params),
      cameras_(ringOfCameras(params.sensor_count, params.ring_radius, params.mask_width,
                             params.mask_height)),
      mask_renderer_(bodyShapes(widened(params.mask_radius_scale))),
      random_(params.seed),
      turned_away_(params.sensor_count, false),
      mirroring_(params.sensor_count, false) {}

Skeleton SyntheticScene::sensorSkeleton(int sensor, const Skeleton& truth) {
  const PinholeCamera& camera = cameras_[sensor];
  std::normal_distribution<double> gaussian(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  Eigen::Vector3d to_camera = camera.position() - truth.positions[kTorso];
  to_camera.z() = 0.0;
  to_camera.normalize();
  const double facing = facingDirection(truth).dot(to_camera);  // 1 frontal, -1 from behind

  // Turned away: NiTE keeps assuming a frontal user, so it often swaps left and right; the
  // decision holds until the person faces the sensor again.
  const bool turned_away = facing < -0.3;
  if (turned_away && !turned_away_[sensor]) mirroring_[sensor] = unit(random_) < params_.mirror_probability;
  turned_away_[sensor] = turned_away;
  Skeleton measured = turned_away && mirroring_[sensor] ? mirrored(truth) : truth;

  // Side-on: the far leg collapses onto the near one.
  if (std::abs(facing) < 0.35) {
    const Eigen::Vector3d left_of_body = Eigen::Vector3d::UnitZ().cross(facingDirection(truth));
    const bool left_is_near = left_of_body.dot(to_camera) > 0.0;
    const int near_knee = left_is_near ? kLeftKnee : kRightKnee;
    const int near_foot = left_is_near ? kLeftFoot : kRightFoot;
    const int far_knee = left_is_near ? kRightKnee : kLeftKnee;
    const int far_foot = left_is_near ? kRightFoot : kLeftFoot;
    measured.positions[far_knee] = measured.positions[near_knee];
    measured.positions[far_foot] = measured.positions[near_foot];
    measured.confidences[far_knee] = 0.5;
    measured.confidences[far_foot] = 0.5;
  }

  for (int joint = 0; joint < kJointCount; ++joint) {
    const double depth = camera.toCamera(truth.positions[joint]).z();
    const double jitter = params_.jitter_at_2m * (depth / 2.0) * (depth / 2.0);
    measured.positions[joint] +=
        jitter * Eigen::Vector3d(gaussian(random_), gaussian(random_), gaussian(random_));
    if (unit(random_) < params_.outlier_probability) {
      measured.positions[joint] += params_.outlier_range *
                                   Eigen::Vector3d(uniform(random_), uniform(random_), uniform(random_));
    }
  }
  return measured;
}

SyntheticFrame SyntheticScene::nextFrame() {
  SyntheticFrame frame;
  frame.stamp = frame_index_ / params_.rate;
  ++frame_index_;
  frame.truth = walkingSkeleton(frame.stamp);
  for (int k = 0; k < params_.sensor_count; ++k) {
    SensorInput input;
    input.has_skeleton = true;
    input.skeleton = sensorSkeleton(k, frame.truth);
    input.camera = cameras_[k];
    input.mask = mask_renderer_.renderMask(frame.truth, cameras_[k]);
    frame.inputs.push_back(std::move(input));
  }
  return frame;
}

SyntheticPeople::SyntheticPeople(int people, double spacing, const SyntheticSceneParams& params)
    : spacing_(spacing) {
  for (int p = 0; p < people; ++p) {
    SyntheticSceneParams own = params;
    own.seed = params.seed + static_cast<unsigned>(p);
    scenes_.emplace_back(own);
  }
}

std::vector<SensorFrame> SyntheticPeople::next(const std::vector<bool>& visible) {
  std::vector<SyntheticFrame> frames;
  for (SyntheticScene& scene : scenes_) frames.push_back(scene.nextFrame());
  stamp_ = frames.front().stamp;
  const int people = static_cast<int>(frames.size());
  const int sensors = static_cast<int>(frames.front().inputs.size());
  truth_.clear();
  for (int p = 0; p < people; ++p) truth_.push_back(shifted(frames[p].truth, {p * spacing_, 0.0, 0.0}));
  std::vector<SensorFrame> captures(sensors);
  for (int k = 0; k < sensors; ++k) {
    SensorFrame& capture = captures[k];
    capture.present = true;
    capture.camera = frames.front().inputs[k].camera;
    BinaryMask taken(capture.camera.intrinsics().width, capture.camera.intrinsics().height);
    for (int p = 0; p < people; ++p) {
      const SensorInput& input = frames[p].inputs[k];
      if ((!visible.empty() && !visible[p]) || !input.has_skeleton) continue;
      SensorUser user;
      user.user_id = userId(k, p);
      user.has_skeleton = true;
      user.skeleton = shifted(input.skeleton, {p * spacing_, 0.0, 0.0});
      user.mask = renderer_.renderMask(truth_[p], capture.camera);
      for (size_t i = 0; i < user.mask.pixels.size(); ++i) {
        if (taken.pixels[i]) user.mask.pixels[i] = 0;  // one label per pixel
        taken.pixels[i] |= user.mask.pixels[i];
      }
      capture.users.push_back(std::move(user));
    }
  }
  return captures;
}

}  // namespace skeleton_fusion::core
