// The command-line tools' progress report on stderr: a bar redrawn in place on a terminal, a
// line every 10 % otherwise (a log file stays short).
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace skeleton_fusion {

class ProgressBar {
 public:
  explicit ProgressBar(std::string unit) : unit_(std::move(unit)), terminal_(isatty(2) != 0) {}

  void update(long done, long total) {
    total = std::max(1L, total);
    const int percent = static_cast<int>(100 * done / total);
    if (percent == last_percent_ || (!terminal_ && percent % 10 != 0)) return;
    last_percent_ = percent;
    std::fprintf(stderr, "%s[%-25s] %3d%% %ld/%ld %s%s", terminal_ ? "\r" : "",
                 std::string(percent / 4, '#').c_str(), percent, done, total, unit_.c_str(),
                 terminal_ ? (done >= total ? "\n" : "") : "\n");
  }

 private:
  std::string unit_;
  bool terminal_;
  int last_percent_ = -1;
};

}  // namespace skeleton_fusion
