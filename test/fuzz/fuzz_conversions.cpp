// Fuzz target: the message conversions (ros/conversions.h) on mutated captures. The empty input
// is a sound capture of one sensor (two skeletons, an 8x6 mono8 user mask labelling both,
// camera_info of the mask's size); each record of the input (a selector byte, then its value)
// changes one field of it: the mask's size, step, encoding, data, the camera_info's size and K,
// a skeleton's user_id, joint positions and confidences, the skeleton count, which messages
// are there, the sensor's pose and max_joint_distance. The conversions must take any capture
// or refuse it with std::invalid_argument; a joint they keep must lie within
// max_joint_distance of the sensor and be finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "fuzz_input.h"
#include "skeleton_fusion/ros/conversions.h"

namespace sf = skeleton_fusion;

namespace {

struct Capture {
  sf::SkeletonArray skeletons;
  sensor_msgs::Image mask;
  sensor_msgs::CameraInfo info;
  bool with_mask = true;
  bool with_info = true;
  Eigen::Isometry3d sensor_to_world = Eigen::Isometry3d::Identity();
  double max_joint_distance = 10.0;
};

// Two users side by side in an 8x6 label image, their skeletons 2 m in front of the sensor.
Capture soundCapture() {
  Capture capture;
  capture.skeletons.header.frame_id = "xtion1_depth_optical_frame";
  for (int user = 1; user <= 2; ++user) {
    sf::Skeleton skeleton;
    skeleton.user_id = static_cast<uint16_t>(user);
    for (int joint = 0; joint < sf::Skeleton::JOINT_COUNT; ++joint) {
      skeleton.positions[joint].x = (user == 1 ? -0.3 : 0.3) + 0.01 * joint;
      skeleton.positions[joint].y = -0.8 + 0.1 * joint;
      skeleton.positions[joint].z = 2.0;
      skeleton.confidences[joint] = 1.0f;
    }
    capture.skeletons.skeletons.push_back(skeleton);
  }
  sensor_msgs::Image& mask = capture.mask;
  mask.header.frame_id = "xtion1_depth_optical_frame";
  mask.width = 8;
  mask.height = 6;
  mask.step = 8;
  mask.encoding = "mono8";
  mask.data.assign(48, 0);
  for (int y = 1; y < 5; ++y) {
    mask.data[y * 8 + 2] = 1;
    mask.data[y * 8 + 5] = 2;
  }
  sensor_msgs::CameraInfo& info = capture.info;
  info.header.frame_id = "xtion1_depth_optical_frame";
  info.width = 8;
  info.height = 6;
  info.K = {7.1, 0.0, 3.5, 0.0, 7.1, 2.5, 0.0, 0.0, 1.0};
  return capture;
}

const char* const kEncodings[] = {"mono8", "8UC1", "mono16", "16UC1", "rgb8", "bgr8", "32FC1", "", "8UC3"};

void mutate(sf::fuzz::FuzzInput& input, Capture* capture) {
  sensor_msgs::Image& mask = capture->mask;
  std::vector<sf::Skeleton>& skeletons = capture->skeletons.skeletons;
  switch (input.byte() % 18) {
    case 0: mask.width = input.raw<uint16_t>() % 2048; break;
    case 1: mask.height = input.raw<uint16_t>() % 2048; break;
    case 2: mask.step = input.raw<uint32_t>(); break;
    case 3: mask.encoding = kEncodings[input.byte() % (sizeof(kEncodings) / sizeof(kEncodings[0]))]; break;
    case 4: mask.encoding = input.text(12); break;
    case 5: mask.data.resize(input.raw<uint16_t>() * 8u, 0); break;  // up to 512 KB
    case 6:
      if (!mask.data.empty()) mask.data[input.raw<uint32_t>() % mask.data.size()] = input.byte();
      break;
    case 7: capture->info.width = input.raw<uint16_t>() % 4096; break;
    case 8: capture->info.height = input.raw<uint16_t>() % 4096; break;
    case 9: capture->info.K[input.byte() % 9] = input.raw<double>(); break;
    case 10: {
      const size_t count = input.byte() % 9;
      while (skeletons.size() < count) skeletons.push_back(skeletons.empty() ? sf::Skeleton() : skeletons.back());
      skeletons.resize(count);
      break;
    }
    case 11:
      if (!skeletons.empty()) skeletons[input.byte() % skeletons.size()].user_id = input.raw<uint16_t>();
      break;
    case 12:
      if (!skeletons.empty()) {
        sf::Skeleton& skeleton = skeletons[input.byte() % skeletons.size()];
        geometry_msgs::Point& point = skeleton.positions[input.byte() % sf::Skeleton::JOINT_COUNT];
        const double value = input.raw<double>();
        switch (input.byte() % 3) {
          case 0: point.x = value; break;
          case 1: point.y = value; break;
          default: point.z = value; break;
        }
      }
      break;
    case 13:
      if (!skeletons.empty()) {
        sf::Skeleton& skeleton = skeletons[input.byte() % skeletons.size()];
        skeleton.confidences[input.byte() % sf::Skeleton::JOINT_COUNT] = input.raw<float>();
      }
      break;
    case 14: capture->with_mask = !capture->with_mask; break;
    case 15: capture->with_info = !capture->with_info; break;
    case 16: capture->max_joint_distance = input.raw<double>(); break;
    default:  // a finite sensor pose: the transform comes from TF, which holds no NaN
      capture->sensor_to_world.translation()[input.byte() % 3] = static_cast<double>(input.raw<int16_t>()) * 0.01;
      break;
  }
}

void require(bool condition, const std::string& what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz_conversions: %s\n", what.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sf::fuzz::FuzzInput input(data, size);
  Capture capture = soundCapture();
  while (!input.empty()) mutate(input, &capture);

  try {
    sf::masksFromLabelImage(capture.mask);
  } catch (const std::invalid_argument&) {
  }
  try {
    sf::intrinsicsFromCameraInfo(capture.info);
  } catch (const std::invalid_argument&) {
  }
  sf::CaptureProblems problems;
  sf::core::SensorFrame frame;
  try {
    frame = sf::sensorFrameFromMessages(capture.skeletons, capture.with_mask ? &capture.mask : nullptr,
                                        capture.with_info ? &capture.info : nullptr,
                                        capture.sensor_to_world, capture.max_joint_distance, &problems);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  sf::describeUnlabelledUsers(problems);
  sf::describeUsersWithoutPixels(problems);
  const Eigen::Vector3d sensor = capture.sensor_to_world.translation();
  for (const sf::core::SensorUser& user : frame.users) {
    require(user.mask.empty() || user.mask.pixels.size() == size_t(user.mask.width) * size_t(user.mask.height),
            "a mask's pixels are not its width x height");
    if (!user.has_skeleton) continue;
    for (int joint = 0; joint < sf::core::kJointCount; ++joint) {
      if (!user.skeleton.isValid(joint)) continue;
      require(user.skeleton.positions[joint].allFinite(), "a kept joint is not finite");
      // stableNorm, as the conversions measure it: with max_joint_distance infinite a joint at
      // 1e200 m is kept, and norm() would overflow its square to infinity (found by the fuzzer).
      const double distance = (user.skeleton.positions[joint] - sensor).stableNorm();
      if (capture.max_joint_distance > 0.0 && std::isfinite(capture.max_joint_distance)) {
        require(distance <= capture.max_joint_distance * (1.0 + 1e-9),
                "joint " + std::to_string(joint) + " kept at " + std::to_string(distance) +
                    " m from the sensor, beyond max_joint_distance " +
                    std::to_string(capture.max_joint_distance));
      }
    }
  }
  return 0;
}
