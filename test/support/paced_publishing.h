// Paces a publishing loop of the rostests that flood a topic: sleeps until the next tick of
// `period` after `*next` and advances it; when the loop has fallen more than 0.1 s behind (a
// loaded machine), it starts again from now instead of bursting to catch up.
#pragma once

#include <ros/time.h>

namespace skeleton_fusion::test {

inline void waitForNextTick(ros::WallTime* next, const ros::WallDuration& period) {
  *next += period;
  const ros::WallTime now = ros::WallTime::now();
  if (*next > now) {
    (*next - now).sleep();
  } else if (now - *next > ros::WallDuration(0.1)) {
    *next = now;  // behind: no burst to catch up
  }
}

}  // namespace skeleton_fusion::test
