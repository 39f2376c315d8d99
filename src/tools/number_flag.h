// The command-line tools' reading of a numeric flag's value: the whole text must be a number,
// else a message on stderr names the tool, the flag and the text.
#pragma once

#include <cstdlib>
#include <iostream>
#include <string>

namespace skeleton_fusion {

inline bool parseNumberFlag(const char* tool, const std::string& flag, const std::string& text,
                            double* value) {
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') {
    std::cerr << tool << ": " << flag << " needs a number, not '" << text << "'\n";
    return false;
  }
  return true;
}

}  // namespace skeleton_fusion
