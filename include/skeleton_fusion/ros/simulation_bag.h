// Writes the bag a real multi-Xtion rig would record, from the simulator, as fast as it can.
// Topics: <sensor>/skeletons (one Skeleton per tracked user, its sensor-local user id),
// <sensor>/user_mask (every user's label), <sensor>/camera_info (one stamp per capture),
// <sensor>/depth/image_raw (optional, 16UC1 mm) with <sensor>/depth/camera_info, /mocap/skeletons
// (ground truth: one Skeleton per person present, user_id = person index + 1), /tf_static.
#pragma once

#include <ros/message_traits.h>
#include <tf2_msgs/TFMessage.h>

#include <boost/make_shared.hpp>
#include <functional>
#include <string>
#include <vector>

#include "skeleton_fusion/sim/simulation_spec.h"

namespace skeleton_fusion {

struct SimulationBagOptions {
  sim::SimulationSpec simulation;  // depth_images: also write <sensor>/depth/{image_raw,camera_info}
  std::string output;
  double mocap_rate = 120.0;       // Hz of /mocap/skeletons
  bool compress = true;            // LZ4 chunks
};

struct SimulationBagSummary {
  std::string motion_name;  // one person: the motion's; several: the scene's name
  int people = 0;
  double duration = 0.0;  // s of motion (the scene) simulated
  int sensors = 0;
  long captures = 0;
  long mocap_frames = 0;
  std::vector<double> clock_offsets;  // s per sensor, SIMULATION TRUTH (tests of the calibration)
};

// The connection header of a latched /tf_static in a bag (as tf2's static broadcaster
// publishes it), so that rosbag play latches it too and a node that subscribes after the bag's
// first instant still gets the transforms. rosbag takes the type, md5sum and definition from
// a given header, so they are filled in.
inline boost::shared_ptr<ros::M_string> latchedTfStaticHeader() {
  auto header = boost::make_shared<ros::M_string>();
  (*header)["topic"] = "/tf_static";
  (*header)["type"] = ros::message_traits::datatype<tf2_msgs::TFMessage>();
  (*header)["md5sum"] = ros::message_traits::md5sum<tf2_msgs::TFMessage>();
  (*header)["message_definition"] = ros::message_traits::definition<tf2_msgs::TFMessage>();
  (*header)["callerid"] = "/skeleton_fusion";
  (*header)["latching"] = "1";
  return header;
}

// progress(done, total) is called after each capture. Throws std::exception subclasses with a
// message naming the bad file, key or value.
SimulationBagSummary writeSimulationBag(const SimulationBagOptions& options,
                                        const std::function<void(long, long)>& progress = nullptr);

}  // namespace skeleton_fusion
