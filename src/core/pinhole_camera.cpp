#include "skeleton_fusion/core/pinhole_camera.h"

#include <cmath>
#include <sstream>

namespace skeleton_fusion::core {

CameraIntrinsics CameraIntrinsics::scaledTo(int new_width, int new_height) const {
  const double sx = static_cast<double>(new_width) / width;
  const double sy = static_cast<double>(new_height) / height;
  CameraIntrinsics scaled;
  scaled.fx = fx * sx;
  scaled.fy = fy * sy;
  // Pixel i covers [i - 0.5, i + 0.5): the image edge -0.5 stays the edge after rescaling.
  scaled.cx = (cx + 0.5) * sx - 0.5;
  scaled.cy = (cy + 0.5) * sy - 0.5;
  scaled.width = new_width;
  scaled.height = new_height;
  return scaled;
}

std::string CameraIntrinsics::validationError() const {
  std::ostringstream error;
  if (!(width > 0 && height > 0)) {
    error << "image size " << width << "x" << height << " is not positive";
  } else if (!(std::isfinite(fx) && fx > 0.0 && std::isfinite(fy) && fy > 0.0)) {
    error << "focal length fx=" << fx << " fy=" << fy << " is not a positive number";
  } else if (!(std::isfinite(cx) && std::isfinite(cy) && cx >= -0.5 && cx <= width - 0.5 &&
               cy >= -0.5 && cy <= height - 0.5)) {
    error << "principal point cx=" << cx << " cy=" << cy << " is outside the " << width << "x"
          << height << " image";
  }
  return error.str();
}

CameraIntrinsics intrinsicsFromFieldOfView(double horizontal_fov, double vertical_fov, int width,
                                           int height) {
  CameraIntrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  intrinsics.fx = 0.5 * width / std::tan(0.5 * horizontal_fov);
  intrinsics.fy = 0.5 * height / std::tan(0.5 * vertical_fov);
  intrinsics.cx = 0.5 * width - 0.5;
  intrinsics.cy = 0.5 * height - 0.5;
  return intrinsics;
}

PinholeCamera::PinholeCamera(const CameraIntrinsics& intrinsics,
                             const Eigen::Isometry3d& world_to_camera)
    : intrinsics_(intrinsics), world_to_camera_(world_to_camera) {}

PinholeCamera PinholeCamera::lookingAt(const CameraIntrinsics& intrinsics,
                                       const Eigen::Vector3d& position,
                                       const Eigen::Vector3d& target,
                                       const Eigen::Vector3d& world_up) {
  const Eigen::Vector3d forward = (target - position).normalized();
  Eigen::Vector3d right = forward.cross(world_up);
  if (right.norm() < 1e-9) right = forward.unitOrthogonal();
  right.normalize();
  const Eigen::Vector3d down = forward.cross(right);
  // Columns: the optical axes (x right, y down, z forward) expressed in the world.
  Eigen::Matrix3d camera_to_world_rotation;
  camera_to_world_rotation.col(0) = right;
  camera_to_world_rotation.col(1) = down;
  camera_to_world_rotation.col(2) = forward;
  Eigen::Isometry3d camera_to_world = Eigen::Isometry3d::Identity();
  camera_to_world.linear() = camera_to_world_rotation;
  camera_to_world.translation() = position;
  return PinholeCamera(intrinsics, camera_to_world.inverse());
}

bool PinholeCamera::project(const Eigen::Vector3d& world_point, Eigen::Vector2d* pixel,
                            double min_depth) const {
  const Eigen::Vector3d camera_point = toCamera(world_point);
  if (!(camera_point.z() > min_depth)) return false;
  *pixel = projectCameraPoint(camera_point);
  return true;
}

PinholeCamera PinholeCamera::scaledTo(int width, int height) const {
  return PinholeCamera(intrinsics_.scaledTo(width, height), world_to_camera_);
}

}  // namespace skeleton_fusion::core
