// The fuzz targets' main outside libFuzzer (the normal build): runs LLVMFuzzerTestOneInput once
// on every file named, and on every file of every directory named (the seeds and the kept crash
// inputs of test/fuzz/), so that the normal suite replays them. Exits 1 when none was found: a
// directory that lost its files is a mistake, not a pass. A crash is the failure.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {
void runOn(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  std::printf("replaying %s (%zu bytes)\n", file.c_str(), bytes.size());
  std::fflush(stdout);  // a crash then names its input
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}
}  // namespace

int main(int argc, char** argv) {
  int count = 0;
  for (int k = 1; k < argc; ++k) {
    const std::filesystem::path path(argv[k]);
    if (std::filesystem::is_directory(path)) {
      std::vector<std::filesystem::path> files;
      for (const auto& entry : std::filesystem::directory_iterator(path)) {
        if (entry.is_regular_file() && entry.path().filename() != "README.md") files.push_back(entry.path());
      }
      std::sort(files.begin(), files.end());
      for (const auto& file : files) runOn(file), ++count;
    } else if (std::filesystem::is_regular_file(path)) {
      runOn(path), ++count;
    } else {
      std::fprintf(stderr, "fuzz replay: %s is neither a file nor a directory\n", argv[k]);
      return 1;
    }
  }
  if (count == 0) {
    std::fprintf(stderr, "fuzz replay: no input files under the paths given; give the seed corpus\n");
    return 1;
  }
  std::printf("fuzz replay: %d inputs, no crash\n", count);
  return 0;
}
