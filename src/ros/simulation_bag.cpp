#include "skeleton_fusion/ros/simulation_bag.h"

#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>

#include "skeleton_fusion/ros/simulation_messages.h"
#include "skeleton_fusion/sim/motion_source.h"

namespace skeleton_fusion {

SimulationBagSummary writeSimulationBag(const SimulationBagOptions& options,
                                        const std::function<void(long, long)>& progress) {
  const sim::RigConfig rig = sim::loadRigConfig(options.rig_file);
  const sim::NiteErrorParams errors = sim::loadNiteErrorParams(options.errors_file);
  sim::MotionSourceOptions motion_options;
  motion_options.duration = options.duration;
  motion_options.seed = options.seed;
  const sim::Motion motion = sim::loadMotionSource(options.motion, motion_options);
  sim::SimulatorOptions simulator_options;
  simulator_options.seed = options.seed;
  simulator_options.depth_images = options.depth;
  sim::RigSimulator simulator(rig, errors, motion, simulator_options);

  rosbag::Bag bag(options.output, rosbag::bagmode::Write);
  // Masks are mostly background: LZ4 shrinks them about tenfold at little cost.
  bag.setCompression(options.compress ? rosbag::compression::LZ4 : rosbag::compression::Uncompressed);
  tf2_msgs::TFMessage tf_static;
  tf_static.transforms = sensorTransforms(rig, simulationTime(0.0));
  bag.write("/tf_static", simulationTime(0.0), tf_static);

  SimulationBagSummary summary;
  summary.motion_name = motion.name;
  summary.duration = motion.duration();
  summary.sensors = static_cast<int>(rig.sensors.size());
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
    bag.write(ns + "/user_mask", when, userMaskMessage(capture, sensor));
    bag.write(ns + "/camera_info", when, cameraInfoMessage(capture, sensor));
    if (options.depth) bag.write(ns + "/depth/image_raw", when, depthMessage(capture, sensor));
    ++summary.captures;
    if (progress) progress(summary.captures, total);
  }
  writeMocapUntil(motion.duration());
  bag.close();
  return summary;
}

}  // namespace skeleton_fusion
