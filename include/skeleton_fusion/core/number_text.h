// A number as the core's warnings print it.
#pragma once

#include <sstream>
#include <string>

namespace skeleton_fusion::core {

// `value` with `significant_digits` digits (the stream default is 6; a stamp needs 12 to read
// to the millisecond: 1797362652.83, not 1.79736e+09).
inline std::string numberText(double value, int significant_digits = 6) {
  std::ostringstream text;
  text.precision(significant_digits);
  text << value;
  return text.str();
}

}  // namespace skeleton_fusion::core
