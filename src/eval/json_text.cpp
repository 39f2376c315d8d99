#include "skeleton_fusion/eval/json_text.h"

#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>

namespace skeleton_fusion::eval {

std::string decimalText(double value, const std::string& missing) {
  if (!std::isfinite(value)) return missing;
  std::ostringstream stream;
  stream.imbue(std::locale::classic());
  stream << std::setprecision(10) << value;
  return stream.str();
}

std::string jsonString(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': quoted += "\\\""; break;
      case '\\': quoted += "\\\\"; break;
      case '\b': quoted += "\\b"; break;
      case '\f': quoted += "\\f"; break;
      case '\n': quoted += "\\n"; break;
      case '\r': quoted += "\\r"; break;
      case '\t': quoted += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          static const char kHex[] = "0123456789abcdef";
          quoted += "\\u00";
          quoted += kHex[(c >> 4) & 0xf];
          quoted += kHex[c & 0xf];
        } else {
          quoted += c;  // UTF-8 bytes pass through
        }
    }
  }
  return quoted + "\"";
}

std::string jsonNumber(double value) { return decimalText(value, "null"); }

}  // namespace skeleton_fusion::eval
