// A fresh directory for files a test writes, removed with the object (header-only, for any test).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace skeleton_fusion::test {

class TempDir {
 public:
  TempDir() {
    const std::string name =
        "skeleton_fusion_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++);
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `text` as the file `name` in the directory; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = path_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

}  // namespace skeleton_fusion::test
