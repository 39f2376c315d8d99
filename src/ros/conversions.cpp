#include <array>
#include "skeleton_fusion/ros/conversions.h"

#include <sensor_msgs/image_encodings.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

namespace skeleton_fusion {

core::Skeleton fromMsg(const skeleton_fusion::Skeleton& msg) {
  core::Skeleton skeleton;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    skeleton.positions[joint] =
        Eigen::Vector3d(msg.positions[joint].x, msg.positions[joint].y, msg.positions[joint].z);
    skeleton.confidences[joint] = msg.confidences[joint];
  }
  return skeleton;
}

skeleton_fusion::Skeleton toMsg(const core::Skeleton& skeleton, uint16_t user_id) {
  skeleton_fusion::Skeleton msg;
  msg.user_id = user_id;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    msg.positions[joint].x = skeleton.positions[joint].x();
    msg.positions[joint].y = skeleton.positions[joint].y();
    msg.positions[joint].z = skeleton.positions[joint].z();
    msg.confidences[joint] = static_cast<float>(skeleton.confidences[joint]);
  }
  return msg;
}

core::CameraIntrinsics intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info) {
  core::CameraIntrinsics intrinsics;
  intrinsics.fx = info.K[0];
  intrinsics.fy = info.K[4];
  intrinsics.cx = info.K[2];
  intrinsics.cy = info.K[5];
  intrinsics.width = static_cast<int>(info.width);
  intrinsics.height = static_cast<int>(info.height);
  const std::string error = intrinsics.validationError();
  if (!error.empty()) {
    throw std::invalid_argument("camera_info of frame '" + info.header.frame_id + "': " + error);
  }
  return intrinsics;
}

std::map<int, core::BinaryMask> masksFromLabelImage(const sensor_msgs::Image& image) {
  namespace enc = sensor_msgs::image_encodings;
  const std::string what = "user mask of frame '" + image.header.frame_id + "'";
  if (image.encoding != enc::MONO8 && image.encoding != enc::TYPE_8UC1) {
    throw std::invalid_argument(what + " has encoding '" + image.encoding +
                                "'; expected mono8 or 8UC1");
  }
  const std::string size = std::to_string(image.width) + "x" + std::to_string(image.height);
  if (image.width == 0 || image.height == 0) {
    throw std::invalid_argument(what + " is " + size + ": no pixels");
  }
  if (image.step < image.width) {
    throw std::invalid_argument(what + " is " + size + " with step " +
                                std::to_string(image.step) + ": a row of mono8 needs at least " +
                                std::to_string(image.width) + " bytes");
  }
  const size_t needed = static_cast<size_t>(image.step) * image.height;
  if (image.data.size() < needed) {
    throw std::invalid_argument(what + " is " + size + " with step " +
                                std::to_string(image.step) + " but holds " +
                                std::to_string(image.data.size()) + " bytes; it needs " +
                                std::to_string(needed));
  }
  // A view of the message's rows (no copy).
  const cv::Mat labels(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC1,
                       const_cast<uint8_t*>(image.data.data()), image.step);
  std::map<int, core::BinaryMask> masks;
  for (int y = 0; y < labels.rows; ++y) {
    const uint8_t* row = labels.ptr<uint8_t>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (row[x] == 0) continue;
      core::BinaryMask& mask = masks[row[x]];
      if (mask.empty()) mask = core::BinaryMask(labels.cols, labels.rows);
      mask.pixels[static_cast<size_t>(y) * labels.cols + x] = 1;
    }
  }
  return masks;
}

sensor_msgs::Image rgbImageToMsg(const cv::Mat& rgb, const std_msgs::Header& header) {
  if (rgb.type() != CV_8UC3) {
    throw std::invalid_argument("rgbImageToMsg: an image of OpenCV type " +
                                std::to_string(rgb.type()) + "; expected CV_8UC3 (" +
                                std::to_string(CV_8UC3) + ")");
  }
  sensor_msgs::Image image;
  image.header = header;
  image.width = static_cast<uint32_t>(rgb.cols);
  image.height = static_cast<uint32_t>(rgb.rows);
  image.encoding = sensor_msgs::image_encodings::RGB8;
  image.is_bigendian = 0;
  image.step = static_cast<uint32_t>(3 * rgb.cols);
  image.data.resize(static_cast<size_t>(image.step) * image.height);
  // Row by row: `rgb` may be a view with padding between its rows.
  cv::Mat packed(rgb.rows, rgb.cols, CV_8UC3, image.data.data(), image.step);
  rgb.copyTo(packed);
  return image;
}

Eigen::Isometry3d fromMsg(const geometry_msgs::Transform& msg) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.translation() = Eigen::Vector3d(msg.translation.x, msg.translation.y, msg.translation.z);
  transform.linear() =
      Eigen::Quaterniond(msg.rotation.w, msg.rotation.x, msg.rotation.y, msg.rotation.z)
          .normalized()
          .toRotationMatrix();
  return transform;
}

geometry_msgs::Transform toMsg(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation) {
  geometry_msgs::Transform msg;
  msg.translation.x = translation.x();
  msg.translation.y = translation.y();
  msg.translation.z = translation.z();
  msg.rotation.x = rotation.x();
  msg.rotation.y = rotation.y();
  msg.rotation.z = rotation.z();
  msg.rotation.w = rotation.w();
  return msg;
}

geometry_msgs::Point pointMsg(const Eigen::Vector3d& point) {
  geometry_msgs::Point msg;
  msg.x = point.x();
  msg.y = point.y();
  msg.z = point.z();
  return msg;
}

