// What every fuzz target shares (header-only): the fuzzer's bytes read as typed fields, and the
// bytes as a file for the loaders that take a path.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace skeleton_fusion::fuzz {

// Reads the fuzzer's bytes front to back; past the end every read gives zero (so that any
// input, the empty one included, is a complete sequence of fields).
class FuzzInput {
 public:
  FuzzInput(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool empty() const { return offset_ >= size_; }
  uint8_t byte() { return offset_ < size_ ? data_[offset_++] : 0; }
  template <typename T>
  T raw() {  // T's bytes as they come: any bit pattern, NaN and infinities included
    uint8_t bytes[sizeof(T)] = {};
    for (uint8_t& b : bytes) b = byte();
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }
  // A number in [0, bound).
  uint32_t below(uint32_t bound) { return bound == 0 ? 0 : raw<uint32_t>() % bound; }
  // Up to max_length bytes, the length first.
  std::string text(size_t max_length) {
    const size_t length = below(static_cast<uint32_t>(max_length + 1));
    std::string result;
    for (size_t k = 0; k < length; ++k) result.push_back(static_cast<char>(byte()));
    return result;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t offset_ = 0;
};

// The input as a file of the given extension, for loaders that take a path: one file per
// process, rewritten at each input, removed at exit.
class InputFile {
 public:
  explicit InputFile(const std::string& extension) {
    path_ = (std::filesystem::temp_directory_path() /
             ("skeleton_fusion_fuzz_" + std::to_string(::getpid()) + extension)).string();
  }
  ~InputFile() { std::filesystem::remove(path_); }
  const std::string& write(const uint8_t* data, size_t size) {
    std::ofstream(path_, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path_;
  }

 private:
  std::string path_;
};

}  // namespace skeleton_fusion::fuzz
