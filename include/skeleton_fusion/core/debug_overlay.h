// The picture behind fusion/debug_image: for each sensor, its user mask and the silhouette of
// the fused skeleton rendered into that sensor, side by side, so that a user sees at a glance
// which sensor disagrees with the estimate and where (the XOR of eq. 5, in colour), each tile
// labelled with its sensor's name.
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "skeleton_fusion/core/binary_mask.h"
#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/core/silhouette_renderer.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

// Pixel colours of one tile, in the image's RGB order.
inline const cv::Vec3b kOverlayBoth{40, 200, 60};             // mask and silhouette agree
inline const cv::Vec3b kOverlayMaskOnly{220, 40, 40};         // user pixels the estimate misses
inline const cv::Vec3b kOverlaySilhouetteOnly{60, 90, 230};   // estimate outside the user
inline const cv::Vec3b kOverlaySeparator{128, 128, 128};      // 1-pixel column between tiles
inline const cv::Vec3b kOverlayLabel{255, 255, 255};          // the sensor's name (black outline)

struct OverlayView {
  BinaryMask mask;       // the sensor's user mask (any size; empty: a black tile)
  PinholeCamera camera;  // intrinsics at the mask's resolution
  std::string name;      // written at the tile's top left; empty: no label
};

// One tile per view, `tile_width` wide and as high as the mask's aspect makes it (the mask
// resized with cv::resize: a tile pixel is set when at least half of the mask's pixels under
// it are, by area averaging; enlarged by nearest neighbour), separated by one grey column; the
// silhouette is the union of every skeleton's (several people: the masks hold everybody's
// pixels, so a person the fusion tracks never shows as pixels it misses), rendered at the
// tile's size. A view without mask is a black tile `tile_width` wide, the image's height
// (labelled too). No skeleton draws the masks alone. The label is cv::FONT_HERSHEY_PLAIN at
// scale tile_width / 160, clipped to its tile. Returns a CV_8UC3 image in RGB order (rgb8), at
// least 1 pixel high. Throws std::invalid_argument for a tile_width below 1.
cv::Mat debugOverlay(const std::vector<OverlayView>& views, const std::vector<Skeleton>& skeletons,
                     const SilhouetteRenderer& renderer, int tile_width);

}  // namespace skeleton_fusion::core
