#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "skeleton_fusion/core/debug_overlay.h"
#include "synthetic_scene.h"

using namespace skeleton_fusion::core;

namespace {

long countColour(const cv::Mat& image, int x_begin, int x_end, const cv::Vec3b& colour) {
  long count = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = x_begin; x < x_end; ++x) count += image.at<cv::Vec3b>(y, x) == colour;
  }
  return count;
}

// A camera of this size (the overlay rescales it to the tile; nothing is rendered without a
// skeleton).
PinholeCamera cameraOf(int width, int height) {
  return ringOfCameras(1, 3.0, width, height).front();
}

BinaryMask rectangleMask(int width, int height, int x0, int y0, int x1, int y1) {
  BinaryMask mask(width, height);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) mask.set(x, y);
  }
  return mask;
}

}  // namespace

TEST(DebugOverlay, ColoursAreTheMaskTheSilhouetteAndTheirXor) {
  const std::vector<PinholeCamera> cameras = ringOfCameras(2, 3.0, 320, 240);
  const SilhouetteRenderer renderer;
  const Skeleton truth = walkingSkeleton(0.4);
  const Skeleton estimate = shifted(truth, {0.0, 0.15, 0.0});  // off by 15 cm sideways
  std::vector<OverlayView> views(2);
  for (int k = 0; k < 2; ++k) {
    views[k].mask = renderer.renderMask(truth, cameras[k]);
    views[k].camera = cameras[k];
  }
  const cv::Mat image = debugOverlay(views, std::vector<Skeleton>{estimate}, renderer, 160);
  ASSERT_EQ(image.type(), CV_8UC3);
  ASSERT_EQ(image.cols, 160 + 1 + 160);
  ASSERT_EQ(image.rows, 120);
  EXPECT_EQ(countColour(image, 160, 161, kOverlaySeparator), 120);

  for (int k = 0; k < 2; ++k) {
    // The same at 160x120 by hand: masks shrunk by 2 (a pixel set when at least half of its
    // 2x2 block is), the estimate rendered at that size.
    const BinaryMask mask = downsampleMask(views[k].mask, 2);
    const BinaryMask drawn = renderer.renderMask(estimate, cameras[k].scaledTo(160, 120));
    long both = 0, mask_only = 0, drawn_only = 0;
    for (int y = 0; y < 120; ++y) {
      for (int x = 0; x < 160; ++x) {
        both += mask.at(x, y) && drawn.at(x, y);
        mask_only += mask.at(x, y) && !drawn.at(x, y);
        drawn_only += !mask.at(x, y) && drawn.at(x, y);
      }
    }
    ASSERT_GT(mask_only, 100) << "the shift must show";
    const int left = k * 161;
    EXPECT_EQ(countColour(image, left, left + 160, kOverlayBoth), both) << "sensor " << k;
    EXPECT_EQ(countColour(image, left, left + 160, kOverlayMaskOnly), mask_only);
    EXPECT_EQ(countColour(image, left, left + 160, kOverlaySilhouetteOnly), drawn_only);
    EXPECT_EQ(both + mask_only, mask.area());
  }
}

TEST(DebugOverlay, SeveralPeopleAreTheUnionOfTheirSilhouettes) {
  // Two people, both tracked exactly: every pixel of everybody's mask is "both", none is
  // missed, although each track alone covers only its person.
  const PinholeCamera camera = ringOfCameras(1, 3.0, 160, 120).front();
  const SilhouetteRenderer renderer;
  const Skeleton first = walkingSkeleton(0.4), second = shifted(first, {0.0, 0.8, 0.0});
  std::vector<OverlayView> views(1);
  views[0].camera = camera;
  views[0].mask = renderer.renderMask(first, camera);
  const BinaryMask other = renderer.renderMask(second, camera);
  for (size_t i = 0; i < other.pixels.size(); ++i) views[0].mask.pixels[i] |= other.pixels[i];
  const cv::Mat both = debugOverlay(views, std::vector<Skeleton>{first, second}, renderer, 160);
  EXPECT_EQ(countColour(both, 0, 160, kOverlayBoth), views[0].mask.area());
  EXPECT_EQ(countColour(both, 0, 160, kOverlayMaskOnly), 0);
  const cv::Mat one = debugOverlay(views, std::vector<Skeleton>{first}, renderer, 160);
  EXPECT_GT(countColour(one, 0, 160, kOverlayMaskOnly), 200);  // the second person, untracked
}

TEST(DebugOverlay, WithoutSkeletonOnlyTheMaskAndAnAbsentSensorIsBlack) {
  const std::vector<PinholeCamera> cameras = ringOfCameras(2, 3.0, 160, 120);
  const SilhouetteRenderer renderer;
  std::vector<OverlayView> views(2);
  views[0].mask = renderer.renderMask(walkingSkeleton(0.0), cameras[0]);
  views[0].camera = cameras[0];  // views[1]: no mask
  const cv::Mat image = debugOverlay(views, std::vector<Skeleton>(), renderer, 160);
  ASSERT_EQ(image.cols, 321);
  EXPECT_EQ(countColour(image, 0, 160, kOverlayMaskOnly), views[0].mask.area());
  EXPECT_EQ(countColour(image, 0, 160, kOverlayBoth), 0);
  EXPECT_EQ(countColour(image, 161, 321, cv::Vec3b(0, 0, 0)), 160 * 120);
}

