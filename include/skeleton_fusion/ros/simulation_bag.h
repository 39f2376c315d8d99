// Writes the bag a real multi-Xtion rig would record, from the simulator, as fast as it can.
// Topics: <sensor>/skeletons, <sensor>/user_mask, <sensor>/camera_info (one stamp per capture),
// <sensor>/depth/image_raw (optional), /mocap/skeletons (ground truth), /tf_static.
#pragma once

#include <functional>
#include <string>

#include "skeleton_fusion/sim/simulation_spec.h"

namespace skeleton_fusion {

struct SimulationBagOptions {
  sim::SimulationSpec simulation;  // depth_images: also write <sensor>/depth/image_raw
  std::string output;
  double mocap_rate = 120.0;       // Hz of /mocap/skeletons
  bool compress = true;            // LZ4 chunks
};

struct SimulationBagSummary {
  std::string motion_name;
  double duration = 0.0;  // s of motion simulated
  int sensors = 0;
  long captures = 0;
  long mocap_frames = 0;
};

// progress(done, total) is called after each capture. Throws std::exception subclasses with a
// message naming the bad file, key or value.
SimulationBagSummary writeSimulationBag(const SimulationBagOptions& options,
                                        const std::function<void(long, long)>& progress = nullptr);

}  // namespace skeleton_fusion
