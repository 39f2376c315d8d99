// The simulator's captures as the messages a real driver publishes (one place for all of
// them, shared by simulate_rig and the live simulator nodelet).
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/sim/rig_config.h"
#include "skeleton_fusion/sim/rig_simulator.h"

namespace skeleton_fusion {

// The base of the simulated clock: capture time t is stamped kSimulationEpoch + t, so that the
// same seed gives the same bag.
ros::Time simulationTime(double t);

// One Skeleton per user the sensor tracks, user_id its sensor-local id (the user map's label).
SkeletonArray skeletonsMessage(const sim::SensorCapture& capture, const sim::SensorConfig& sensor);
// The user map, every user's label (mono8; 0 background).
sensor_msgs::Image userMaskMessage(const sim::SensorCapture& capture, const sim::SensorConfig& sensor);
// The depth as openni2_camera and the Xtion driver publish it: 16UC1, millimetres rounded from
// the simulator's metres, 0 where there is no reading (nothing hit, or beyond 65.535 m).
sensor_msgs::Image depthMessage(const sim::SensorCapture& capture, const sim::SensorConfig& sensor);
// The sensor's intrinsics at the published (mask) resolution.
sensor_msgs::CameraInfo cameraInfoMessage(const sim::SensorCapture& capture,
                                          const sim::SensorConfig& sensor);
// The intrinsics of depthMessage's image, at its resolution (<sensor>/depth/camera_info).
sensor_msgs::CameraInfo depthCameraInfoMessage(const sim::SensorCapture& capture,
                                               const sim::SensorConfig& sensor);
// world -> <sensor>_depth_optical_frame for every sensor of the rig.
std::vector<geometry_msgs::TransformStamped> sensorTransforms(const sim::RigConfig& rig,
                                                              const ros::Time& stamp);
// The MoCap user id of the scene's person `person`: person + 1, stable for the whole run.
inline int mocapUserId(int person) { return person + 1; }
// Ground truth at true time t, as a MoCap system would give it (frame: the rig's world frame):
// one Skeleton per person present, user_id mocapUserId(person).
SkeletonArray mocapMessage(const std::vector<sim::PersonTruth>& people, double t,
                           const std::string& world_frame);

}  // namespace skeleton_fusion
