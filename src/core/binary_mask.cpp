#include "skeleton_fusion/core/binary_mask.h"

#include <stdexcept>
#include <string>

namespace skeleton_fusion::core {

int BinaryMask::area() const {
  int count = 0;
  for (uint8_t pixel : pixels) count += pixel != 0 ? 1 : 0;
  return count;
}

BinaryMask maskOfLabel(const uint8_t* labels, int width, int height, int row_stride, int label) {
  BinaryMask mask(width, height);
  for (int y = 0; y < height; ++y) {
    const uint8_t* row = labels + static_cast<size_t>(y) * row_stride;
    uint8_t* out = &mask.pixels[static_cast<size_t>(y) * width];
    for (int x = 0; x < width; ++x) out[x] = row[x] == label ? 1 : 0;
  }
  return mask;
}

BinaryMask downsampleMask(const BinaryMask& mask, int factor) {
  if (factor < 1) {
    throw std::invalid_argument("downsampleMask: factor " + std::to_string(factor) +
                                " must be at least 1");
  }
  if (factor == 1) return mask;
  BinaryMask small(mask.width / factor, mask.height / factor);
  const int half_block = (factor * factor + 1) / 2;
  std::vector<int> column_sums(small.width);
  for (int out_y = 0; out_y < small.height; ++out_y) {
    std::fill(column_sums.begin(), column_sums.end(), 0);
    for (int dy = 0; dy < factor; ++dy) {
      const uint8_t* row = &mask.pixels[static_cast<size_t>(out_y * factor + dy) * mask.width];
      for (int out_x = 0; out_x < small.width; ++out_x) {
        const uint8_t* block = row + out_x * factor;
        int sum = 0;
        for (int dx = 0; dx < factor; ++dx) sum += block[dx] != 0 ? 1 : 0;
        column_sums[out_x] += sum;
      }
    }
    uint8_t* out = &small.pixels[static_cast<size_t>(out_y) * small.width];
    for (int out_x = 0; out_x < small.width; ++out_x) {
      out[out_x] = column_sums[out_x] >= half_block ? 1 : 0;
    }
  }
  return small;
}

int xorCount(const BinaryMask& a, const BinaryMask& b) {
  if (a.width != b.width || a.height != b.height) {
    throw std::invalid_argument("xorCount: masks of " + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " and " + std::to_string(b.width) +
                                "x" + std::to_string(b.height) + " differ in size");
  }
  int count = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    count += (a.pixels[i] != 0) != (b.pixels[i] != 0) ? 1 : 0;
  }
  return count;
}

RowPrefixCounts::RowPrefixCounts(const BinaryMask& mask)
    : width_(mask.width), height_(mask.height), prefix_(static_cast<size_t>(mask.height) * (mask.width + 1)) {
  for (int y = 0; y < height_; ++y) {
    const uint8_t* row = &mask.pixels[static_cast<size_t>(y) * width_];
    int* out = &prefix_[static_cast<size_t>(y) * (width_ + 1)];
    int running = 0;
    out[0] = 0;
    for (int x = 0; x < width_; ++x) {
      running += row[x] != 0 ? 1 : 0;
      out[x + 1] = running;
    }
    total_ += running;
  }
}

}  // namespace skeleton_fusion::core
