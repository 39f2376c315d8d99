// The one place where messages become core types and back (as tf2's convert/fromMsg/toMsg).
#pragma once

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Transform.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Header.h>

#include <opencv2/core.hpp>

#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "skeleton_fusion/Skeleton.h"
#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/core/fusion_engine.h"
#include "skeleton_fusion/core/binary_mask.h"
#include "skeleton_fusion/core/input_plausibility.h"
#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion {

core::Skeleton fromMsg(const skeleton_fusion::Skeleton& msg);
skeleton_fusion::Skeleton toMsg(const core::Skeleton& skeleton, uint16_t user_id);

// Intrinsics from camera_info's K and size. Throws std::invalid_argument naming the value when
// they are unusable (zeros, a principal point outside the image).
core::CameraIntrinsics intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info);

// Every user's pixels in a mono8 (or 8UC1) label image, by label (1..255; a label without a
// pixel is absent), in one pass over a cv::Mat view of the message's rows. Throws
// std::invalid_argument naming the frame and the value when the image is not such a label
// image: its encoding, no pixels, a step shorter than a row, or fewer bytes than step x height.
std::map<int, core::BinaryMask> masksFromLabelImage(const sensor_msgs::Image& image);

// An 8-bit RGB image (CV_8UC3 in RGB order, e.g. core::debugOverlay's) as an rgb8 message with
// tightly packed rows. Throws std::invalid_argument naming the type of any other image.
sensor_msgs::Image rgbImageToMsg(const cv::Mat& rgb, const std_msgs::Header& header);

Eigen::Isometry3d fromMsg(const geometry_msgs::Transform& msg);
// The other way: a child frame's pose in its parent (what a TransformStamped carries).
geometry_msgs::Transform toMsg(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation);
geometry_msgs::Transform toMsg(const Eigen::Isometry3d& child_to_parent);
geometry_msgs::Point pointMsg(const Eigen::Vector3d& point);

// What sensorInputFromMessages refused of a capture, without refusing the capture.
struct CaptureProblems {
  std::vector<core::FarJoint> far_joints;  // removed from the skeleton
  std::string refused_mask;                // why the mask was left out; empty: it was not
  std::vector<int> unlabelled_users;       // skeletons' user_ids no mask label can carry (0, > 255)
  std::vector<int> repeated_users;         // user_ids of skeletons dropped as repeats
  std::vector<int> users_without_pixels;   // skeletons' user_ids without a pixel in the mask
  std::vector<int> labels_with_pixels;     // the mask's labels that have pixels, ascending
};

// The largest user label of a mono8 user mask (0 is the background).
constexpr int kLargestMaskLabel = 255;

// One sensor's capture (its three messages of one stamp, or its skeletons alone) as the fusion core takes it: every
// skeleton moved to the world frame, each user's pixels of the user map as its mask (a label
// with pixels but no skeleton is a user NiTE segments without tracking), the camera
// (intrinsics from camera_info scaled to the mask, pose from sensor_to_world). Joints farther
// than max_joint_distance from the sensor are removed (core/input_plausibility.h); a mask
// whose aspect ratio is not camera_info's (see maskCameraMismatch) is left out, the camera
// keeping camera_info's size; a skeleton whose user_id is 0 or above the mask's 8-bit labels
// is refused as a label of the mask and kept without a mask, and so is a skeleton whose
// user_id has no pixel in the mask (core::SensorUser::mask empty: the fusion leaves that
// sensor out of this person's observation term, as a sensor without masks); of two skeletons
// with one user_id the first is kept; all are told in `problems` when given. Why the
// skeletons are kept: their joints do not depend on the label (the driver's external
// skeletons give user_id 0 on purpose when no user of the depth mask is under them), and
// without a mask they cost the other sensors nothing. A sensor without masks gives user_mask nullptr (its skeletons are
// fused without the observation term; any user_id will do) and camera_info nullptr or its
// camera_info (nullptr: the camera has the pose only, intrinsics of zeros). Throws
// std::invalid_argument naming the bad message and its values when camera_info is unusable,
// the mask is not a label image, or a mask comes without camera_info.
core::SensorFrame sensorFrameFromMessages(const SkeletonArray& skeletons,
                                          const sensor_msgs::Image* user_mask,
                                          const sensor_msgs::CameraInfo* camera_info,
                                          const Eigen::Isometry3d& sensor_to_world,
                                          double max_joint_distance,
                                          CaptureProblems* problems = nullptr);

// "user_id 256 is above 255, the largest label of a mono8 user mask: refused as a mask label,
// fused without a mask", or empty when every user_id of the capture can be a label.
std::string describeUnlabelledUsers(const CaptureProblems& problems);
// "user_id 3 has no pixel in the user mask (labels with pixels: 1, 2): fused without its mask
// (no observation term from this sensor)", or empty when every labelled skeleton has pixels.
std::string describeUsersWithoutPixels(const CaptureProblems& problems);

// Empty when a mask of mask_width x mask_height can be camera_info's image scaled alike in
// both directions (within a pixel: 320x240 -> 160x120, 640x480 -> 213x160), else why not,
// naming both sizes and aspect ratios (100x240 against 320x240).
std::string maskCameraMismatch(int mask_width, int mask_height, int camera_width, int camera_height);

}  // namespace skeleton_fusion
