#include "skeleton_fusion/core/input_cleaner.h"

#include <algorithm>
#include <cmath>

#include "skeleton_fusion/core/number_text.h"

namespace skeleton_fusion::core {

namespace {

std::string sizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

bool hasPixel(const BinaryMask& mask) {
  return std::any_of(mask.pixels.begin(), mask.pixels.end(), [](uint8_t pixel) { return pixel != 0; });
}

}  // namespace

void InputCleaner::clean(const std::vector<SensorInput>& inputs,
                         std::vector<CleanSensor>* sensors, std::vector<std::string>* warnings) {
  sensors->resize(inputs.size());
  for (size_t k = 0; k < inputs.size(); ++k) {
    const SensorInput& input = inputs[k];
    CleanSensor& sensor = (*sensors)[k];
    const std::string name =
        "sensor " + (input.name.empty() ? std::to_string(k) : input.name) + ": ";
    const CameraIntrinsics& intrinsics = input.camera.intrinsics();
    const std::string camera_error = intrinsics.validationError();
    sensor.mask_usable = false;
    if (!camera_error.empty()) {
      if (!input.mask.empty()) {
        warnings->push_back(name + "camera " + camera_error + "; its mask is ignored");
        ++counts_.rejected_masks;
      }
    } else if (!input.mask.empty() &&
               (input.mask.width != intrinsics.width || input.mask.height != intrinsics.height)) {
      warnings->push_back(name + "mask of " + sizeText(input.mask.width, input.mask.height) +
                          " does not match its camera's " +
                          sizeText(intrinsics.width, intrinsics.height) + "; the mask is ignored");
      ++counts_.rejected_masks;
    } else if (!input.mask.empty() && !hasPixel(input.mask)) {
      // NiTE's label of this user has no pixel (the user map lost them, or a driver labels
      // the map otherwise). Scored against nothing, eq. 5 has no denominator and every
      // hypothesis would be equally wrong; the sensor says nothing of this person's outline,
      // so it is left out of the observation term, exactly as a sensor without masks.
      if (input.has_skeleton) {
        warnings->push_back(name + "user mask of " + sizeText(input.mask.width, input.mask.height) +
                            " has no pixel of the person; fused without it (no observation term from this sensor)");
        ++counts_.empty_masks;
      }
    } else {
      sensor.mask_usable = !input.mask.empty();
    }

    sensor.has_skeleton = input.has_skeleton;
    if (!sensor.has_skeleton) continue;
    sensor.skeleton = input.skeleton;
    Skeleton& skeleton = sensor.skeleton;
    for (int joint = 0; joint < kJointCount; ++joint) {
      double& confidence = skeleton.confidences[joint];
      if (!skeleton.positions[joint].allFinite()) {
        if (confidence != 0.0) {
          warnings->push_back(name + "joint " + jointName(joint) +
                              " is not finite; that joint is ignored");
          ++counts_.invalid_joints;
        }
        confidence = 0.0;
        skeleton.positions[joint].setZero();
      } else if (!(confidence >= 0.0 && confidence <= 1.0)) {
        warnings->push_back(name + "confidence " + numberText(confidence) + " of joint " +
                            jointName(joint) + " is outside 0..1; clamped");
        ++counts_.clamped_confidences;
        confidence = std::isnan(confidence) ? 0.0 : std::min(1.0, std::max(0.0, confidence));
      }
    }
    if (skeleton.isValid(kTorso)) {  // the pose holds without intrinsics (no mask)
      const double torso_depth = input.camera.toCamera(skeleton.positions[kTorso]).z();
      if (torso_depth <= 0.0) {
        warnings->push_back(name + "skeleton's torso is behind its own camera (depth " +
                            numberText(torso_depth) + " m); the skeleton is ignored");
        ++counts_.rejected_skeletons;
        sensor.has_skeleton = false;
      }
    }
    if (skeleton.validJointCount() == 0) sensor.has_skeleton = false;
  }
}

}  // namespace skeleton_fusion::core
