#include "skeleton_fusion/ros/bag_file.h"

#include <rosbag/exceptions.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace skeleton_fusion {

namespace {

// What every bag of format 2.0 starts with (rosbag's version line).
const std::string kBagVersionLine = "#ROSBAG V2.0";

}  // namespace

void openBagForReading(const std::string& path, rosbag::Bag* bag) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) throw std::runtime_error(path + ": no such file");
  if (std::filesystem::is_directory(status)) {
    throw std::runtime_error(path + ": is a folder, not a bag file");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size == 0) {
    throw std::runtime_error(path + ": the file is empty (0 bytes), not a ROS bag: was the "
                             "recording started at all?");
  }
  std::ifstream stream(path, std::ios::binary);
  std::string first_line;
  std::getline(stream, first_line);
  if (!stream && first_line.empty()) throw std::runtime_error(path + ": cannot be read");
  if (first_line.rfind(kBagVersionLine, 0) != 0) {
    const bool old_format = first_line.rfind("#ROSBAG V1", 0) == 0;
    throw std::runtime_error(
        path + ": not a ROS bag: it does not start with " + kBagVersionLine +
        (old_format ? " but with " + first_line + " (an old format: run `rosbag fix` on it first)"
                    : " (another kind of file?)"));
  }
  try {
    bag->open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagUnindexedException&) {
    throw std::runtime_error(path + ": the bag has no index: the recording was not closed "
                             "(killed?); `rosbag reindex " + path + "` rebuilds it");
  } catch (const rosbag::BagIOException& io) {
    throw std::runtime_error(path + ": the bag ends early (" + std::to_string(size) +
                             " bytes; " + io.what() + "): it was not closed, or was cut when "
                             "copied; `rosbag reindex " + path + "` recovers what it holds");
  } catch (const rosbag::BagException& other) {
    throw std::runtime_error(path + ": not a readable ROS bag: " + other.what());
  }
}

}  // namespace skeleton_fusion
