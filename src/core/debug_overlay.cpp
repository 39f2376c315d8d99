#include "skeleton_fusion/core/debug_overlay.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace skeleton_fusion::core {

namespace {

// A CV_8U view of a binary mask's pixels (0 or 1), without a copy.
cv::Mat view(const BinaryMask& mask) {
  return cv::Mat(mask.height, mask.width, CV_8UC1, const_cast<uint8_t*>(mask.pixels.data()));
}

// The mask at the tile's size, 0 or 255.
cv::Mat resizedMask(const BinaryMask& mask, const cv::Size& size) {
  const cv::Mat full = view(mask) * 255;
  if (full.size() == size) return full;
  cv::Mat resized;
  const bool shrinking = size.width < mask.width || size.height < mask.height;
  cv::resize(full, resized, size, 0.0, 0.0, shrinking ? cv::INTER_AREA : cv::INTER_NEAREST);
  // At least half of the pixels under it: the average is 127.5 or more, 128 once rounded.
  return resized >= 128;
}

// The silhouette's spans as a 0 / 255 image.
cv::Mat silhouetteImage(const Silhouette& silhouette) {
  cv::Mat image(silhouette.height(), silhouette.width(), CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < silhouette.height(); ++y) {
    uint8_t* row = image.ptr<uint8_t>(y);
    for (const PixelSpan* span = silhouette.rowBegin(y); span != silhouette.rowEnd(y); ++span) {
      std::fill(row + span->begin, row + span->end, 255);
    }
  }
  return image;
}

void drawLabel(cv::Mat* tile, const std::string& name, int tile_width) {
  const double scale = tile_width / 160.0;
  const int thickness = std::max(1, static_cast<int>(std::lround(scale)));
  int baseline = 0;
  const cv::Size text = cv::getTextSize(name, cv::FONT_HERSHEY_PLAIN, scale, thickness, &baseline);
  const cv::Point origin(thickness + 1, thickness + 1 + text.height);
  // A black outline first, so that the white letters read over every colour of the legend.
  cv::putText(*tile, name, origin, cv::FONT_HERSHEY_PLAIN, scale, cv::Scalar(0, 0, 0),
              thickness + 2, cv::LINE_8);
  cv::putText(*tile, name, origin, cv::FONT_HERSHEY_PLAIN, scale, cv::Scalar(kOverlayLabel),
              thickness, cv::LINE_8);
}

}  // namespace

cv::Mat debugOverlay(const std::vector<OverlayView>& views, const std::vector<Skeleton>& skeletons,
                     const SilhouetteRenderer& renderer, int tile_width) {
  if (tile_width < 1) {
    throw std::invalid_argument("debugOverlay: tile_width " + std::to_string(tile_width) +
                                " must be at least 1");
  }
  // Each tile's size first, so that the image's is known.
  std::vector<cv::Size> sizes(views.size(), cv::Size(tile_width, 0));
  int width = 0, height = 1;
  for (size_t k = 0; k < views.size(); ++k) {
    const BinaryMask& mask = views[k].mask;
    if (!mask.empty()) {
      const double height_at_tile = static_cast<double>(mask.height) * tile_width / mask.width;
      sizes[k].height = std::max(1, static_cast<int>(std::lround(height_at_tile)));
    }
    width += tile_width + (k > 0 ? 1 : 0);
    height = std::max(height, sizes[k].height);
  }
  cv::Mat image(height, std::max(width, 1), CV_8UC3, cv::Scalar(0, 0, 0));

  int left = 0;
  Silhouette silhouette;
  for (size_t k = 0; k < views.size(); ++k) {
    if (k > 0) {
      image.col(left).setTo(cv::Scalar(kOverlaySeparator));
      ++left;
    }
    const OverlayView& view = views[k];
    if (view.mask.empty()) {  // black, the image's height
      cv::Mat tile = image(cv::Rect(left, 0, tile_width, image.rows));
      if (!view.name.empty()) drawLabel(&tile, view.name, tile_width);
      left += tile_width;
      continue;
    }
    cv::Mat tile = image(cv::Rect(cv::Point(left, 0), sizes[k]));
    const cv::Mat mask = resizedMask(view.mask, sizes[k]);
    cv::Mat drawn(sizes[k], CV_8UC1, cv::Scalar(0));
    for (const Skeleton& skeleton : skeletons) {
      renderer.render(skeleton, view.camera.scaledTo(sizes[k].width, sizes[k].height), &silhouette);
      drawn |= silhouetteImage(silhouette);
    }
    tile.setTo(cv::Scalar(kOverlayBoth), mask & drawn);
    tile.setTo(cv::Scalar(kOverlayMaskOnly), mask & ~drawn);
    tile.setTo(cv::Scalar(kOverlaySilhouetteOnly), ~mask & drawn);
    if (!view.name.empty()) drawLabel(&tile, view.name, tile_width);
    left += tile_width;
  }
  return image;
}

}  // namespace skeleton_fusion::core
