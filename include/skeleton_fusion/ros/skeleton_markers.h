// A skeleton as rviz markers: a sphere per joint and a line per bone, each joint coloured from
// red (confidence 0) to the given colour (confidence 1). Used for ground truth, the sensors'
// raw skeletons and the fused output.
#pragma once

#include <std_msgs/ColorRGBA.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion {

std_msgs::ColorRGBA colour(float red, float green, float blue, float alpha = 1.0f);

// Appends two markers (namespace `ns`, ids 2 * id and 2 * id + 1) to `markers`. Joints that are
// not valid are left out, with the bones that touch them. lifetime: how long rviz keeps them.
void appendSkeletonMarkers(const core::Skeleton& skeleton, const std_msgs::Header& header,
                           const std::string& ns, int id, const std_msgs::ColorRGBA& colour,
                           double lifetime, visualization_msgs::MarkerArray* markers);

// A text marker (rviz's TEXT_VIEW_FACING, 12 cm letters) reading `text` at `position`.
visualization_msgs::Marker textMarker(const std_msgs::Header& header, const std::string& ns, int id,
                                      const Eigen::Vector3d& position, const std::string& text,
                                      const std_msgs::ColorRGBA& colour, double lifetime);

}  // namespace skeleton_fusion
