#include "skeleton_fusion/ros/simulator_ros.h"

#include "skeleton_fusion/ros/package_files.h"
#include "skeleton_fusion/ros/param_reading.h"
#include "skeleton_fusion/ros/simulation_messages.h"
#include "skeleton_fusion/ros/skeleton_markers.h"
#include "skeleton_fusion/sim/simulation_spec.h"

namespace skeleton_fusion {

namespace {
// Stamps are the simulation's, moved from its epoch to this node's origin.
ros::Time rebased(const ros::Time& origin, double t) { return origin + ros::Duration(t); }

template <typename Message>
void restamp(Message* message, const ros::Time& origin, double t) {
  message->header.stamp = rebased(origin, t);
}
}  // namespace

SimulatorRos::SimulatorRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name,
                           std::function<void(const std::string&)> on_refused)
    : nh_(nh), pnh_(pnh), name_(name), on_refused_(std::move(on_refused)) {
  spec_.rig_file = stringParam(pnh_, "rig", "");
  spec_.errors_file = stringParam(pnh_, "errors", "");
  spec_.motions = {stringParam(pnh_, "motion", "builtin:demo")};
  spec_.scene_file = stringParam(pnh_, "scene", "");  // a file or a name; replaces ~motion
  seed_ = integerParam(pnh_, "seed", 1, 0, 1 << 30);
  spec_.rate = numberParam(pnh_, "rate", 0.0);
  spec_.phase_spread = numberParam(pnh_, "phase_spread", spec_.phase_spread, 0.0, 1.0, "s");
  if (spec_.rate < 0.0 || spec_.rate > 120.0) {
    throw std::invalid_argument("~rate " + std::to_string(spec_.rate) + " Hz must be within 0..120 (0: the rig file's)");
  }
  pnh_.param("depth", spec_.depth_images, false);
  spec_.sensors_without_masks = stringListParam(pnh_, "sensors_without_masks", {});
  pnh_.param("loop", loop_, true);
  mocap_rate_ = numberParam(pnh_, "mocap_rate", 120.0);
  if (!(mocap_rate_ > 0.0 && mocap_rate_ <= 1000.0)) {
    throw std::invalid_argument("~mocap_rate " + std::to_string(mocap_rate_) + " Hz must be within 0..1000");
  }
  frame_prefix_ = stringParam(pnh_, "frame_prefix", "");  // prefixFrames() drops a leading slash
  // A BVH motion only (simulate_rig's --bvh-* options).
  spec_.bvh.joint_map_file = stringParam(pnh_, "bvh_map", "");
  spec_.bvh.unit_scale = numberParam(pnh_, "bvh_scale", spec_.bvh.unit_scale);
  if (!(spec_.bvh.unit_scale > 0.0 && spec_.bvh.unit_scale <= 10.0)) {
    throw std::invalid_argument("~bvh_scale " + std::to_string(spec_.bvh.unit_scale) +
                                " m per unit must be within 0..10");
  }
  spec_.bvh.positions = sim::parseBvhPositions(stringParam(pnh_, "bvh_positions", "auto"));
  pnh_.param("bvh_skip_tpose", spec_.bvh.skip_tpose, true);
  pnh_.param("bvh_centre", spec_.centre_bvh, true);
  spec_.bvh.warn = [name](const std::string& warning) {
    ROS_WARN_NAMED(name, "%s: %s", name.c_str(), warning.c_str());
  };
  // The files are loaded from a timer, so that a long BVH never blocks onInit.
  start_timer_ = nh_.createSteadyTimer(ros::WallDuration(0.01), &SimulatorRos::start, this,
                                       /*oneshot=*/true);
}

void SimulatorRos::start(const ros::SteadyTimerEvent&) {
  try {
    if (spec_.rig_file.empty()) spec_.rig_file = packageFile("config/rig_3_xtion.yaml");
    spec_.errors_file = errorModelFile(spec_.errors_file.empty() ? "default" : spec_.errors_file);
    if (!spec_.scene_file.empty()) spec_.scene_file = sceneFile(spec_.scene_file);
    restart();
  } catch (const std::exception& error) {
    if (on_refused_) on_refused_(error.what());
    return;
  }
  rig_ = simulator_->rig();
  prefixFrames(frame_prefix_, &rig_);
  for (const sim::SensorConfig& sensor : rig_.sensors) {
    SensorPublishers publishers;
    publishers.skeletons = nh_.advertise<SkeletonArray>(sensor.name + "/skeletons", 10);
    if (sensor.masks) {
      publishers.user_mask = nh_.advertise<sensor_msgs::Image>(sensor.name + "/user_mask", 10);
      publishers.camera_info = nh_.advertise<sensor_msgs::CameraInfo>(sensor.name + "/camera_info", 10);
    }
    if (spec_.depth_images) {
      publishers.depth = nh_.advertise<sensor_msgs::Image>(sensor.name + "/depth/image_raw", 10);
      publishers.depth_info =
          nh_.advertise<sensor_msgs::CameraInfo>(sensor.name + "/depth/camera_info", 10);
    }
    publishers_.push_back(publishers);
  }
  mocap_publisher_ = nh_.advertise<SkeletonArray>("mocap/skeletons", 10);
  truth_markers_publisher_ = nh_.advertise<visualization_msgs::MarkerArray>("mocap/markers", 2);
  sensor_markers_publisher_ =
      pnh_.advertise<visualization_msgs::MarkerArray>("sensor_markers", 2 * rig_.sensors.size());
  static_broadcaster_.sendTransform(sensorTransforms(rig_, ros::Time::now()));
  ROS_INFO_NAMED(name_, "%s: %zu sensors from %s watching '%s' (%d people, %.1f s), seed %d, world frame %s",
                 name_.c_str(), rig_.sensors.size(), spec_.rig_file.c_str(),
                 simulator_->sceneName().c_str(), simulator_->personCount(), simulator_->duration(),
                 seed_, rig_.world_frame.c_str());
  tick_timer_ = nh_.createSteadyTimer(ros::WallDuration(0.002), &SimulatorRos::tick, this);
}

