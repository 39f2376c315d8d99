#include "skeleton_fusion/ros/fusion_ros.h"

#include <geometry_msgs/TransformStamped.h>

#include <algorithm>
#include <boost/bind/bind.hpp>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include "skeleton_fusion/core/debug_overlay.h"
#include "skeleton_fusion/core/fusion_param_keys.h"
#include "skeleton_fusion/core/joint_frames.h"
#include "skeleton_fusion/core/number_text.h"
#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/fusion_params_ros.h"
#include "skeleton_fusion/ros/param_reading.h"
#include "skeleton_fusion/ros/skeleton_markers.h"
#include "skeleton_fusion/ros/topic_names.h"

namespace skeleton_fusion {

namespace {

constexpr double kMaxWaitMargin = 0.01;  // s, the transport jitter a group's captures may add

// The live-tunable subset of the parameters, as dynamic_reconfigure shows it.
FusionConfig configOf(const core::FusionParams& params) {
  FusionConfig config = FusionConfig::__getDefault__();
  config.method = core::fusionMethodName(params.method);
  config.mu = params.observation.mu;
  config.sigma = params.observation.sigma;
  config.sigma_scale = params.sigma_scale;
  config.gate = params.kalman.gate;
  config.lag = params.lag;
  return config;
}

// A colour per track, so that several people can be told apart in rviz.
std_msgs::ColorRGBA trackColour(int track_id) {
  static const float palette[][3] = {
      {0.1f, 1.0f, 0.3f}, {1.0f, 0.8f, 0.1f}, {0.2f, 0.8f, 1.0f}, {1.0f, 0.3f, 0.9f}};
  const float* rgb = palette[(track_id - 1 + 4) % 4];
  return colour(rgb[0], rgb[1], rgb[2]);
}

}  // namespace

FusionRos::FusionRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name)
    : nh_(nh), pnh_(pnh), name_(name), diagnostics_(nh, pnh, name) {
  // Everything is read and checked before anything starts: a refused configuration throws.
  sensor_names_ = stringListParam(pnh_, "sensors", {"xtion1", "xtion2", "xtion3"});
  if (sensor_names_.empty() || sensor_names_.size() > 16) {
    throw std::invalid_argument("~sensors lists " + std::to_string(sensor_names_.size()) +
                                " sensors; 1 to 16 are supported");
  }
  for (size_t k = 0; k < sensor_names_.size(); ++k) {
    if (sensor_names_[k].empty()) throw std::invalid_argument("~sensors: item " + std::to_string(k + 1) + " is empty");
    for (size_t j = 0; j < k; ++j) {
      if (sensor_names_[j] == sensor_names_[k]) {
        throw std::invalid_argument("~sensors names " + sensor_names_[k] + " twice (items " +
                                    std::to_string(j + 1) + " and " + std::to_string(k + 1) + ")");
      }
    }
  }
  const std::vector<std::string> without_masks = stringListParam(pnh_, "sensors_without_masks", {});
  for (const std::string& name : without_masks) {
    if (std::find(sensor_names_.begin(), sensor_names_.end(), name) == sensor_names_.end()) {
      throw std::invalid_argument("~sensors_without_masks names " + name +
                                  ", which is not one of ~sensors");
    }
  }
  world_frame_ = frameParam(pnh_, "world_frame", "world");
  tf_prefix_ = withoutLeadingSlash(stringParam(pnh_, "tf_prefix", "fused/"));
  pnh_.param("publish_sensor_markers", publish_sensor_markers_, true);
  core::FrameGrouper<SensorFrame>::Params grouping;
  grouping.sync_window = numberParam(pnh_, "sync_window", grouping.sync_window, 0.0, 1.0, "s");
  grouping.max_wait = numberParam(pnh_, "max_wait", grouping.max_wait, 0.0, 10.0, "s");
  grouping.gone_after = numberParam(pnh_, "gone_after", grouping.gone_after, 0.01, 60.0, "s");
  grouping.due_margin = numberParam(pnh_, "due_margin", grouping.due_margin, 0.0, 1.0, "s");
  debug_image_width_ = integerParam(pnh_, "debug_image_width", 160, 16, 640);
  core::FloodGuardParams flooding;
  const double max_capture_rate = numberParam(pnh_, "max_capture_rate", 150.0);
  flooding.max_rate = 3.0 * max_capture_rate;  // a capture is three messages
  flooding.pause = 0.75;  // short: a sensor whose flood ended fuses again within 2 s
  core::CaptureThinnerParams thinning;
  thinning.max_rate = std::min(max_capture_rate, 10000.0);  // 0: the rig's rate bounds alone
  // One instant for the thinner and the clock guard's step back: the sync window when given,
  // else half a 30 Hz frame (a flood's copies, a too-fast sensor's captures come far nearer).
  const double instant = grouping.sync_window > 0.0 ? grouping.sync_window : 1.0 / 60;
  thinning.instant = instant;
  thinning.window = 0.25;  // s: a flood that ended is forgotten soon (an Xtion sends 7 captures in it)
  core::SensorClockGuardParams clocks;
  clocks.tolerance = numberParam(pnh_, "clock_tolerance", clocks.tolerance);
  clocks.rejoin_after = numberParam(pnh_, "rejoin_after", clocks.rejoin_after);
  clocks.max_step_back = instant;
  clocks.live_after = grouping.gone_after;
  clocks.loop_window = grouping.max_jump_back;
  if (!(clocks.tolerance >= 0.02 && clocks.tolerance <= 60.0) || !(clocks.tolerance > instant)) {
    throw std::invalid_argument("~clock_tolerance " + std::to_string(clocks.tolerance) +
                                " s must be in [0.02, 60] and above ~sync_window (" +
                                std::to_string(instant) + " s)");
  }
  if (!(clocks.rejoin_after >= 0.0 && clocks.rejoin_after <= 10.0)) {
    throw std::invalid_argument("~rejoin_after " + std::to_string(clocks.rejoin_after) +
                                " s must be in [0, 10]");
  }
  max_joint_distance_ = numberParam(pnh_, "max_joint_distance", core::kDefaultMaxJointDistance);
  if (!(max_capture_rate >= 0.0)) {
    throw std::invalid_argument("~max_capture_rate " + std::to_string(max_capture_rate) +
                                " Hz must not be negative (0: never unsubscribe a sensor)");
  }
  if (!(max_joint_distance_ > 0.0)) {
    throw std::invalid_argument("~max_joint_distance " + std::to_string(max_joint_distance_) +
                                " m must be positive");
  }
  const core::FusionParams params = loadFusionParams(pnh_);
  grouper_ = std::make_unique<core::FrameGrouper<SensorFrame>>(
      static_cast<int>(sensor_names_.size()), grouping);
  flood_guard_ = std::make_unique<core::FloodGuard>(static_cast<int>(sensor_names_.size()), flooding);
  thinner_ = std::make_unique<core::CaptureThinner>(static_cast<int>(sensor_names_.size()), thinning);
  clock_guard_ = std::make_unique<core::SensorClockGuard>(static_cast<int>(sensor_names_.size()), clocks);
  fusion_ = std::make_unique<core::PersonFusion>(params);
  requested_params_ = params;

  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
  skeletons_publisher_ = nh_.advertise<SkeletonArray>("fusion/skeletons", 10);
  smoothed_publisher_ = nh_.advertise<SkeletonArray>("fusion/skeletons_smoothed", 10);
  markers_publisher_ = nh_.advertise<visualization_msgs::MarkerArray>("fusion/markers", 10);
  debug_publisher_ = nh_.advertise<sensor_msgs::Image>("fusion/debug_image", 2);

  counters_.resize(sensor_names_.size());
  for (size_t k = 0; k < sensor_names_.size(); ++k) {
    counters_[k].reported_at = ros::WallTime::now();
    counters_[k].masks_expected = std::find(without_masks.begin(), without_masks.end(),
                                            sensor_names_[k]) == without_masks.end();
  }
  subscriptions_.resize(sensor_names_.size());
  diagnostics_.setHardwareID(name_);
  diagnostics_.add("fusion", boost::bind(&FusionRos::diagnoseFusion, this, boost::placeholders::_1));
  for (size_t k = 0; k < sensor_names_.size(); ++k) {
    SensorSubscription& sub = subscriptions_[k];
    sub.name = sensor_names_[k];
    sub.skeletons = std::make_unique<message_filters::Subscriber<SkeletonArray>>(nh_, sub.name + "/skeletons", 5);
    // Every message is counted on arrival, so that the unpaired ones show in diagnostics.
    const int sensor = static_cast<int>(k);
    sub.skeletons->registerCallback([this, sensor](const SkeletonArray::ConstPtr& skeletons) {
      onMessage(sensor);
      onSkeletons(sensor, skeletons);
    });
    if (counters_[k].masks_expected) {
      sub.mask = std::make_unique<message_filters::Subscriber<sensor_msgs::Image>>(nh_, sub.name + "/user_mask", 5);
      sub.info = std::make_unique<message_filters::Subscriber<sensor_msgs::CameraInfo>>(nh_, sub.name + "/camera_info", 5);
      sub.mask->registerCallback([this, sensor](const sensor_msgs::Image::ConstPtr&) {
        onMessage(sensor);
        std::lock_guard<std::mutex> lock(mutex_);
        counters_[sensor].masks_seen = true;
      });
      sub.info->registerCallback([this, sensor](const sensor_msgs::CameraInfo::ConstPtr&) { onMessage(sensor); });
      sub.synchronizer = std::make_unique<Synchronizer>(*sub.skeletons, *sub.mask, *sub.info, 10);
      sub.synchronizer->registerCallback(
          boost::bind(&FusionRos::onCapture, this, sensor, boost::placeholders::_1,
                      boost::placeholders::_2, boost::placeholders::_3));
    }
    diagnostics_.add("sensor " + sub.name, boost::bind(&FusionRos::diagnoseSensor, this, sensor,
                                                       boost::placeholders::_1));
  }
  last_report_ = ros::WallTime::now();
  diagnostics_timer_ = nh_.createTimer(ros::Duration(0.5), [this](const ros::TimerEvent&) {
    diagnostics_.update();
  });
  // On the subscriptions' own queue, so that (un)subscribing never races their callbacks.
  flood_timer_ = nh_.createWallTimer(ros::WallDuration(0.25), [this](const ros::WallTimerEvent&) {
    checkFloods();
  });

  // Start from the loaded parameters, not from the .cfg's defaults.
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<FusionConfig>>(reconfigure_mutex_, pnh_);
  reconfigure_->updateConfig(configOf(params));
  reconfigure_->setCallback(boost::bind(&FusionRos::onReconfigure, this, boost::placeholders::_1,
                                        boost::placeholders::_2));

  worker_ = std::thread(&FusionRos::work, this);
  const std::string sync_window = grouping.sync_window > 0.0
      ? core::numberText(1e3 * grouping.sync_window, 3) + " ms"
      : "measured (the sensors' phases' arc + " + core::numberText(1e3 * grouping.phase_margin, 3) +
            " ms, at most " + core::numberText(100.0 * grouping.period_fraction, 3) +
            " % of the rig's frame period)";
  ROS_INFO_NAMED(name_, "%s: %zu sensors, method %s, window %d, lag %d, sync window %s, "
                 "max wait %.0f ms, world frame %s", name_.c_str(), sensor_names_.size(),
                 core::fusionMethodName(params.method).c_str(), params.window, params.lag,
                 sync_window.c_str(), 1e3 * grouping.max_wait, world_frame_.c_str());
}

