# All skeletons seen in one frame. stamp = capture time; frame_id = frame of every position.
std_msgs/Header header
Skeleton[] skeletons
