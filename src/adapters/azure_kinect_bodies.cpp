#include "skeleton_fusion/adapters/azure_kinect_bodies.h"

#include <array>
#include <stdexcept>

namespace skeleton_fusion::adapters {

namespace {
constexpr uint8_t kBackground = 255;  // K4ABT_BODY_INDEX_MAP_BACKGROUND
constexpr int kIdsPerBody = 100;      // marker id = body id * 100 + joint index
}  // namespace

std::vector<AzureKinectBody> bodiesFromMarkers(const std::vector<BodyMarker>& markers,
                                               int joint_count,
                                               std::vector<std::string>* problems) {
  std::vector<AzureKinectBody> bodies;
  for (const BodyMarker& marker : markers) {
    const int joint = marker.id % kIdsPerBody;
    if (marker.id < 0 || joint >= joint_count) {
      if (problems != nullptr) {
        problems->push_back("marker id " + std::to_string(marker.id) + ": " +
                            (marker.id < 0 ? std::string("negative")
                                           : "joint " + std::to_string(joint) +
                                                 " is not below the " +
                                                 std::to_string(joint_count) +
                                                 " joints of the map"));
      }
      continue;
    }
    const auto body_id = static_cast<uint32_t>(marker.id / kIdsPerBody);
    AzureKinectBody* body = nullptr;
    for (AzureKinectBody& known : bodies) {
      if (known.body_id == body_id) body = &known;
    }
    if (body == nullptr) {
      bodies.emplace_back();
      body = &bodies.back();
      body->body_id = body_id;
      body->joints.assign(joint_count, Eigen::Vector3d::Zero());
      body->present.assign(joint_count, false);
    }
    body->joints[joint] = marker.position;
    body->present[joint] = true;
  }
  return bodies;
}

uint16_t userIdOfBody(uint32_t body_id) {
  return static_cast<uint16_t>(body_id % kBackground + 1);
}

core::Skeleton skeletonOfBody(const AzureKinectBody& body, const core::JointMap& map,
                              double confidence) {
  std::vector<double> confidences(body.present.size(), 0.0);
  for (size_t joint = 0; joint < body.present.size(); ++joint) {
    if (body.present[joint]) confidences[joint] = confidence;
  }
  return core::applyJointMap(map, body.joints, confidences);
}

BodyIndexMapValues bodyIndexMapValuesFromName(const std::string& name) {
  if (name == "id") return BodyIndexMapValues::kBodyId;
  if (name == "index") return BodyIndexMapValues::kBodyIndex;
  throw std::invalid_argument("body index map values \"" + name +
                              "\": use \"id\" (the driver's map: body id mod 255) or \"index\" "
                              "(the SDK's raw map: the body's index in the frame)");
}

UserMask userMaskFromBodyIndexMap(const uint8_t* data, int width, int height, int step,
                                  BodyIndexMapValues values,
                                  const std::vector<AzureKinectBody>& bodies) {
  // Every pixel value's label, and whether a body of the frame has it, looked up once.
  std::array<uint8_t, 256> label{};
  std::array<bool, 256> known{};
  for (int value = 0; value < 255; ++value) {
    if (values == BodyIndexMapValues::kBodyId) {
      label[value] = static_cast<uint8_t>(value + 1);
    } else if (value < static_cast<int>(bodies.size())) {
      label[value] = static_cast<uint8_t>(userIdOfBody(bodies[value].body_id));
      known[value] = true;
    }
  }
  if (values == BodyIndexMapValues::kBodyId) {
    for (const AzureKinectBody& body : bodies) known[body.body_id % kBackground] = true;
  }
  label[kBackground] = 0;
  known[kBackground] = true;

  UserMask mask;
  mask.labels.resize(static_cast<size_t>(width) * height);
  for (int row = 0; row < height; ++row) {
    const uint8_t* in = data + static_cast<size_t>(row) * step;
    uint8_t* out = mask.labels.data() + static_cast<size_t>(row) * width;
    for (int column = 0; column < width; ++column) {
      out[column] = label[in[column]];
      if (!known[in[column]]) ++mask.unknown_pixels;
    }
  }
  return mask;
}

}  // namespace skeleton_fusion::adapters
