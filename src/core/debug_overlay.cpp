#include "skeleton_fusion/core/debug_overlay.h"

#include <algorithm>
#include <cstring>

namespace skeleton_fusion::core {

namespace {

void paint(RgbImage* image, int x, int y, const uint8_t colour[3]) {
  std::memcpy(&image->pixels[3 * (static_cast<size_t>(y) * image->width + x)], colour, 3);
}

}  // namespace

RgbImage debugOverlay(const std::vector<OverlayView>& views, const Skeleton& skeleton,
                      bool has_skeleton, const SilhouetteRenderer& renderer, int tile_width) {
  // Shrink each mask first, so that the tiles' sizes are known.
  std::vector<BinaryMask> tiles(views.size());
  std::vector<PinholeCamera> cameras(views.size());
  int width = 0, height = 0;
  for (size_t k = 0; k < views.size(); ++k) {
    const BinaryMask& mask = views[k].mask;
    if (!mask.empty()) {
      const int factor = std::max(1, (mask.width + tile_width - 1) / std::max(1, tile_width));
      tiles[k] = factor == 1 ? mask : downsampleMask(mask, factor);
      cameras[k] = views[k].camera.scaledTo(tiles[k].width, tiles[k].height);
    }
    const int tile_w = tiles[k].empty() ? tile_width : tiles[k].width;
    width += tile_w + (k > 0 ? 1 : 0);
    height = std::max(height, tiles[k].height);
  }
  RgbImage image;
  image.width = width;
  image.height = std::max(height, 1);
  image.pixels.assign(static_cast<size_t>(image.width) * image.height * 3, 0);

  int left = 0;
  Silhouette silhouette;
  for (size_t k = 0; k < views.size(); ++k) {
    if (k > 0) {
      for (int y = 0; y < image.height; ++y) paint(&image, left, y, kOverlaySeparator);
      ++left;
    }
    const BinaryMask& mask = tiles[k];
    if (mask.empty()) {
      left += tile_width;
      continue;
    }
    BinaryMask drawn(mask.width, mask.height);
    if (has_skeleton) {
      renderer.render(skeleton, cameras[k], &silhouette);
      drawn = silhouette.toMask();
    }
    for (int y = 0; y < mask.height; ++y) {
      for (int x = 0; x < mask.width; ++x) {
        const bool in_mask = mask.at(x, y) != 0, in_silhouette = drawn.at(x, y) != 0;
        if (in_mask && in_silhouette) {
          paint(&image, left + x, y, kOverlayBoth);
        } else if (in_mask) {
          paint(&image, left + x, y, kOverlayMaskOnly);
        } else if (in_silhouette) {
          paint(&image, left + x, y, kOverlaySilhouetteOnly);
        }
      }
    }
    left += mask.width;
  }
  return image;
}

}  // namespace skeleton_fusion::core