geometry_msgs::Transform toMsg(const Eigen::Isometry3d& child_to_parent) {
  return toMsg(child_to_parent.translation(), Eigen::Quaterniond(child_to_parent.rotation()));
}

std::string maskCameraMismatch(int mask_width, int mask_height, int camera_width, int camera_height) {
  // Cross-multiplied: the two aspect ratios differ by more than a pixel of the larger side.
  const long difference = std::labs(static_cast<long>(mask_width) * camera_height -
                                    static_cast<long>(mask_height) * camera_width);
  if (difference <= std::max(camera_width, camera_height)) return "";
  std::ostringstream text;
  text.precision(3);
  text << mask_width << "x" << mask_height << " (aspect ratio "
       << static_cast<double>(mask_width) / std::max(1, mask_height) << ") against camera_info's "
       << camera_width << "x" << camera_height << " ("
       << static_cast<double>(camera_width) / std::max(1, camera_height)
       << "): a mask must be camera_info's image scaled alike in both directions";
  return text.str();
}

std::string describeUnlabelledUsers(const CaptureProblems& problems) {
  std::string text;
  for (int id : problems.unlabelled_users) {
    text += (text.empty() ? "" : "; ") + ("user_id " + std::to_string(id)) +
            (id == 0 ? " is the background label of the user mask (user labels 1.."
                     : " is above " + std::to_string(kLargestMaskLabel) +
                           ", the largest label of a mono8 user mask (user labels 1..") +
            std::to_string(kLargestMaskLabel) + "): refused as a mask label, fused without a mask";
  }
  return text;
}

std::string describeUsersWithoutPixels(const CaptureProblems& problems) {
  if (problems.users_without_pixels.empty()) return "";
  std::string labels;
  for (int label : problems.labels_with_pixels) labels += (labels.empty() ? "" : ", ") + std::to_string(label);
  std::string text;
  for (int id : problems.users_without_pixels) {
    text += (text.empty() ? "" : "; ") + ("user_id " + std::to_string(id)) +
            " has no pixel in the user mask (labels with pixels: " + (labels.empty() ? "none" : labels) +
            "): fused without its mask (no observation term from this sensor)";
  }
  return text;
}

core::SensorFrame sensorFrameFromMessages(const SkeletonArray& skeletons,
                                          const sensor_msgs::Image* user_mask,
                                          const sensor_msgs::CameraInfo* camera_info,
                                          const Eigen::Isometry3d& sensor_to_world,
                                          double max_joint_distance, CaptureProblems* problems) {
  if (user_mask && !camera_info) {
    throw std::invalid_argument("a user mask of frame '" + user_mask->header.frame_id +
                                "' came without its camera_info");
  }
  CaptureProblems found;
  core::SensorFrame frame;
  frame.present = true;
  bool mask_usable = false;  // a mask of camera_info's aspect ratio
  if (camera_info) {
    const core::CameraIntrinsics native = intrinsicsFromCameraInfo(*camera_info);
    if (user_mask) {
      const std::string mismatch = maskCameraMismatch(static_cast<int>(user_mask->width),
                                                      static_cast<int>(user_mask->height),
                                                      native.width, native.height);
      mask_usable = mismatch.empty();
      if (!mask_usable) {
        found.refused_mask = "user mask of frame '" + user_mask->header.frame_id + "' is " + mismatch;
      }
    }
    frame.camera = core::PinholeCamera(
        mask_usable ? native.scaledTo(user_mask->width, user_mask->height) : native,
        sensor_to_world.inverse());
  } else {
    // A sensor without masks: its pose only (intrinsics of zeros: no image to score).
    frame.camera = core::PinholeCamera(core::CameraIntrinsics(), sensor_to_world.inverse());
  }
  std::array<int, 256> user_of_label;  // index into frame.users of each mask label, or -1
  user_of_label.fill(-1);
  for (const Skeleton& person : skeletons.skeletons) {
    core::SensorUser user;
    user.user_id = person.user_id;
    core::Skeleton in_sensor_frame = fromMsg(person);
    const std::vector<core::FarJoint> far = core::refuseFarJoints(&in_sensor_frame, max_joint_distance);
    found.far_joints.insert(found.far_joints.end(), far.begin(), far.end());
    user.has_skeleton = true;
    user.skeleton = core::transformed(in_sensor_frame, sensor_to_world);
    if (person.user_id == 0 || person.user_id > kLargestMaskLabel) {
      // Without a mask, any id will do: there is no label to carry it.
      if (user_mask) found.unlabelled_users.push_back(person.user_id);
    } else if (user_of_label[person.user_id] >= 0) {
      found.repeated_users.push_back(person.user_id);
      continue;  // the first skeleton of a label is the user's
    } else {
      user_of_label[person.user_id] = static_cast<int>(frame.users.size());
    }
    frame.users.push_back(std::move(user));
  }
  if (mask_usable) {
    // A label without a skeleton is a user NiTE segments but does not track (yet), kept for
    // its mask.
    for (auto& [label, mask] : masksFromLabelImage(*user_mask)) {
      found.labels_with_pixels.push_back(label);
      int& index = user_of_label[label];
      if (index < 0) {
        index = static_cast<int>(frame.users.size());
        core::SensorUser user;
        user.user_id = label;
        frame.users.push_back(std::move(user));
      }
      frame.users[index].mask = std::move(mask);
    }
    for (const core::SensorUser& user : frame.users) {
      if (user.has_skeleton && user.user_id > 0 && user.user_id <= kLargestMaskLabel && user.mask.empty()) {
        found.users_without_pixels.push_back(user.user_id);
      }
    }
  }
  if (problems) *problems = std::move(found);
  return frame;
}

}  // namespace skeleton_fusion
