#include "skeleton_fusion/ros/skeleton_markers.h"

#include "skeleton_fusion/ros/conversions.h"

#include <algorithm>

namespace skeleton_fusion {

namespace {
std_msgs::ColorRGBA byConfidence(const std_msgs::ColorRGBA& full, double confidence) {
  const float w = static_cast<float>(std::min(1.0, std::max(0.0, confidence)));
  return colour(w * full.r + (1.0f - w), w * full.g, w * full.b, full.a);
}
}  // namespace

std_msgs::ColorRGBA colour(float red, float green, float blue, float alpha) {
  std_msgs::ColorRGBA result;
  result.r = red;
  result.g = green;
  result.b = blue;
  result.a = alpha;
  return result;
}

void appendSkeletonMarkers(const core::Skeleton& skeleton, const std_msgs::Header& header,
                           const std::string& ns, int id, const std_msgs::ColorRGBA& colour,
                           double lifetime, visualization_msgs::MarkerArray* markers) {
  visualization_msgs::Marker joints;
  joints.header = header;
  joints.ns = ns;
  joints.id = 2 * id;
  joints.type = visualization_msgs::Marker::SPHERE_LIST;
  joints.action = visualization_msgs::Marker::ADD;
  joints.pose.orientation.w = 1.0;
  joints.scale.x = joints.scale.y = joints.scale.z = 0.06;
  joints.lifetime = ros::Duration(lifetime);
  visualization_msgs::Marker bones = joints;
  bones.id = 2 * id + 1;
  bones.type = visualization_msgs::Marker::LINE_LIST;
  bones.scale.x = 0.02;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    if (!skeleton.isValid(joint)) continue;
    joints.points.push_back(pointMsg(skeleton.positions[joint]));
    joints.colors.push_back(byConfidence(colour, skeleton.confidences[joint]));
  }
  for (const auto& bone : core::skeletonBones()) {
    if (!skeleton.isValid(bone[0]) || !skeleton.isValid(bone[1])) continue;
    for (int end : bone) {
      bones.points.push_back(pointMsg(skeleton.positions[end]));
      bones.colors.push_back(byConfidence(colour, skeleton.confidences[end]));
    }
  }
  markers->markers.push_back(joints);
  markers->markers.push_back(bones);
}

visualization_msgs::Marker textMarker(const std_msgs::Header& header, const std::string& ns, int id,
                                      const Eigen::Vector3d& position, const std::string& text,
                                      const std_msgs::ColorRGBA& colour, double lifetime) {
  visualization_msgs::Marker marker;
  marker.header = header;
  marker.ns = ns;
  marker.id = id;
  marker.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  marker.action = visualization_msgs::Marker::ADD;
  marker.pose.position = pointMsg(position);
  marker.pose.orientation.w = 1.0;
  marker.scale.z = 0.12;  // the letters' height, m
  marker.color = colour;
  marker.text = text;
  marker.lifetime = ros::Duration(lifetime);
  return marker;
}

}  // namespace skeleton_fusion
