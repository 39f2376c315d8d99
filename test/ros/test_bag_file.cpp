// openBagForReading: every kind of file that is not a readable bag is refused with the file's
// name, the reason in a user's terms and what to do; a good bag opens.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <std_msgs/String.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "skeleton_fusion/ros/bag_file.h"
#include "temp_dir.h"

namespace sf = skeleton_fusion;

namespace {

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string refusalOf(const std::string& path) {
  rosbag::Bag bag;
  try {
    sf::openBagForReading(path, &bag);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST(BagFile, EveryUnreadableFileIsRefusedSayingWhatAndWhatToDo) {
  sf::test::TempDir dir;
  // A good bag of a few messages, and cuts of it.
  const std::string good = dir.path("good.bag");
  {
    rosbag::Bag bag(good, rosbag::bagmode::Write);
    std_msgs::String message;
    message.data = std::string(2000, 'x');
    for (int i = 0; i < 50; ++i) bag.write("/chatter", ros::Time(1.0 + i), message);
  }
  std::ifstream stream(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 100000u);

  struct Case {
    std::string name;
    std::string content;  // written to <name>; "-" writes nothing (the file is missing)
    std::vector<std::string> fragments;
  };
  std::filesystem::create_directory(dir.path("folder.bag"));
  const std::vector<Case> cases = {
      {"missing.bag", "-", {"missing.bag", "no such file"}},
      {"folder.bag", "-", {"folder.bag", "is a folder"}},
      {"empty.bag", "", {"empty.bag", "empty (0 bytes)", "not a ROS bag"}},
      {"text.bag", "x,y,z\n1,2,3\n", {"text.bag", "not a ROS bag", "#ROSBAG V2.0"}},
      {"binary.bag", std::string("\x89PNG\r\n\x1a\n\0\0\0", 11), {"binary.bag", "not a ROS bag"}},
      {"old.bag", "#ROSBAG V1.2\nrest", {"old.bag", "#ROSBAG V1.2", "rosbag fix"}},
      {"version_only.bag", "#ROSBAG V2.0\n", {"version_only.bag", "rosbag reindex"}},
      {"half.bag", bytes.substr(0, bytes.size() / 2), {"half.bag", "rosbag reindex"}},
      {"cut_end.bag", bytes.substr(0, bytes.size() - 10), {"cut_end.bag", "rosbag reindex"}},
  };
  for (const Case& c : cases) {
    const std::string path = dir.path(c.name);
    if (c.content != "-") writeBytes(path, c.content);
    const std::string refusal = refusalOf(path);
    ASSERT_FALSE(refusal.empty()) << c.name << " was opened";
    for (const std::string& fragment : c.fragments) {
      EXPECT_NE(refusal.find(fragment), std::string::npos) << c.name << ": " << refusal;
    }
  }
  EXPECT_EQ(refusalOf(good), "");
}
