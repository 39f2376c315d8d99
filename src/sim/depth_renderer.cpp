#include "skeleton_fusion/sim/depth_renderer.h"

#include <algorithm>
#include <cmath>

namespace skeleton_fusion::sim {

double rayCapsuleDepth(const Eigen::Vector3d& ray, const Capsule& capsule) {
  // Ray from the optical centre: x(t) = t * ray, with ray.z() = 1, so t is the depth z.
  const Eigen::Vector3d& a = capsule.a;
  const Eigen::Vector3d ba = capsule.b - a;
  const Eigen::Vector3d oa = -a;
  const double r2 = capsule.radius * capsule.radius;
  const double rr = ray.dot(ray);
  const double baba = ba.dot(ba);
  double best = -1.0;
  auto keep = [&best](double t) {
    if (t > 0.0 && (best < 0.0 || t < best)) best = t;
  };
  if (baba > 1e-12) {
    // Infinite cylinder around the axis, then restricted to the segment.
    const double bard = ba.dot(ray), baoa = ba.dot(oa), rdoa = ray.dot(oa), oaoa = oa.dot(oa);
    const double qa = baba * rr - bard * bard;
    const double qb = baba * rdoa - baoa * bard;
    const double qc = baba * oaoa - baoa * baoa - r2 * baba;
    const double h = qb * qb - qa * qc;
    if (h >= 0.0 && qa > 1e-12) {
      const double t = (-qb - std::sqrt(h)) / qa;
      const double along = baoa + t * bard;
      if (along > 0.0 && along < baba) keep(t);
    }
  }
  // The two end spheres.
  for (const Eigen::Vector3d& centre : {capsule.a, capsule.b}) {
    const double b = ray.dot(centre);
    const double c = centre.dot(centre) - r2;
    const double h = b * b - rr * c;
    if (h >= 0.0) keep((b - std::sqrt(h)) / rr);
  }
  return best;
}

void renderDepth(const std::vector<Capsule>& capsules, const core::PinholeCamera& camera,
                 DepthImage* out) {
  const core::CameraIntrinsics& k = camera.intrinsics();
  out->width = k.width;
  out->height = k.height;
  out->depth.assign(static_cast<size_t>(k.width) * k.height, 0.0f);
  for (const Capsule& world_capsule : capsules) {
    const Capsule capsule{camera.toCamera(world_capsule.a), camera.toCamera(world_capsule.b),
                          world_capsule.radius};
    const double nearest = std::min(capsule.a.z(), capsule.b.z()) - capsule.radius;
    if (std::max(capsule.a.z(), capsule.b.z()) + capsule.radius <= 0.0) continue;  // behind
    // Bounding box: the projected end spheres (their image radius at the nearest depth).
    int x_begin = 0, x_end = k.width, y_begin = 0, y_end = k.height;
    if (nearest > 0.05) {
      double min_u = 1e18, max_u = -1e18, min_v = 1e18, max_v = -1e18;
      for (const Eigen::Vector3d& end : {capsule.a, capsule.b}) {
        const Eigen::Vector2d pixel = camera.projectCameraPoint(end);
        const double radius_u = k.fx * capsule.radius / nearest + 1.0;
        const double radius_v = k.fy * capsule.radius / nearest + 1.0;
        min_u = std::min(min_u, pixel.x() - radius_u);
        max_u = std::max(max_u, pixel.x() + radius_u);
        min_v = std::min(min_v, pixel.y() - radius_v);
        max_v = std::max(max_v, pixel.y() + radius_v);
      }
      x_begin = std::max(0, static_cast<int>(std::floor(min_u)));
      x_end = std::min(k.width, static_cast<int>(std::ceil(max_u)) + 1);
      y_begin = std::max(0, static_cast<int>(std::floor(min_v)));
      y_end = std::min(k.height, static_cast<int>(std::ceil(max_v)) + 1);
    }
    for (int y = y_begin; y < y_end; ++y) {
      float* row = &out->depth[static_cast<size_t>(y) * k.width];
      const double ray_y = (y - k.cy) / k.fy;
      for (int x = x_begin; x < x_end; ++x) {
        const Eigen::Vector3d ray((x - k.cx) / k.fx, ray_y, 1.0);
        const double depth = rayCapsuleDepth(ray, capsule);
        if (depth > 0.0 && (row[x] == 0.0f || depth < row[x])) row[x] = static_cast<float>(depth);
      }
    }
  }
}

}  // namespace skeleton_fusion::sim