FusionRos::~FusionRos() {
  // Unsubscribe first, so that no capture reaches the grouper while the worker stops.
  flood_timer_.stop();
  subscriptions_.clear();
  diagnostics_timer_.stop();
  reconfigure_.reset();
  stopping_ = true;
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void FusionRos::onMessage(int sensor) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_[sensor].messages;
  flood_guard_->count(sensor);
}

void FusionRos::checkFloods() {
  core::FloodGuard::Decisions decisions;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    decisions = flood_guard_->check(ros::WallTime::now().toSec());
    for (const core::FloodGuard::Stop& stop : decisions.stop) {
      counters_[stop.sensor].last_problem =
          "flooding: " + std::to_string(static_cast<long>(stop.rate)) + " messages/s";
      grouper_->setExcluded(stop.sensor, true);  // until a capture of it is admitted again
    }
  }
  const core::FloodGuardParams& params = flood_guard_->params();
  for (const core::FloodGuard::Stop& stop : decisions.stop) {
    SensorSubscription& sub = subscriptions_[stop.sensor];
    ROS_WARN_THROTTLE_NAMED(10.0, name_, "%s: sensor %s floods: %.0f messages/s, over %.0f (three per capture "
                   "at max_capture_rate %.0f Hz); not listened to for %.1f s", name_.c_str(),
                   sub.name.c_str(), stop.rate, params.max_rate, params.max_rate / 3.0, params.pause);
    sub.skeletons->unsubscribe();
    if (sub.mask) sub.mask->unsubscribe();
    if (sub.info) sub.info->unsubscribe();
  }
  for (int sensor : decisions.resume) {
    SensorSubscription& sub = subscriptions_[sensor];
    ROS_INFO_THROTTLE_NAMED(10.0, name_, "%s: sensor %s: listening again after its flood", name_.c_str(), sub.name.c_str());
    sub.skeletons->subscribe();
    if (sub.mask) sub.mask->subscribe();
    if (sub.info) sub.info->subscribe();
  }
}

