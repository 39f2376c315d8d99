// A binary image (user mask or rendered silhouette) and the per-row prefix counts that let the
// observation model count the mask's pixels under any horizontal span in O(1).
#pragma once

#include <algorithm>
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
// The same into `out`, reusing its memory.
void downsampleMaskInto(const BinaryMask& mask, int factor, BinaryMask* out);

// Number of pixels set in exactly one of the two masks (they must have the same size).
int xorCount(const BinaryMask& a, const BinaryMask& b);

// Per-row running counts of a mask, kept only over the bounding box of its set pixels (a
// person covers a small part of the image, and building the counts is per-frame work).
class RowPrefixCounts {
 public:
  RowPrefixCounts() = default;
  explicit RowPrefixCounts(const BinaryMask& mask) { assign(mask); }
  // Recomputes the counts for another mask, reusing the memory.
  void assign(const BinaryMask& mask);

  int width() const { return width_; }
  int height() const { return height_; }
  int total() const { return total_; }
  // Pixels set in row y between x_begin (included) and x_end (excluded); 0 <= x_begin <= x_end <= width.
  int countInRow(int y, int x_begin, int x_end) const {
    if (y < box_y_begin_ || y >= box_y_end_) return 0;
    x_begin = std::min(std::max(x_begin, box_x_begin_), box_x_end_);
    x_end = std::min(std::max(x_end, box_x_begin_), box_x_end_);
    const int* row = &prefix_[static_cast<size_t>(y - box_y_begin_) * box_stride_];
    return row[x_end - box_x_begin_] - row[x_begin - box_x_begin_];
  }

 private:
  int width_ = 0;
  int height_ = 0;
  int total_ = 0;
  int box_x_begin_ = 0, box_x_end_ = 0, box_y_begin_ = 0, box_y_end_ = 0;
  int box_stride_ = 1;
  std::vector<int> prefix_;  // box rows of (box width + 1) running counts
  std::vector<uint8_t> column_any_;     // scratch of assign()
  std::vector<uint64_t> column_words_;  // scratch of assign()
};

}  // namespace skeleton_fusion::core
