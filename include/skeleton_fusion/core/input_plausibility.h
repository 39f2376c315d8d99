// Joints no depth sensor can give. NiTE reports joints within a few metres of its sensor (an
// Xtion sees 0.8 to 3.5 m), so a joint far beyond that (1e6 m, 1e30 m: a driver's or a
// recording's garbage) is refused where a sensor's skeleton comes in, by every source alike
// (the nodelet and fuse_bag), and the fused output gets a last check before it goes out.
// ROS-free.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "skeleton_fusion/core/sensor_input.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

// m; farther from its sensor than this, a joint cannot be a person's in the room: an Xtion's
// or a Kinect's depth reaches 4 to 5 m, so this is twice the farthest range of those sensors
// (~max_joint_distance of the nodelet, --max-joint-distance of fuse_bag).
constexpr double kDefaultMaxJointDistance = 10.0;

struct FarJoint {
  int joint;
  double distance;  // m from the sensor (or from the nearest sensor, for the fused output)
};

// In a skeleton in its sensor's optical frame, each joint farther than max_distance from the
// sensor is removed (confidence 0, position zero); those that carried a confidence are
// returned. Positions that are not finite are left as they are, for the engine, which ignores
// and counts them. max_distance must be positive.
// The joint is refused, not its skeleton: the fusion weighs and gates every joint on its own
// (a Kalman filter per joint, per-joint confidences), so a skeleton's other joints are used as
// if the sensor had not tracked that one, and a skeleton left with no joint is no skeleton.
// Refusing the whole skeleton would throw away joints no check finds wrong, for a fault one
// joint's value shows (and the joints that are wrong but near stay the gate's to reject).
std::vector<FarJoint> refuseFarJoints(Skeleton* sensor_frame_skeleton, double max_distance);

// The last check of a fused skeleton (world frame): each valid joint that is farther than
// max_distance from every one of `sensor_positions` (the sensors that gave a skeleton to this
// frame, else all present), or not finite, is removed and returned (distance: to the nearest
// sensor; infinite when there is none). The fused output can then never hold such a joint,
// whatever the engine does.
std::vector<FarJoint> withholdImplausibleJoints(Skeleton* fused,
                                                const std::vector<Eigen::Vector3d>& sensor_positions,
                                                double max_distance);

// The positions to check a fused frame against: the sensors that gave a skeleton (of anybody)
// to it, else every sensor present in it (with or without intrinsics: the pose is what counts).
std::vector<Eigen::Vector3d> observingSensorPositions(const std::vector<SensorFrame>& frames);

// "left_hand at 1.73205e+30 m, head at 1.7e+06 m (over 10 m)", for log lines.
std::string describeFarJoints(const std::vector<FarJoint>& joints, double max_distance);

}  // namespace skeleton_fusion::core