void FusionRos::onSkeletons(int sensor, const SkeletonArray::ConstPtr& skeletons) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (counters_[sensor].masks_seen) return;  // paired with its mask by the synchronizer
  }
  onCapture(sensor, skeletons, nullptr, nullptr);
}

void FusionRos::onCapture(int sensor, const SkeletonArray::ConstPtr& skeletons,
                          const sensor_msgs::Image::ConstPtr& mask,
                          const sensor_msgs::CameraInfo::ConstPtr& info) {
  SensorSubscription& sub = subscriptions_[sensor];
  const ros::Time stamp = skeletons->header.stamp;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!admitAtTheDoor(sensor, stamp.toSec(), ros::WallTime::now().toSec())) return;
  }
  SensorFrame frame;
  std::string problem;
  bool no_transform = false;
  CaptureProblems problems;
  try {
    geometry_msgs::TransformStamped to_world =
        tf_buffer_.lookupTransform(world_frame_, skeletons->header.frame_id, stamp);
    frame = sensorFrameFromMessages(*skeletons, mask.get(), info.get(), fromMsg(to_world.transform),
                                    max_joint_distance_, &problems);
    frame.name = sub.name;
  } catch (const tf2::TransformException& error) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: sensor %s: no transform from %s to %s at %.3f (%s); "
                            "capture skipped", name_.c_str(), sub.name.c_str(),
                            skeletons->header.frame_id.c_str(), world_frame_.c_str(),
                            stamp.toSec(), error.what());
    problem = error.what();
    no_transform = true;
  } catch (const std::invalid_argument& error) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: sensor %s: %s; capture dropped", name_.c_str(),
                            sub.name.c_str(), error.what());
    problem = error.what();
  }
  if (!problems.far_joints.empty()) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: sensor %s: joints refused at %.3f: %s", name_.c_str(),
                            sub.name.c_str(), stamp.toSec(),
                            core::describeFarJoints(problems.far_joints, max_joint_distance_).c_str());
  }
  if (!problems.refused_mask.empty()) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: sensor %s: %s; the mask is left out", name_.c_str(),
                            sub.name.c_str(), problems.refused_mask.c_str());
  }
  const std::string unlabelled = describeUnlabelledUsers(problems);
  if (!unlabelled.empty()) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: sensor %s at %.3f: %s", name_.c_str(),
                            sub.name.c_str(), stamp.toSec(), unlabelled.c_str());
  }
  const std::string without_pixels = describeUsersWithoutPixels(problems);
  if (!without_pixels.empty()) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: sensor %s at %.3f: %s", name_.c_str(),
                            sub.name.c_str(), stamp.toSec(), without_pixels.c_str());
  }
  double newest = 0.0;  // of any sensor, before this capture
  long resets = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    SensorCounters& counters = counters_[sensor];
    // The first capture with a mask may repeat one just fused from the skeletons alone.
    if (mask && counters.skeletons_only > 0 && stamp.toSec() == counters.last_stamp) return;
    ++counters.captures;
    if (!mask) ++counters.skeletons_only;
    if (!problem.empty()) {
      ++(no_transform ? counters.no_transform : counters.invalid);
      counters.last_problem = problem;
      return;
    }
    counters.far_joints += static_cast<long>(problems.far_joints.size());
    if (!problems.refused_mask.empty()) {
      ++counters.refused_masks;
      counters.last_problem = problems.refused_mask;
    }
    if (!unlabelled.empty()) {
      counters.unlabelled_users += static_cast<long>(problems.unlabelled_users.size());
      counters.last_problem = unlabelled;
    }
    if (!without_pixels.empty()) {
      counters.users_without_pixels += static_cast<long>(problems.users_without_pixels.size());
      counters.last_problem = without_pixels;
    }
    for (const SensorCounters& other : counters_) newest = std::max(newest, other.last_stamp);
    counters.last_stamp = stamp.toSec();
    resets = grouper_->stats().resets;
    grouper_->add(sensor, stamp.toSec(), std::move(frame), ros::WallTime::now().toSec());
    resets = grouper_->stats().resets - resets;
  }
  if (resets > 0) {
    ROS_WARN_NAMED(name_, "%s: sensor %s: capture stamp %.3f is %.3f s older than the newest "
                   "capture (%.3f); the grouping starts afresh (a bag looping, a clock set back)",
                   name_.c_str(), sub.name.c_str(), stamp.toSec(), newest - stamp.toSec(), newest);
  }
  wake_.notify_one();
}

