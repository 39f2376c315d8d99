// The Azure Kinect ROS driver's body tracking output (Azure_Kinect_ROS_Driver, also Orbbec
// Femto under its Azure Kinect SDK wrapper) as this package's skeletons and user mask, ROS-free.
//
// What the driver publishes (src/k4a_ros_device.cpp, getBodyMarker, renderBodyIndexMapToROS,
// bodyPublisherThread; PR #50 and #81 of microsoft/Azure_Kinect_ROS_Driver):
// * body_tracking_data, a MarkerArray: for each body of a body frame, in the frame's body order,
//   one SPHERE marker per K4ABT joint (32 with SDK 1.x), id = body id * 100 + joint index,
//   position = the SDK's joint position in mm / 1000, frame depth_camera_link, stamp the body
//   frame's device timestamp. The colour is a palette entry picked by body id with alpha 1:
//   the markers do not carry the joints' K4ABT confidence levels at all, so confidences here
//   come from a constant (the adapter's ~confidence, default 1).
// * body_index_map/image_raw, mono8 in the depth image's geometry: 255 (K4ABT_BODY_INDEX_MAP_
//   BACKGROUND) for background, else the body ID mod 255: the driver itself turns the SDK's
//   per-frame body index into the id (k4abt_frame_get_body_id). A raw SDK index map (pixel =
//   index into the frame's body list) is read with BodyIndexMapValues::kBodyIndex.
// * depth_camera_link is the SDK's depth camera coordinate system (x right, y down, z forward:
//   an optical frame despite its name; the driver's camera_base -> depth_camera_link rotation
//   is the ROS-camera rotation), and depth/camera_info is in it too.
//
// User ids: user_id = (body id mod 255) + 1, so that it is always a label of the mono8 mask
// (1..255, 0 background), body id 0 included, and the mask's label = user_id exactly. Two
// bodies whose ids differ by a multiple of 255 in one frame would share a user_id (the fusion
// keeps the first).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "skeleton_fusion/core/joint_map.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::adapters {

// One marker of body_tracking_data, as much of it as the conversion needs.
struct BodyMarker {
  int id = 0;                  // body id * 100 + joint index
  Eigen::Vector3d position;    // m, in the markers' frame
};

struct AzureKinectBody {
  uint32_t body_id = 0;
  std::vector<Eigen::Vector3d> joints;  // one per K4ABT joint, in the SDK's order
  std::vector<bool> present;            // whether the markers gave that joint
};

// The bodies of one MarkerArray, in the order their first markers come (the driver's body
// order, which a raw index map refers to). A marker whose joint index (id mod 100) is not below
// joint_count, or whose id is negative, is left out and described in `problems` (when given):
// "marker id 140: joint 40 is not below the 32 joints of the map".
std::vector<AzureKinectBody> bodiesFromMarkers(const std::vector<BodyMarker>& markers,
                                               int joint_count,
                                               std::vector<std::string>* problems = nullptr);

// (body id mod 255) + 1: the user_id and mask label of a body.
uint16_t userIdOfBody(uint32_t body_id);

// The body as a 15-joint skeleton through `map` (whose sourceCount() must be the body's joint
// count): each present joint with `confidence`, a missing one with 0.
core::Skeleton skeletonOfBody(const AzureKinectBody& body, const core::JointMap& map,
                              double confidence);

// What a non-background pixel of body_index_map holds.
enum class BodyIndexMapValues {
  kBodyId,     // body id mod 255: the driver's own map (the default)
  kBodyIndex,  // the index of the body in the frame's body list: the SDK's raw map
};

// "id" -> kBodyId, "index" -> kBodyIndex; throws std::invalid_argument naming the value and
// the two accepted ones otherwise.
BodyIndexMapValues bodyIndexMapValuesFromName(const std::string& name);

struct UserMask {
  std::vector<uint8_t> labels;  // width x height, row-major, tightly packed: 0 or a user_id
  long unknown_pixels = 0;      // body pixels of no body of the frame's markers
};

// The user mask of one body_index_map image (`data`, rows of `step` bytes, at least
// step * height bytes; the caller checks the sizes): 255 -> 0; a body id value v -> v + 1
// (counted as unknown, and kept, when no body's id mod 255 is v); a body index i ->
// userIdOfBody(bodies[i].body_id), or 0 (counted) when the frame has no body i.
UserMask userMaskFromBodyIndexMap(const uint8_t* data, int width, int height, int step,
                                  BodyIndexMapValues values,
                                  const std::vector<AzureKinectBody>& bodies);

}  // namespace skeleton_fusion::adapters
