// Smooth transitions for the procedural motions: C1 curves that start and end at rest.
#pragma once

#include <algorithm>

namespace skeleton_fusion::sim {

// 0 for x <= 0, 1 for x >= 1, 3x^2 - 2x^3 between: continuous with zero slope at both ends, so
// a motion eased by it starts and stops without a jump in velocity.
inline double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// The integral of smoothstep from 0 to x (x clamped to [0, 1]): x^3 - x^4 / 2, 1/2 at x = 1.
inline double smoothstepIntegral(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (1.0 - 0.5 * x);
}

}  // namespace skeleton_fusion::sim
