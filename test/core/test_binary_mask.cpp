#include <gtest/gtest.h>

#include <random>

#include "skeleton_fusion/core/binary_mask.h"

using namespace skeleton_fusion::core;

TEST(BinaryMask, PrefixCountsAgreeWithDirectCounting) {
  const unsigned seed = 7;
  std::mt19937 random(seed);
  BinaryMask mask(37, 11);
  for (uint8_t& pixel : mask.pixels) pixel = random() % 3 == 0;
  const RowPrefixCounts counts(mask);
  EXPECT_EQ(counts.total(), mask.area());
  for (int trial = 0; trial < 200; ++trial) {
    const int y = random() % mask.height;
    int a = random() % (mask.width + 1), b = random() % (mask.width + 1);
    if (a > b) std::swap(a, b);
    int expected = 0;
    for (int x = a; x < b; ++x) expected += mask.at(x, y);
    ASSERT_EQ(counts.countInRow(y, a, b), expected) << "seed " << seed << " row " << y;
  }
}

// The running counts are built eight pixels at a time from the box of the set pixels: a box
// starting at an odd column, any non-zero byte counted as set (a mask of 255s, say).
TEST(BinaryMask, PrefixCountsCountAnyNonZeroByteFromAnUnalignedBox) {
  const unsigned seed = 11;
  std::mt19937 random(seed);
  const uint8_t values[] = {1, 2, 128, 255};
  BinaryMask mask(41, 12);
  for (int y = 2; y < 10; ++y) {
    for (int x = 5; x < 31; ++x) {
      if (random() % 2 == 0) mask.set(x, y, values[random() % 4]);
    }
  }
  const RowPrefixCounts counts(mask);
  int total = 0;
  for (int y = 0; y < mask.height; ++y) {
    for (int a = 0; a <= mask.width; ++a) {
      int expected = 0;
      for (int b = a; b <= mask.width; ++b) {
        ASSERT_EQ(counts.countInRow(y, a, b), expected)
            << "seed " << seed << " row " << y << " columns " << a << ".." << b;
        if (b < mask.width) expected += mask.at(b, y) != 0 ? 1 : 0;
      }
      if (a == 0) total += expected;
    }
  }
  EXPECT_EQ(counts.total(), total);
}

TEST(BinaryMask, DownsampleSetsBlocksAtLeastHalfFull) {
  BinaryMask mask(4, 2);
  // Left 2x2 block: 2 of 4 set (half: set); right block: 1 of 4 (not set).
  mask.set(0, 0);
  mask.set(1, 1);
  mask.set(3, 0);
  const BinaryMask small = downsampleMask(mask, 2);
  ASSERT_EQ(small.width, 2);
  ASSERT_EQ(small.height, 1);
  EXPECT_EQ(small.at(0, 0), 1);
  EXPECT_EQ(small.at(1, 0), 0);
  EXPECT_THROW(downsampleMask(mask, 0), std::invalid_argument);
}

TEST(BinaryMask, XorCountsPixelsSetInExactlyOne) {
  BinaryMask a(3, 3), b(3, 3);
  a.set(0, 0);
  a.set(1, 1);
  b.set(1, 1);
  b.set(2, 2);
  b.set(2, 1);
  EXPECT_EQ(xorCount(a, b), 3);
  EXPECT_THROW(xorCount(a, BinaryMask(2, 3)), std::invalid_argument);
}

TEST(BinaryMask, LabelImageGivesOneUsersPixels) {
  // 3x2 image in a buffer with a row stride of 4 bytes (one padding byte per row).
  const uint8_t labels[] = {0, 2, 1, 9, 2, 2, 0, 9};
  const BinaryMask mask = maskOfLabel(labels, 3, 2, 4, 2);
  EXPECT_EQ(mask.area(), 3);
  EXPECT_EQ(mask.at(1, 0), 1);
  EXPECT_EQ(mask.at(2, 0), 0);
  EXPECT_EQ(mask.at(0, 1), 1);
}