bool FusionRos::admitAtTheDoor(int sensor, double stamp, double arrival) {
  SensorCounters& counters = counters_[sensor];
  const std::string& name = sensor_names_[sensor];
  const core::ClockVerdict verdict = clock_guard_->check(sensor, stamp, arrival);
  if (verdict == core::ClockVerdict::kRefuse) {
    ++counters.captures;
    counters.last_problem = clock_guard_->reason(sensor);
    if (!counters.refused_at_door) {
      ROS_WARN_NAMED(name_, "%s: sensor %s quarantined: %s (stamp %.3f); its captures are "
                     "dropped until its stamps agree with the rig's again", name_.c_str(),
                     name.c_str(), counters.last_problem.c_str(), stamp);
    } else {
      ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: sensor %s quarantined: %s (stamp %.3f)",
                              name_.c_str(), name.c_str(), counters.last_problem.c_str(), stamp);
    }
    counters.refused_at_door = true;
    grouper_->setExcluded(sensor, true);
    return false;
  }
  if (verdict == core::ClockVerdict::kBagLoop) {
    ROS_WARN_NAMED(name_, "%s: every sensor's stamps went back (now %.3f at %s): a bag loop or "
                   "the rig's clock set back; the grouping and the fusion start afresh",
                   name_.c_str(), stamp, name.c_str());
    grouper_->reset();
    reset_fusion_ = true;
  }
  if (!thinner_->admit(sensor, stamp, arrival)) {
    ++counters.captures;
    if (!counters.refused_at_door) {
      ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: sensor %s sends %.0f captures/s, over its limit "
                              "%.0f/s: thinned to one capture per instant of the others",
                              name_.c_str(), name.c_str(), thinner_->rate(sensor, arrival),
                              thinner_->limit(sensor));
    }
    counters.refused_at_door = true;
    grouper_->setExcluded(sensor, true);
    return false;
  }
  if (counters.refused_at_door) {
    ROS_INFO_THROTTLE_NAMED(5.0, name_, "%s: sensor %s: its captures are admitted again",
                            name_.c_str(), name.c_str());
  }
  counters.refused_at_door = false;
  // A thinned sensor is not waited for: the group of the others goes out without it.
  grouper_->setExcluded(sensor, thinner_->thinned(sensor, arrival));
  return true;
}

