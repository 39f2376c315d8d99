// Percentiles of the evaluation's figures: linear interpolation between order statistics at
// rank p * (n - 1) (numpy's default): 10, 20, ..., 100 have median 55 and p95 95.5.
#pragma once

#include <vector>

namespace skeleton_fusion::eval {

// `sorted` ascending; NaN when empty.
double percentile(const std::vector<double>& sorted, double p);
// Any order; NaN when empty.
double median(std::vector<double> values);

}  // namespace skeleton_fusion::eval
