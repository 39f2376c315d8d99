// Renders capsules into a depth image with a z-buffer, as a depth sensor sees a body: the
// nearest surface along each pixel's ray, so that self-occlusion is real.
#pragma once

#include <cstdint>
#include <vector>

#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/sim/body_capsules.h"

namespace skeleton_fusion::sim {

struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> depth;  // m along the optical axis (z); 0 where nothing was hit

  float at(int x, int y) const { return depth[static_cast<size_t>(y) * width + x]; }
};

// Renders at the camera's resolution into `out` (memory reused). Each capsule is tested only
// on the pixels of its projected bounding box.
void renderDepth(const std::vector<Capsule>& capsules, const core::PinholeCamera& camera,
                 DepthImage* out);

// Depth along the ray through pixel (u, v) of the nearest intersection with a capsule given in
// the camera's optical frame, or a negative value when the ray misses it.
double rayCapsuleDepth(const Eigen::Vector3d& ray, const Capsule& capsule_in_camera);

}  // namespace skeleton_fusion::sim