void FusionRos::onReconfigure(FusionConfig& config, uint32_t /*level*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  core::FusionParams params = requested_params_;
  try {
    // The same checks as the parameter server's and the YAML file's (core/fusion_param_keys.h).
    core::setFusionMethod(config.method, &params);
    core::setFusionNumber(core::fusionNumberKey("mu"), config.mu, &params);
    core::setFusionNumber(core::fusionNumberKey("sigma"), config.sigma, &params);
    core::setFusionNumber(core::fusionNumberKey("sigma_scale"), config.sigma_scale, &params);
    core::setFusionNumber(core::fusionNumberKey("kalman/gate"), config.gate, &params);
    core::setFusionNumber(core::fusionNumberKey("lag"), config.lag, &params);
    core::validateFusionParams(params);
  } catch (const std::invalid_argument& error) {
    ROS_ERROR_NAMED(name_, "%s: reconfigure refused: %s; the previous values are kept (method %s, "
                    "mu %g, sigma %g, sigma_scale %g, gate %g, lag %d)", name_.c_str(), error.what(),
                    core::fusionMethodName(requested_params_.method).c_str(),
                    requested_params_.observation.mu, requested_params_.observation.sigma,
                    requested_params_.sigma_scale, requested_params_.kalman.gate, requested_params_.lag);
    config = configOf(requested_params_);  // what the server shows and stores
    return;
  }
  if (params.method != requested_params_.method) {
    ROS_INFO_NAMED(name_, "%s: method %s -> %s; the fusion restarts", name_.c_str(),
                   core::fusionMethodName(requested_params_.method).c_str(), config.method.c_str());
  }
  requested_params_ = params;
  new_params_ = params;
}

void FusionRos::work() {
  while (!stopping_ && ros::ok()) {
    std::vector<Group> groups;
    std::optional<core::FusionParams> params;
    bool reset = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(5));
      groups = grouper_->poll(ros::WallTime::now().toSec());
      params.swap(new_params_);
      reset = reset_fusion_;
      reset_fusion_ = false;
    }
    if (reset) fusion_->reset();
    if (params) {
      try {
        fusion_->setParams(*params);
      } catch (const std::invalid_argument& error) {
        ROS_ERROR_NAMED(name_, "%s: parameters not applied: %s", name_.c_str(), error.what());
      }
    }
    for (Group& group : groups) fuse(std::move(group));
  }
}

void FusionRos::fuse(Group&& group) {
  const double stamp = group.stamp, last_arrival = group.last_arrival;
  const std::vector<SensorFrame> inputs =
      core::sensorFramesOf(std::move(group), static_cast<int>(sensor_names_.size()));
  const std::vector<core::PersonEstimate> estimates = fusion_->process(stamp, inputs);
  const std::vector<Eigen::Vector3d> observing = core::observingSensorPositions(inputs);
  std::string members;  // the sensors of this frame, for the engine's messages about it
  for (size_t k = 0; k < inputs.size(); ++k) {
    if (!inputs[k].present) continue;
    members += (members.empty() ? "" : ", ") + sensor_names_[k];
  }
  long withheld = 0;
  std_msgs::Header header;
  header.stamp = ros::Time(stamp);
  header.frame_id = world_frame_;
  SkeletonArray fused;
  fused.header = header;
  std::map<double, SkeletonArray> smoothed;  // by stamp: tracks may lag differently
  std::vector<geometry_msgs::TransformStamped> joints;
  visualization_msgs::MarkerArray markers;
  const bool want_markers = markers_publisher_.getNumSubscribers() > 0;
  std::vector<core::Skeleton> published;  // every track's, for the debug image
  std::vector<core::FusionOutput> outputs;  // the estimates' outputs after the last check
  outputs.reserve(estimates.size());
  for (const core::PersonEstimate& estimate : estimates) {
    outputs.push_back(estimate.output);
    core::FusionOutput& output = outputs.back();
    for (const std::string& warning : output.warnings) {
      // The engine names the sensor of a sensor's problem; a frame's problem (its stamp) is
      // told with the sensors whose captures made the frame.
      if (warning.rfind("sensor ", 0) == 0) {
        ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: %s", name_.c_str(), warning.c_str());
      } else {
        ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: frame of %s at %.3f: %s", name_.c_str(),
                                members.c_str(), stamp, warning.c_str());
      }
    }
    if (!output.valid) continue;
    // The last check (core/input_plausibility.h): never a joint no sensor of the frame can see.
    std::vector<core::FarJoint> implausible =
        core::withholdImplausibleJoints(&output.skeleton, observing, max_joint_distance_);
    if (output.smoothed_valid) {
      const std::vector<core::FarJoint> lagged =
          core::withholdImplausibleJoints(&output.smoothed, observing, max_joint_distance_);
      implausible.insert(implausible.end(), lagged.begin(), lagged.end());
      output.smoothed_valid = output.smoothed.validJointCount() > 0;
    }
    if (!implausible.empty()) {
      withheld += static_cast<long>(implausible.size());
      ROS_ERROR_THROTTLE_NAMED(5.0, name_, "%s: fused joints withheld at %.3f (frame of %s): %s",
                               name_.c_str(), stamp, members.c_str(),
                               core::describeFarJoints(implausible, max_joint_distance_).c_str());
    }
    if (output.skeleton.validJointCount() == 0) continue;
    published.push_back(output.skeleton);
    fused.skeletons.push_back(toMsg(output.skeleton, estimate.track_id));
    if (output.smoothed_valid) {
      SkeletonArray& array = smoothed[output.smoothed_stamp];
      array.header.stamp = ros::Time(output.smoothed_stamp);
      array.header.frame_id = world_frame_;
      array.skeletons.push_back(toMsg(output.smoothed, estimate.track_id));
    }
    const std::string suffix = "_" + std::to_string(estimate.track_id);
    const core::JointFrames frames = core::jointFrames(output.skeleton);
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      if (!output.skeleton.isValid(joint)) continue;
      geometry_msgs::TransformStamped transform;
      transform.header = header;
      transform.child_frame_id = tf_prefix_ + core::jointName(joint) + suffix;
      transform.transform = toMsg(output.skeleton.positions[joint], frames.orientations[joint]);
      joints.push_back(transform);
    }
    if (want_markers) {
      appendSkeletonMarkers(output.skeleton, header, "fused", estimate.track_id,
                            trackColour(estimate.track_id), 0.2, &markers);
      if (output.skeleton.isValid(core::kHead)) {  // the track's id above its head
        markers.markers.push_back(textMarker(
            header, "fused_ids", estimate.track_id,
            output.skeleton.positions[core::kHead] + Eigen::Vector3d(0.0, 0.0, 0.25),
            "track " + std::to_string(estimate.track_id), trackColour(estimate.track_id), 0.2));
      }
    }
  }

  if (!fused.skeletons.empty()) {
    skeletons_publisher_.publish(fused);
    for (const auto& entry : smoothed) smoothed_publisher_.publish(entry.second);
    tf_broadcaster_.sendTransform(joints);
  }
  if (want_markers) {
    if (publish_sensor_markers_) {
      for (size_t k = 0; k < inputs.size(); ++k) {
        for (const core::SensorUser& user : inputs[k].users) {
          if (!user.has_skeleton) continue;
          appendSkeletonMarkers(user.skeleton, header, sensor_names_[k], user.user_id,
                                colour(0.5f, 0.5f, 0.9f, 0.6f), 0.2, &markers);
        }
      }
    }
    if (!markers.markers.empty()) markers_publisher_.publish(markers);
  }
  if (debug_publisher_.getNumSubscribers() > 0) publishDebugImage(inputs, header, published);

  std::lock_guard<std::mutex> lock(mutex_);
  for (size_t k = 0; k < inputs.size(); ++k) {
    if (inputs[k].present) ++counters_[k].fused;
  }
  withheld_joints_ += withheld;
  if (!fused.skeletons.empty()) {
    ++published_;
    latencies_.add(ros::WallTime::now().toSec() - last_arrival);
  }
  engine_stats_ = fusion_->engineStats();
  tracking_stats_ = fusion_->trackingStats();
  live_tracks_ = static_cast<long>(fusion_->tracks().size());
}

void FusionRos::publishDebugImage(const std::vector<SensorFrame>& inputs,
                                  const std_msgs::Header& header,
                                  const std::vector<core::Skeleton>& fused) {
  std::vector<core::OverlayView> views(inputs.size());
  for (size_t k = 0; k < inputs.size(); ++k) {
    core::everyonesPixels(inputs[k], &views[k].mask);
    views[k].camera = inputs[k].camera;
    views[k].name = sensor_names_[k];  // also for a sensor absent from this frame
    // A capture of skeletons alone has no intrinsics (sensorFrameFromMessages).
    if (inputs[k].present && inputs[k].camera.intrinsics().width <= 0) views[k].name += " (no mask)";
  }
  const cv::Mat overlay = core::debugOverlay(views, fused, renderer_, debug_image_width_);
  debug_publisher_.publish(rgbImageToMsg(overlay, header));
}

void FusionRos::diagnoseSensor(int sensor, diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  SensorCounters& counters = counters_[sensor];
  const double now = ros::Time::now().toSec();
  const ros::WallTime wall_now = ros::WallTime::now();
  const double elapsed = std::max(1e-3, (wall_now - counters.reported_at).toSec());
  const double rate = (counters.captures - counters.captures_reported) / elapsed;
  const long fused_since = counters.fused - counters.fused_reported;
  counters.captures_reported = counters.captures;
  counters.fused_reported = counters.fused;
  counters.reported_at = wall_now;
  const double age = counters.last_stamp > 0.0 ? now - counters.last_stamp : NAN;
  // A capture is three messages, or one from the skeletons alone.
  const long unpaired =
      counters.messages - 3 * (counters.captures - counters.skeletons_only) - counters.skeletons_only;
  const bool gone = grouper_->isGone(sensor, wall_now.toSec());
  const double offered_rate = thinner_->rate(sensor, wall_now.toSec());
  // OK only while its captures are fused: a refused sensor says why, in plain words.
  if (flood_guard_->paused(sensor)) {
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR,
                   "flooding: not listened to for a while (" + counters.last_problem + ")");
  } else if (clock_guard_->quarantined(sensor)) {
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR,
                   "quarantined: " + clock_guard_->reason(sensor) + "; its captures are dropped");
  } else if (thinner_->thinned(sensor, wall_now.toSec())) {
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR,
                   "thinned: " + std::to_string(std::lround(offered_rate)) +
                       " captures/s, over its limit of " +
                       std::to_string(std::lround(thinner_->limit(sensor))) +
                       "/s; at most one capture per instant of the others is kept");
  } else if (counters.captures == 0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no capture yet");
  } else if (gone) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "silent: not waited for");
  } else if (counters.invalid + counters.no_transform > 0 && rate < 1.0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "captures refused: " + counters.last_problem);
  } else if (fused_since == 0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                   "captures not fused lately" +
                       (counters.last_problem.empty() ? std::string() : " (last problem: " + counters.last_problem + ")"));
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "fusing");
  }
  status.add("masks", !counters.masks_expected ? "none (listed in ~sensors_without_masks)"
                     : counters.masks_seen       ? "used"
                                                 : "none received yet (skeletons fused alone)");
  status.add("captures fused from the skeletons alone", counters.skeletons_only);
  status.add("capture rate (Hz)", rate);
  status.add("age of the newest capture (s)", age);
  status.add("captures", counters.captures);
  status.add("unpaired messages (skeletons, user_mask, camera_info of different stamps)",
             std::max(0L, unpaired));
  status.add("refused captures (encoding, size, camera_info)", counters.invalid);
  status.add("captures without a transform", counters.no_transform);
  status.add("joints refused (farther than max_joint_distance)", counters.far_joints);
  status.add("masks left out (not camera_info's aspect ratio)", counters.refused_masks);
  status.add("user_ids refused as mask labels (0, over 255; fused without a mask)", counters.unlabelled_users);
  status.add("skeletons without a pixel in the user mask (fused without it)", counters.users_without_pixels);
  status.add("captures fused since the last report", fused_since);
  status.add("captures fused", counters.fused);
  status.add("stamps", clock_guard_->quarantined(sensor) ? "quarantined: " + clock_guard_->reason(sensor) : "sane");
  status.add("captures refused for their stamps (quarantined)", clock_guard_->refused(sensor));
  status.add("times quarantined for its stamps", clock_guard_->quarantines(sensor));
  status.add("captures per second offered (last 0.25 s)", offered_rate);
  status.add("capture rate limit (per second)", thinner_->limit(sensor));
  status.add("captures thinned out (over the rate limit)", thinner_->dropped(sensor));
  status.add("messages per second (last measured)", flood_guard_->lastRate(sensor));
  status.add("times unsubscribed for flooding", flood_guard_->stops(sensor));
  status.add("last problem", counters.last_problem);
}

void FusionRos::diagnoseFusion(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::WallTime now = ros::WallTime::now();
  const double elapsed = std::max(1e-3, (now - last_report_).toSec());
  const double rate = (published_ - published_reported_) / elapsed;
  published_reported_ = published_;
  last_report_ = now;
  const core::FrameGrouperStats& grouping = grouper_->stats();
  const core::FusionStats& engine = engine_stats_;
  if (published_ == 0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "nothing fused yet");
  } else if (rate < 1.0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no recent output");
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK,
                   "fusing with " + core::fusionMethodName(requested_params_.method));
  }
  // A group's last capture may come up to the window after its first: a max_wait not well
  // above it sends groups out partial (a 20 Hz rig's phases can spread over 45 ms).
  const double window = grouper_->syncWindow(), max_wait = grouper_->params().max_wait;
  if (window > max_wait - kMaxWaitMargin) {
    status.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN,
                        "sync window " + core::numberText(1e3 * window, 3) + " ms is within " +
                            core::numberText(1e3 * kMaxWaitMargin, 2) + " ms of max_wait " +
                            core::numberText(1e3 * max_wait, 3) +
                            " ms: groups may go out partial; raise ~max_wait");
  }
  status.add("output rate (Hz)", rate);
  status.add("latency p50 (ms)", 1e3 * latencies_.percentile(50));
  status.add("latency p99 (ms)", 1e3 * latencies_.percentile(99));
  status.add("latency max (ms)", 1e3 * latencies_.max());
  status.add("sync window (ms)", 1e3 * window);
  status.add("complete groups", grouping.complete_groups);
  status.add("partial groups", grouping.partial_groups);
  status.add("late captures dropped", grouping.late_frames);
  status.add("duplicate captures dropped (a sensor faster than the others)", grouping.replaced_duplicates);
  status.add("resets (stamps went back: bag loop)", grouping.resets + engine.resets);
  status.add("bag loops (every live sensor's stamps went back)", clock_guard_->bagLoops());
  status.add("groups dropped unpolled", grouping.dropped_unpolled);
  status.add("tracks alive", live_tracks_);
  status.add("tracks started", tracking_stats_.started);
  status.add("tracks ended", tracking_stats_.ended);
  status.add("sensor skeletons associated with a track", tracking_stats_.associated);
  status.add("sensor skeletons no track took (association rejections)", tracking_stats_.rejected);
  status.add("new tracks refused (within the gate of a live track)", tracking_stats_.duplicates);
  status.add("new tracks refused (max_tracks alive)", tracking_stats_.over_capacity);
  status.add("frames fused (summed over tracks)", engine.frames);
  status.add("stale frames dropped", engine.dropped_stale);
  status.add("re-initialisations (gap > max_gap)", engine.reinitialisations);
  status.add("person lost (no sensor skeleton for > max_coast)", engine.coasting_stops);
  status.add("NaN or infinite joints ignored", engine.input.invalid_joints);
  status.add("masks refused (size vs camera_info)", engine.input.rejected_masks);
  status.add("skeletons behind their camera", engine.input.rejected_skeletons);
  status.add("masks without a pixel of their person (left out)", engine.input.empty_masks);
  status.add("fused joints withheld (farther than max_joint_distance from every sensor)",
             withheld_joints_);
  status.add("Kalman measurements accepted", engine.gate.accepted);
  status.add("Kalman measurements rejected by the gate", engine.gate.rejected);
  for (int kind = 0; kind < core::kHypothesisKindCount; ++kind) {
    status.add(std::string("wins: ") + core::hypothesisKindName(static_cast<core::HypothesisKind>(kind)),
               engine.wins[kind]);
  }
}

}  // namespace skeleton_fusion
