#include "skeleton_fusion/core/binary_mask.h"

#include <algorithm>
#include <cstring>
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
  BinaryMask small;
  downsampleMaskInto(mask, factor, &small);
  return small;
}

void downsampleMaskInto(const BinaryMask& mask, int factor, BinaryMask* out) {
  if (factor < 1) {
    throw std::invalid_argument("downsampleMask: factor " + std::to_string(factor) +
                                " must be at least 1");
  }
  out->width = mask.width / factor;
  out->height = mask.height / factor;
  out->pixels.resize(static_cast<size_t>(out->width) * out->height);
  const int half_block = (factor * factor + 1) / 2;
  const int used_width = out->width * factor;
  // Column sums over the block's rows first (a straight, vectorisable pass), then per block.
  std::vector<uint16_t> column_sums(used_width);
  for (int out_y = 0; out_y < out->height; ++out_y) {
    std::fill(column_sums.begin(), column_sums.end(), 0);
    for (int dy = 0; dy < factor; ++dy) {
      const uint8_t* row = &mask.pixels[static_cast<size_t>(out_y * factor + dy) * mask.width];
      for (int x = 0; x < used_width; ++x) column_sums[x] += row[x] != 0 ? 1 : 0;
    }
    uint8_t* out_row = &out->pixels[static_cast<size_t>(out_y) * out->width];
    for (int out_x = 0; out_x < out->width; ++out_x) {
      int sum = 0;
      for (int dx = 0; dx < factor; ++dx) sum += column_sums[out_x * factor + dx];
      out_row[out_x] = sum >= half_block ? 1 : 0;
    }
  }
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

void RowPrefixCounts::assign(const BinaryMask& mask) {
  width_ = mask.width;
  height_ = mask.height;
  total_ = 0;
  // Bounding box of the set pixels, from a per-row and a per-column OR taken 8 bytes at a time
  // (a search from both ends of each row cost more than the counts themselves).
  const int words = width_ / 8;
  column_any_.assign(width_, 0);
  column_words_.assign(words, 0);
  box_y_begin_ = height_;
  box_y_end_ = 0;
  for (int y = 0; y < height_; ++y) {
    const uint8_t* row = &mask.pixels[static_cast<size_t>(y) * width_];
    uint64_t any = 0;
    for (int w = 0; w < words; ++w) {
      uint64_t word;
      std::memcpy(&word, row + 8 * w, sizeof(word));
      any |= word;
      column_words_[w] |= word;
    }
    for (int x = 8 * words; x < width_; ++x) {
      any |= row[x];
      column_any_[x] |= row[x];
    }
    if (any == 0) continue;
    box_y_begin_ = std::min(box_y_begin_, y);
    box_y_end_ = y + 1;
  }
  for (int w = 0; w < words; ++w) {
    std::memcpy(&column_any_[8 * w], &column_words_[w], sizeof(uint64_t));
  }
  box_x_begin_ = 0;
  while (box_x_begin_ < width_ && column_any_[box_x_begin_] == 0) ++box_x_begin_;
  box_x_end_ = width_;
  while (box_x_end_ > box_x_begin_ && column_any_[box_x_end_ - 1] == 0) --box_x_end_;
  if (box_y_end_ == 0) {  // empty mask
    box_x_begin_ = box_x_end_ = box_y_begin_ = box_y_end_ = 0;
  }
  box_stride_ = box_x_end_ - box_x_begin_ + 1;
  prefix_.resize(static_cast<size_t>(box_y_end_ - box_y_begin_) * box_stride_);
  // Eight pixels at a time: each byte made 0 or 1 (any set bit of it ORed down into bit 0),
  // then one multiplication leaves in byte i the count of bytes 0..i (byte 0 is the first
  // pixel on a little-endian machine).
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the running counts read words little-endian");
  constexpr uint64_t kLowBits = 0x0101010101010101ULL;
  for (int y = box_y_begin_; y < box_y_end_; ++y) {
    const uint8_t* row = &mask.pixels[static_cast<size_t>(y) * width_];
    int* out = &prefix_[static_cast<size_t>(y - box_y_begin_) * box_stride_] - box_x_begin_ + 1;
    int running = 0;
    out[box_x_begin_ - 1] = 0;
    int x = box_x_begin_;
    for (; x + 8 <= box_x_end_; x += 8) {
      uint64_t word;
      std::memcpy(&word, row + x, sizeof(word));
      word |= word >> 4;
      word |= word >> 2;
      word |= word >> 1;
      const uint64_t sums = (word & kLowBits) * kLowBits;
      for (int i = 0; i < 8; ++i) out[x + i] = running + static_cast<int>((sums >> (8 * i)) & 0xff);
      running += static_cast<int>(sums >> 56);
    }
    for (; x < box_x_end_; ++x) {
      running += row[x] != 0 ? 1 : 0;
      out[x] = running;
    }
    total_ += running;
  }
}

}  // namespace skeleton_fusion::core