TEST(DebugOverlay, MasksOfAnySizeAreResizedToTheTileWidth) {
  const SilhouetteRenderer renderer;
  std::vector<OverlayView> views(2);
  // 200x150 to 160x120 (0.8): the rectangle x 50..150, y 25..125 becomes x 40..120, y 20..100.
  views[0].mask = rectangleMask(200, 150, 50, 25, 150, 125);
  views[0].camera = cameraOf(200, 150);
  // 80x60 to 160x120 (2): x 10..30, y 5..25 becomes x 20..60, y 10..50.
  views[1].mask = rectangleMask(80, 60, 10, 5, 30, 25);
  views[1].camera = cameraOf(80, 60);
  const cv::Mat image = debugOverlay(views, std::vector<Skeleton>(), renderer, 160);
  ASSERT_EQ(image.cols, 321);
  ASSERT_EQ(image.rows, 120);
  EXPECT_EQ(countColour(image, 0, 160, kOverlayMaskOnly), 80 * 80);
  EXPECT_EQ(image.at<cv::Vec3b>(20, 40), kOverlayMaskOnly);
  EXPECT_EQ(image.at<cv::Vec3b>(99, 119), kOverlayMaskOnly);
  EXPECT_EQ(image.at<cv::Vec3b>(19, 40), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(image.at<cv::Vec3b>(20, 120), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(countColour(image, 161, 321, kOverlayMaskOnly), 40 * 40);
  EXPECT_EQ(image.at<cv::Vec3b>(10, 161 + 20), kOverlayMaskOnly);
  EXPECT_EQ(image.at<cv::Vec3b>(49, 161 + 59), kOverlayMaskOnly);
  EXPECT_EQ(image.at<cv::Vec3b>(50, 161 + 59), cv::Vec3b(0, 0, 0));
}

TEST(DebugOverlay, EachTileCarriesItsSensorsNameAtItsTopLeft) {
  const std::vector<PinholeCamera> cameras = ringOfCameras(3, 3.0, 320, 240);
  const SilhouetteRenderer renderer;
  const Skeleton truth = walkingSkeleton(0.4);
  std::vector<OverlayView> views(3);
  for (int k = 0; k < 2; ++k) {
    views[k].mask = renderer.renderMask(truth, cameras[k]);
    views[k].camera = cameras[k];
  }
  // views[2]: a sensor without mask, black.
  const cv::Mat plain = debugOverlay(views, std::vector<Skeleton>{truth}, renderer, 160);
  views[0].name = "xtion1";
  views[2].name = "xtion3";  // views[1] stays unnamed
  const cv::Mat labelled = debugOverlay(views, std::vector<Skeleton>{truth}, renderer, 160);
  ASSERT_EQ(labelled.size(), plain.size());
  ASSERT_EQ(labelled.cols, 3 * 160 + 2);

  // Per tile: the pixels that differ from the plain picture, and the box that holds them.
  for (int k = 0; k < 3; ++k) {
    const int left = k * 161;
    long differing = 0, white = 0;
    int max_x = -1, max_y = -1;
    for (int y = 0; y < labelled.rows; ++y) {
      for (int x = left; x < left + 160; ++x) {
        if (labelled.at<cv::Vec3b>(y, x) == plain.at<cv::Vec3b>(y, x)) continue;
        ++differing;
        white += labelled.at<cv::Vec3b>(y, x) == kOverlayLabel;
        max_x = std::max(max_x, x - left);
        max_y = std::max(max_y, y);
      }
    }
    SCOPED_TRACE("tile " + std::to_string(k));
    if (k == 1) {
      EXPECT_EQ(differing, 0) << "an unnamed tile has no label";
      continue;
    }
    EXPECT_GT(white, 30) << "white letters";
    EXPECT_LT(max_y, 20) << "the label stays in the top rows";
    EXPECT_LT(max_x, 70) << "six letters from the left edge";
  }
  // The separators are untouched.
  EXPECT_EQ(countColour(labelled, 160, 161, kOverlaySeparator), labelled.rows);
  EXPECT_EQ(countColour(labelled, 321, 322, kOverlaySeparator), labelled.rows);
}

TEST(DebugOverlay, TheLabelHasABlackOutlineOverAColouredTile) {
  const SilhouetteRenderer renderer;
  std::vector<OverlayView> views(1);
  views[0].mask = rectangleMask(160, 120, 0, 0, 160, 120);  // all red without a skeleton
  views[0].camera = cameraOf(160, 120);
  views[0].name = "xtion1";
  const cv::Mat image = debugOverlay(views, std::vector<Skeleton>(), renderer, 160);
  const long white = countColour(image, 0, 160, kOverlayLabel);
  const long black = countColour(image, 0, 160, cv::Vec3b(0, 0, 0));
  EXPECT_GT(white, 30);
  EXPECT_GT(black, 30);
  EXPECT_EQ(white + black + countColour(image, 0, 160, kOverlayMaskOnly), 160 * 120);
  for (int y = 20; y < 120; ++y) {
    for (int x = 0; x < 160; ++x) ASSERT_EQ(image.at<cv::Vec3b>(y, x), kOverlayMaskOnly);
  }
}

TEST(DebugOverlay, ATileWidthBelowOneIsRefused) {
  const SilhouetteRenderer renderer;
  try {
    debugOverlay({}, std::vector<Skeleton>(), renderer, 0);
    FAIL() << "tile_width 0 was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("tile_width 0"), std::string::npos) << error.what();
  }
}
