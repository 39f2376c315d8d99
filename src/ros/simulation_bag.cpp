#include "skeleton_fusion/ros/simulation_bag.h"

#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <stdexcept>

#include "skeleton_fusion/ros/simulation_messages.h"

namespace skeleton_fusion {

SimulationBagSummary writeSimulationBag(const SimulationBagOptions& options,
                                        const std::function<void(long, long)>& progress) {
  if (!(options.mocap_rate > 0.0)) {
    throw std::invalid_argument("MoCap rate " + std::to_string(options.mocap_rate) +
                                " Hz must be positive");
  }
  sim::RigSimulator simulator = sim::makeSimulator(options.simulation);
  const sim::RigConfig& rig = simulator.rig();
  const bool depth = options.simulation.depth_images;

  rosbag::Bag bag(options.output, rosbag::bagmode::Write);
  // Masks are mostly background: LZ4 shrinks them about tenfold at little cost.
  bag.setCompression(options.compress ? rosbag::compression::LZ4 : rosbag::compression::Uncompressed);
  tf2_msgs::TFMessage tf_static;
  tf_static.transforms = sensorTransforms(rig, simulationTime(0.0));
  bag.write("/tf_static", simulationTime(0.0), tf_static, latchedTfStaticHeader());

  SimulationBagSummary summary;
  summary.motion_name = simulator.personCount() == 1 ? simulator.motion().name : simulator.sceneName();
  summary.people = simulator.personCount();
  summary.duration = simulator.duration();
  summary.sensors = static_cast<int>(rig.sensors.size());
  summary.clock_offsets = simulator.clockOffsets();
  const long total = simulator.captureCount();
  auto writeMocapUntil = [&](double t) {
    for (double time = summary.mocap_frames / options.mocap_rate; time <= t;
         time = ++summary.mocap_frames / options.mocap_rate) {
      bag.write("/mocap/skeletons", simulationTime(time),
                mocapMessage(simulator.truthAt(time), time, rig.world_frame));
    }
  };
  sim::SensorCapture capture;
  while (simulator.next(&capture)) {
    writeMocapUntil(capture.capture_time);
    const sim::SensorConfig& sensor = rig.sensors[capture.sensor];
    // Recorded when stamped, as rosbag record on one clock would.
    const ros::Time when = simulationTime(std::max(0.0, capture.stamp));
    const std::string ns = "/" + sensor.name;
    bag.write(ns + "/skeletons", when, skeletonsMessage(capture, sensor));
    if (sensor.masks) {
      bag.write(ns + "/user_mask", when, userMaskMessage(capture, sensor));
      bag.write(ns + "/camera_info", when, cameraInfoMessage(capture, sensor));
    }
    if (depth) {
      bag.write(ns + "/depth/image_raw", when, depthMessage(capture, sensor));
      bag.write(ns + "/depth/camera_info", when, depthCameraInfoMessage(capture, sensor));
    }
    ++summary.captures;
    if (progress) progress(summary.captures, total);
  }
  writeMocapUntil(simulator.duration());
  bag.close();
  return summary;
}

}  // namespace skeleton_fusion
