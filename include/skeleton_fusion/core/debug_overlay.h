// The picture behind fusion/debug_image: for each sensor, its user mask and the silhouette of
// the fused skeleton rendered into that sensor, side by side, so that a user sees at a glance
// which sensor disagrees with the estimate and where (the XOR of eq. 5, in colour).
#pragma once

#include <cstdint>
#include <vector>

#include "skeleton_fusion/core/binary_mask.h"
#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/core/silhouette_renderer.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

// RGB8, row-major, tightly packed.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // width * height * 3
};

// Pixel colours of one tile.
constexpr uint8_t kOverlayBoth[3] = {40, 200, 60};      // mask and silhouette agree
constexpr uint8_t kOverlayMaskOnly[3] = {220, 40, 40};  // user pixels the estimate misses
constexpr uint8_t kOverlaySilhouetteOnly[3] = {60, 90, 230};  // estimate outside the user
constexpr uint8_t kOverlaySeparator[3] = {128, 128, 128};     // 1-pixel column between tiles

struct OverlayView {
  BinaryMask mask;       // the sensor's user mask (any size; empty: a black tile)
  PinholeCamera camera;  // intrinsics at the mask's resolution
};

// One tile per view, `tile_width` wide (masks are shrunk by an integer factor to at most that;
// a tile's height follows its mask's aspect), separated by one grey column. `has_skeleton`
// false draws the masks alone.
RgbImage debugOverlay(const std::vector<OverlayView>& views, const Skeleton& skeleton,
                      bool has_skeleton, const SilhouetteRenderer& renderer, int tile_width);

}  // namespace skeleton_fusion::core
