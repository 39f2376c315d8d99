// The few pieces of JSON the reports write by hand (evaluate's report, calibrate_rig's):
// strings escaped, numbers in the classic locale.
#pragma once

#include <string>

namespace skeleton_fusion::eval {

// `value` with 10 significant digits, "1.5" whatever the process's locale; `missing` for NaN
// and infinities.
std::string decimalText(double value, const std::string& missing);

// A JSON string literal of `text`: quotes, backslashes and control characters escaped, UTF-8
// bytes passed through.
std::string jsonString(const std::string& text);

// A JSON number (decimalText), null for NaN and infinities.
std::string jsonNumber(double value);

}  // namespace skeleton_fusion::eval
