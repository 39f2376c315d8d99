// Pinhole camera: intrinsics at any resolution and the world -> optical frame pose
// (REP-103 optical frame: x right, y down, z forward).
#pragma once

#include <Eigen/Geometry>
#include <string>

namespace skeleton_fusion::core {

struct CameraIntrinsics {
  double fx = 0.0, fy = 0.0;  // focal lengths, pixels
  double cx = 0.0, cy = 0.0;  // principal point, pixels (pixel centres at integer coordinates)
  int width = 0, height = 0;  // pixels

  // The same lens at another resolution (the pixel grid rescaled, pixel centres kept aligned).
  CameraIntrinsics scaledTo(int new_width, int new_height) const;
  // Empty when usable, else a message naming the offending value.
  std::string validationError() const;
};

// Intrinsics of a sensor with the given horizontal and vertical fields of view (radians).
CameraIntrinsics intrinsicsFromFieldOfView(double horizontal_fov, double vertical_fov, int width,
                                           int height);

class PinholeCamera {
 public:
  PinholeCamera() = default;
  // world_to_camera maps a point in the world frame to the camera's optical frame.
  PinholeCamera(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& world_to_camera);

  // A camera at `position` looking at `target`, image "up" as close to `world_up` as possible.
  static PinholeCamera lookingAt(const CameraIntrinsics& intrinsics,
                                 const Eigen::Vector3d& position, const Eigen::Vector3d& target,
                                 const Eigen::Vector3d& world_up = Eigen::Vector3d::UnitZ());

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const Eigen::Isometry3d& worldToCamera() const { return world_to_camera_; }
  Eigen::Vector3d position() const { return world_to_camera_.inverse().translation(); }

  Eigen::Vector3d toCamera(const Eigen::Vector3d& world_point) const {
    return world_to_camera_ * world_point;
  }
  // Pixel coordinates of a point given in the optical frame (no check of z).
  Eigen::Vector2d projectCameraPoint(const Eigen::Vector3d& camera_point) const {
    return {intrinsics_.fx * camera_point.x() / camera_point.z() + intrinsics_.cx,
            intrinsics_.fy * camera_point.y() / camera_point.z() + intrinsics_.cy};
  }
  // Projects a world point; false when it is not in front of the camera (z <= min_depth).
  bool project(const Eigen::Vector3d& world_point, Eigen::Vector2d* pixel,
               double min_depth = 1e-3) const;
  // The same camera with its intrinsics rescaled to another resolution.
  PinholeCamera scaledTo(int width, int height) const;

 private:
  CameraIntrinsics intrinsics_;
  Eigen::Isometry3d world_to_camera_ = Eigen::Isometry3d::Identity();
};

}  // namespace skeleton_fusion::core
