<?xml version="1.0"?>
<package format="3">
  <name>skeleton_fusion</name>
  <version>0.1.0</version>
  <description>
    Markerless human motion capture with several depth sensors: fuses the NiTE skeletons and user
    masks of several ASUS Xtions into one skeleton with per-joint Kalman filters and a Viterbi
    smoother scored by silhouette reprojection (Masse et al., RFIA 2014).
  </description>
  <maintainer email="skeleton_fusion@example.org">skeleton_fusion developers</maintainer>
  <license>BSD-3-Clause</license>

  <!-- Every key resolves with rosdep on Ubuntu / ROS Noetic; scripts/setup installs the same
       set by Debian package name (no rosdep index offline). -->
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>pkg-config</build_depend>
  <build_depend>message_generation</build_depend>

  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>message_filters</depend>
  <depend>rosbag</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>std_srvs</depend>
  <depend>boost</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libopenni2-dev</depend>
  <depend>libopencv-dev</depend>

  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>bond</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
