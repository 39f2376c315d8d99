#include "skeleton_fusion/sim/motion_source.h"

#include <stdexcept>

#include "skeleton_fusion/sim/bvh_loader.h"
#include "skeleton_fusion/sim/procedural_motion.h"

namespace skeleton_fusion::sim {

namespace {
const std::string kBuiltinPrefix = "builtin:";

Motion cut(Motion motion, double duration) {
  if (duration <= 0.0 || duration >= motion.duration()) return motion;
  const size_t frames = static_cast<size_t>(duration / motion.frame_period + 1e-9) + 1;
  motion.frames.resize(std::max<size_t>(2, frames));
  return motion;
}
}  // namespace

// s; a BVH clip longer than this is only simulated with a duration (simulate_rig's bound).
constexpr double kMaxMotionDuration = 3600.0;

Motion loadMotionSource(const std::string& spec, const MotionSourceOptions& options) {
  if (!(options.rate > 0.0)) {
    throw std::invalid_argument("motion rate " + std::to_string(options.rate) + " Hz must be positive");
  }
  if (spec.rfind(kBuiltinPrefix, 0) == 0) {
    // A shorter time than the motion's own is its beginning; a longer one, the motion made so
    // long (more laps, more squats).
    const std::string name = spec.substr(kBuiltinPrefix.size());
    ProceduralOptions procedural;
    procedural.rate = options.rate;
    procedural.seed = options.seed;
    Motion motion = makeProceduralMotion(name, procedural);
    if (options.duration <= motion.duration()) return cut(std::move(motion), options.duration);
    procedural.duration = options.duration;
    return makeProceduralMotion(name, procedural);
  }
  Motion motion = loadBvh(spec, options.bvh);
  if (options.duration <= 0.0 && motion.duration() > kMaxMotionDuration) {
    throw std::invalid_argument(spec + ": the clip lasts " + std::to_string(long(motion.duration())) +
                                " s; at most " + std::to_string(long(kMaxMotionDuration)) +
                                " s are simulated: give a duration (--duration S) to take its beginning");
  }
  if (options.centre) motion = centredOnOrigin(motion);
  // Only what is kept is resampled (a frame past the end for the last interpolation).
  if (options.duration > 0.0 && motion.duration() > options.duration + motion.frame_period) {
    motion = cut(std::move(motion), options.duration + motion.frame_period);
  }
  return cut(resampled(motion, options.rate), options.duration);
}

}  // namespace skeleton_fusion::sim
