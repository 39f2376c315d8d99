#include <gtest/gtest.h>

#include <cmath>

#include "skeleton_fusion/core/recent_samples.h"

using skeleton_fusion::core::RecentSamples;

TEST(RecentSamples, PercentilesInterpolateBetweenOrderStatistics) {
  RecentSamples samples(100);
  for (int v = 100; v >= 1; --v) samples.add(v);  // 1..100, in reverse order
  EXPECT_DOUBLE_EQ(samples.percentile(0), 1.0);
  EXPECT_DOUBLE_EQ(samples.percentile(50), 50.5);
  EXPECT_DOUBLE_EQ(samples.percentile(99), 99.01);  // rank 98.01 between 99 and 100
  EXPECT_DOUBLE_EQ(samples.percentile(100), 100.0);
  EXPECT_DOUBLE_EQ(samples.max(), 100.0);
}

TEST(RecentSamples, KeepsOnlyTheLastCapacityValues) {
  RecentSamples samples(4);
  for (int v = 1; v <= 10; ++v) samples.add(v);  // keeps 7, 8, 9, 10
  EXPECT_EQ(samples.count(), 4u);
  EXPECT_DOUBLE_EQ(samples.percentile(0), 7.0);
  EXPECT_DOUBLE_EQ(samples.percentile(50), 8.5);
  samples.clear();
  EXPECT_EQ(samples.count(), 0u);
  EXPECT_TRUE(std::isnan(samples.percentile(50)));
  EXPECT_THROW(RecentSamples(0), std::invalid_argument);
}
