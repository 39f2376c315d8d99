// The fusion of N depth sensors as a ROS component: per sensor, skeletons, user mask and
// camera_info of one capture are paired exactly (message_filters); across sensors, captures are
// grouped by stamp (core/frame_grouper.h, any count of sensors) and each group is fused by the
// core engine of its person (core/person_fusion.h), on a worker thread of its own so that the
// nodelet manager's threads never wait for the fusion. A flooding sensor is unsubscribed for a
// while (core/flood_guard.h): roscpp reads every connection of a process on one network thread,
// which drains a flooded connection before it serves any other, so that on a busy machine a
// flood kept the manager from reading the nodelet's bond heartbeats for over bondcpp's 4 s, and
// the manager unloaded the nodelet (see docs/live_rig.md).
//
// Parameters (private namespace; config/fusion.yaml documents the fusion's own):
//   ~sensors        (string list) sensor namespaces, 1 to 16, each once   [xtion1, xtion2, xtion3]
//   ~sensors_without_masks (string list) those of ~sensors that publish skeletons only (a
//                   Kinect under its own tracker, openni_tracker): they are fused without the
//                   observation term and never waited on for a mask. Any other sensor is too
//                   until its first user_mask arrives (and paired exactly from then on)   []
//   ~world_frame    (string) frame of the fused output (a leading / is dropped)   world
//   ~tf_prefix      (string) prefix of the per-joint TF frames     fused/
//   ~sync_window    (double) s, captures of one instant lie within this; 0: measured from the
//                   stamps, the arc of the frame period holding the sensors' phases plus 4 ms,
//                   at most 90 % of the period (free-running sensors have any phase;
//                   core/frame_grouper.h)   0
//   ~max_wait       (double) s, a group is fused at most this long after its first capture  0.05
//   ~gone_after     (double) s, a sensor silent this long is not waited for   1.0
//   ~due_margin     (double) s; a group missing a sensor's capture goes out this long after
//                   that capture was due (the sensor's cadence and usual delay: a frame lost
//                   on the way), if max_wait has not come first; 0 to 1   0.015
//   ~publish_sensor_markers (bool) each sensor's raw skeleton in fusion/markers   true
//   ~debug_image_width (int) px, width of each sensor's tile in fusion/debug_image   160
//   ~max_capture_rate (double) Hz; a sensor sending more than three messages per capture at
//                   this rate (a flood) is unsubscribed for 0.75 s at a time, so that its traffic
//                   cannot starve the process's network thread; and a sensor faster than this
//                   or than 2.5 times the fastest other sensor is thinned at the door to one
//                   capture per instant of the others (core/capture_thinner.h); 0: never   150
//   ~clock_tolerance (double) s; a sensor whose stamps are this far from the rig's (its stamp
//                   minus arrival against the median of the other sensors'), go back, or are 0
//                   is quarantined on its own: its captures are dropped, counted and reported
//                   (core/sensor_clock_guard.h), 0.02 to 60   0.25
//   ~rejoin_after   (double) s of sane stamps after which a quarantined sensor is fused again,
//                   0 to 10   0.5
//   ~max_joint_distance (double) m; a sensor's joint farther than this from it is refused,
//                   and no fused joint is published farther than this from every sensor that
//                   saw the person   10
//   ~method, ~window, ~lag, ~mu, ~sigma, ~sigma_scale, ~dynamic_noise_floor,
//   ~sensor_jitter_at_2m, ~render_width, ~max_gap, ~max_jump_back, ~kalman_hypothesis,
//   ~kalman/{reference_step, position_process_noise, velocity_process_noise,
//            measurement_noise, velocity_decay, gate}, ~joint_speed_sigmas (15 values)
// Live-tunable through dynamic_reconfigure (cfg/Fusion.cfg): method, mu, sigma, sigma_scale,
// gate, lag.
// Subscribes <sensor>/skeletons, <sensor>/user_mask, <sensor>/camera_info (the two last not for
// ~sensors_without_masks); tf2 for extrinsics.
// Publishes fusion/skeletons (zero lag, world frame), fusion/skeletons_smoothed (fixed lag,
// stamped with its own time), fusion/markers, fusion/debug_image (only while subscribed),
// /diagnostics, and TF frames <tf_prefix><joint>_<track id>.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <message_filters/subscriber.h>
#include <message_filters/time_synchronizer.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <boost/thread/recursive_mutex.hpp>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "skeleton_fusion/FusionConfig.h"
#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/core/capture_thinner.h"
#include "skeleton_fusion/core/flood_guard.h"
#include "skeleton_fusion/core/frame_grouper.h"
#include "skeleton_fusion/core/input_plausibility.h"
#include "skeleton_fusion/core/person_fusion.h"
#include "skeleton_fusion/core/recent_samples.h"
#include "skeleton_fusion/core/sensor_clock_guard.h"
#include "skeleton_fusion/core/silhouette_renderer.h"

namespace skeleton_fusion {

class FusionRos {
 public:
  // `name` names the log lines and diagnostics: the nodelet's getName(), or the node's name.
  // Throws std::invalid_argument naming the parameter when the configuration is refused
  // (nothing has started then).
  FusionRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name);
  ~FusionRos();

