#include "skeleton_fusion/sim/simulation_spec.h"

#include <stdexcept>

#include "skeleton_fusion/sim/motion_source.h"

namespace skeleton_fusion::sim {

RigSimulator makeSimulator(const SimulationSpec& spec) {
  RigConfig rig = loadRigConfig(spec.rig_file);
  if (spec.rate < 0.0 || spec.rate > 1000.0) {
    throw std::invalid_argument("rate " + std::to_string(spec.rate) + " Hz is outside 0..1000");
  }
  if (spec.rate > 0.0) {
    for (SensorConfig& sensor : rig.sensors) sensor.rate = spec.rate;
  }
  for (const std::string& name : spec.sensors_without_masks) {
    bool found = false;
    for (SensorConfig& sensor : rig.sensors) {
      if (name != "all" && sensor.name != name) continue;
      sensor.masks = false;
      found = true;
    }
    if (!found) {
      std::string names;
      for (const SensorConfig& sensor : rig.sensors) names += (names.empty() ? "" : ", ") + sensor.name;
      throw std::invalid_argument("no sensor " + name + " to take the masks from in " +
                                  spec.rig_file + " (its sensors: " + names + "; or all)");
    }
  }
  const bool from_file = !spec.scene_file.empty();
  const Scene scene = from_file ? loadScene(spec.scene_file) : sceneOfMotions(spec.motions, spec.duration);
  std::vector<PlacedMotion> people;
  for (size_t p = 0; p < scene.people.size(); ++p) {
    ScenePerson person = scene.people[p];
    const std::string where = from_file ? spec.scene_file + ": people[" + std::to_string(p) + "]: " : "";
    if (from_file && spec.duration > 0.0) {
      if (person.start >= spec.duration) {
        throw std::invalid_argument(where + "starts at " + std::to_string(person.start) +
                                    " s, after the duration " + std::to_string(spec.duration) + " s");
      }
      person.stop = std::min(person.stop, spec.duration);
    }
    MotionSourceOptions motion_options;
    motion_options.duration = person.motion_duration;
    motion_options.seed = spec.seed + static_cast<unsigned>(p);
    motion_options.centre = spec.centre_bvh;
    motion_options.bvh = spec.bvh;
    try {
      people.emplace_back(person, loadMotionSource(person.motion, motion_options));
    } catch (const std::exception& error) {
      if (!from_file) throw;
      throw std::runtime_error(where + error.what());
    }
  }
  SimulatorOptions options;
  options.seed = spec.seed;
  options.depth_images = spec.depth_images;
  options.phase_max = spec.phase_spread;
  options.scene_name = scene.name;
  return RigSimulator(rig, loadNiteErrorParams(spec.errors_file), std::move(people), options);
}

}  // namespace skeleton_fusion::sim
