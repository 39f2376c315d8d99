// Opening a bag to read, with rosbag's errors said in a user's terms: which file, what is wrong
// with it, and what to do ("Error reading version line" becomes "not a ROS bag: it does not
// start with #ROSBAG V2.0").
#pragma once

#include <rosbag/bag.h>

#include <string>

namespace skeleton_fusion {

// Opens `path` into *bag for reading. Throws std::runtime_error naming the file and the reason:
// no such file, a folder, an empty file, not a ROS bag (another format, or garbage), a bag that
// ends before its index (the recording was not closed: `rosbag reindex`), or rosbag's own
// message when none of these.
void openBagForReading(const std::string& path, rosbag::Bag* bag);

}  // namespace skeleton_fusion