void SimulatorRos::restart() {
  // Each lap of the motion gets other errors.
  spec_.seed = static_cast<unsigned>(seed_ + laps_);
  simulator_ = std::make_unique<sim::RigSimulator>(sim::makeSimulator(spec_));
  origin_ = ros::Time::now();
  wall_origin_ = ros::WallTime::now();
  has_pending_ = false;
  mocap_index_ = 0;
}

void SimulatorRos::tick(const ros::SteadyTimerEvent&) {
  if (!simulator_) return;
  const double elapsed = (ros::WallTime::now() - wall_origin_).toSec();
  for (double t = mocap_index_ / mocap_rate_; t <= elapsed && t <= simulator_->duration();
       t = ++mocap_index_ / mocap_rate_) {
    const std::vector<sim::PersonTruth> people = simulator_->truthAt(t);
    SkeletonArray mocap = mocapMessage(people, t, rig_.world_frame);
    restamp(&mocap, origin_, t);
    mocap_publisher_.publish(mocap);
    if (truth_markers_publisher_.getNumSubscribers() > 0 && mocap_index_ % 4 == 0) {
      visualization_msgs::MarkerArray markers;
      for (const sim::PersonTruth& person : people) {
        appendSkeletonMarkers(person.skeleton, mocap.header, "mocap", person.person,
                              colour(1.0f, 1.0f, 1.0f), 0.2, &markers);
      }
      truth_markers_publisher_.publish(markers);
    }
  }
  while (true) {
    if (!has_pending_) {
      if (!simulator_->next(&pending_)) {
        if (!loop_) {
          ROS_INFO_NAMED(name_, "%s: '%s' ended", name_.c_str(), simulator_->sceneName().c_str());
          simulator_.reset();
          return;
        }
        ++laps_;
        try {
          restart();
        } catch (const std::exception& error) {
          ROS_ERROR_NAMED(name_, "%s: %s; stopped", name_.c_str(), error.what());
          simulator_.reset();
        }
        return;
      }
      has_pending_ = true;
    }
    if (pending_.capture_time > elapsed) return;
    const sim::SensorConfig& sensor = rig_.sensors[pending_.sensor];
    const SensorPublishers& publishers = publishers_[pending_.sensor];
    SkeletonArray skeletons = skeletonsMessage(pending_, sensor);
    restamp(&skeletons, origin_, pending_.stamp);
    publishers.skeletons.publish(skeletons);
    if (sensor.masks) {
      sensor_msgs::Image mask = userMaskMessage(pending_, sensor);
      sensor_msgs::CameraInfo info = cameraInfoMessage(pending_, sensor);
      restamp(&mask, origin_, pending_.stamp);
      restamp(&info, origin_, pending_.stamp);
      publishers.user_mask.publish(mask);
      publishers.camera_info.publish(info);
    }
    if (sensor_markers_publisher_.getNumSubscribers() > 0 && !pending_.users.empty()) {
      // Each sensor's raw skeletons in its own colour, in its own optical frame.
      static const std_msgs::ColorRGBA palette[] = {colour(0.2f, 0.6f, 1.0f), colour(1.0f, 0.8f, 0.1f),
                                                    colour(0.2f, 0.9f, 0.3f), colour(0.9f, 0.3f, 0.9f)};
      visualization_msgs::MarkerArray markers;
      for (size_t user = 0; user < pending_.users.size(); ++user) {
        appendSkeletonMarkers(pending_.users[user].skeleton, skeletons.header, sensor.name,
                              static_cast<int>(user), palette[pending_.sensor % 4], 0.2, &markers);
      }
      sensor_markers_publisher_.publish(markers);
    }
    if (spec_.depth_images) {
      sensor_msgs::Image depth = depthMessage(pending_, sensor);
      sensor_msgs::CameraInfo depth_info = depthCameraInfoMessage(pending_, sensor);
      restamp(&depth, origin_, pending_.stamp);
      restamp(&depth_info, origin_, pending_.stamp);
      publishers.depth.publish(depth);
      publishers.depth_info.publish(depth_info);
    }
    has_pending_ = false;
  }
}

}  // namespace skeleton_fusion
