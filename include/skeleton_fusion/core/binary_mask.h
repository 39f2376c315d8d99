// A binary image (user mask or rendered silhouette) and the per-row prefix counts that let the
// observation model count the mask's pixels under any horizontal span in O(1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace skeleton_fusion::core {

struct BinaryMask {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // row-major, 0 = background, 1 = set

  BinaryMask() = default;
  BinaryMask(int width, int height) : width(width), height(height), pixels(width * height, 0) {}

  bool empty() const { return width == 0 || height == 0; }
  uint8_t at(int x, int y) const { return pixels[y * width + x]; }
  void set(int x, int y, uint8_t value = 1) { pixels[y * width + x] = value; }
  int area() const;
};

// The mask of one user out of a label image (0 background, else user id), e.g. NiTE's user map.
BinaryMask maskOfLabel(const uint8_t* labels, int width, int height, int row_stride, int label);

// Shrinks a mask by an integer factor per axis: an output pixel is set when at least half of
// its factor x factor block is set. The output size is the input size divided (rounded down).
BinaryMask downsampleMask(const BinaryMask& mask, int factor);

// Number of pixels set in exactly one of the two masks (they must have the same size).
int xorCount(const BinaryMask& a, const BinaryMask& b);

class RowPrefixCounts {
 public:
  RowPrefixCounts() = default;
  explicit RowPrefixCounts(const BinaryMask& mask);

  int width() const { return width_; }
  int height() const { return height_; }
  int total() const { return total_; }
  // Pixels set in row y between x_begin (included) and x_end (excluded); 0 <= x_begin <= x_end <= width.
  int countInRow(int y, int x_begin, int x_end) const {
    const int* row = &prefix_[static_cast<size_t>(y) * (width_ + 1)];
    return row[x_end] - row[x_begin];
  }

 private:
  int width_ = 0;
  int height_ = 0;
  int total_ = 0;
  std::vector<int> prefix_;  // height rows of width + 1 running counts
};

}  // namespace skeleton_fusion::core