 private:
  using SensorFrame = core::SensorFrame;  // one sensor's capture, ready for the core
  using Group = core::FrameGrouper<SensorFrame>::Group;
  using Synchronizer =
      message_filters::TimeSynchronizer<SkeletonArray, sensor_msgs::Image, sensor_msgs::CameraInfo>;
  struct SensorSubscription {
    std::string name;
    std::unique_ptr<message_filters::Subscriber<SkeletonArray>> skeletons;
    std::unique_ptr<message_filters::Subscriber<sensor_msgs::Image>> mask;
    std::unique_ptr<message_filters::Subscriber<sensor_msgs::CameraInfo>> info;
    std::unique_ptr<Synchronizer> synchronizer;  // none for a sensor without masks
  };
  // What happened to one sensor's messages (under mutex_), for diagnostics.
  struct SensorCounters {
    long messages = 0;      // on the three topics
    long captures = 0;      // paired into a capture of one stamp
    long invalid = 0;       // refused: encoding, size, camera_info
    long no_transform = 0;  // no extrinsics at the capture's stamp
    long captures_reported = 0;  // `captures` at the last diagnostics update
    ros::WallTime reported_at;   // when that was
    double last_stamp = 0.0;     // ROS time of the newest capture, 0 before any
    long far_joints = 0;         // joints refused: farther than max_joint_distance
    long refused_masks = 0;      // masks left out: not camera_info's aspect ratio
    long unlabelled_users = 0;      // skeletons whose user_id no mask label can carry (0, > 255)
    long users_without_pixels = 0;  // skeletons whose user_id has no pixel in the mask
    bool masks_expected = true;   // false: listed in ~sensors_without_masks
    bool masks_seen = false;      // a user_mask has come: captures are paired from then on
    long skeletons_only = 0;      // captures fused from the skeletons alone
    long fused = 0;               // captures that were members of a fused group
    long fused_reported = 0;      // `fused` at the last diagnostics update
    bool refused_at_door = false;  // its last capture was quarantined or thinned away
    std::string last_problem;
  };

  void onMessage(int sensor);
  // A paired capture; mask and info are null for skeletons alone (a sensor without masks).
  void onCapture(int sensor, const SkeletonArray::ConstPtr& skeletons,
                 const sensor_msgs::Image::ConstPtr& mask,
                 const sensor_msgs::CameraInfo::ConstPtr& info);
  // Any skeletons message: a capture of its own while the sensor has sent no mask.
  void onSkeletons(int sensor, const SkeletonArray::ConstPtr& skeletons);
  // The door (under mutex_, before any conversion): false when the capture is dropped, its
  // sensor quarantined for its stamps or thinned for its rate; a bag loop restarts the grouping.
  bool admitAtTheDoor(int sensor, double stamp, double arrival);
  void onReconfigure(FusionConfig& config, uint32_t level);
  void checkFloods();  // stops listening to flooding sensors, and listens again after the pause
  void work();
  void fuse(Group&& group);  // the group's frames are moved out
  void publishDebugImage(const std::vector<SensorFrame>& inputs, const std_msgs::Header& header,
                         const std::vector<core::Skeleton>& fused);
  void diagnoseSensor(int sensor, diagnostic_updater::DiagnosticStatusWrapper& status);
  void diagnoseFusion(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_, pnh_;
  std::string name_;
  std::vector<std::string> sensor_names_;
  std::string world_frame_, tf_prefix_;
  bool publish_sensor_markers_ = true;
  int debug_image_width_ = 160;
  double max_joint_distance_ = core::kDefaultMaxJointDistance;

  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Publisher skeletons_publisher_, smoothed_publisher_, markers_publisher_, debug_publisher_;
  std::vector<SensorSubscription> subscriptions_;
  diagnostic_updater::Updater diagnostics_;
  ros::Timer diagnostics_timer_;
  ros::WallTimer flood_timer_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<FusionConfig>> reconfigure_;

  // Shared between the subscriber callbacks, the worker, diagnostics and reconfigure, under
  // mutex_.
  std::mutex mutex_;
  std::condition_variable wake_;
  std::unique_ptr<core::FrameGrouper<SensorFrame>> grouper_;
  core::FusionParams requested_params_;           // the latest accepted by reconfigure
  std::optional<core::FusionParams> new_params_;  // for the worker to apply
  std::vector<SensorCounters> counters_;
  std::unique_ptr<core::FloodGuard> flood_guard_;
  std::unique_ptr<core::SensorClockGuard> clock_guard_;
  std::unique_ptr<core::CaptureThinner> thinner_;
  bool reset_fusion_ = false;  // a bag loop: the worker starts the fusion afresh
  long withheld_joints_ = 0;  // fused joints the last check withheld (none, unless a bug)
  core::FusionStats engine_stats_;  // the worker's engines' (summed), copied after each frame
  core::TrackingStats tracking_stats_;
  long live_tracks_ = 0;
  core::RecentSamples latencies_;   // s, last capture of a group to the fused publish
  long published_ = 0, published_reported_ = 0;
  ros::WallTime last_report_;
  std::atomic<bool> stopping_{false};

  // The worker's own.
  std::unique_ptr<core::PersonFusion> fusion_;
  core::SilhouetteRenderer renderer_;
  std::thread worker_;
};

}  // namespace skeleton_fusion
