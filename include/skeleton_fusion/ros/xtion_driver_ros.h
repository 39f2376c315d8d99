// One Xtion (or any OpenNI2 depth sensor) as the fusion needs it: skeletons, a user mask and
// camera_info of each capture, all three with the capture's stamp (the device clock mapped to
// ROS time, driver/device_clock.h) and the frame <sensor>_depth_optical_frame.
//
// Skeletons and the user mask come from NiTE2 when it can be loaded (driver/nite2_library.h:
// ~nite2_path, then $NITE2, $NITE2_REDIST64, the loader's path); otherwise the mask comes from
// the depth alone (driver/depth_user_segmenter.h) and the skeletons, if ~external_skeletons
// names a topic, from another detector (any SkeletonArray, e.g. an adapter's: its frame moved to
// this sensor's optical frame by tf2 at its stamp), re-published with each capture within
// ~external_max_age of its stamp, each skeleton's user_id replaced by the label of the depth
// mask's user under most of its joints (driver/external_skeleton_labels.h; 0 when none).
// Everything device-side runs on a thread of its own: the constructor (a nodelet's onInit)
// only reads parameters and starts it; the thread opens the device, retries every second
// while it cannot, and reopens a device that was unplugged. Nothing calls exit().
//
// NiTE2 is one per process (driver/nite2_library.h, acquireNite2): drivers in one manager share
// one initialisation, and the last to stop shuts it down. Once a device is open, the device
// thread waits on NiTE or OpenNI2 for at most 200 ms at a time, so the destructor (a nodelet's
// unload) returns within about half a second even when the device has stopped streaming (while
// a device is being opened, within OpenNI2's open: about a second for an Xtion).
//
// `name` (the nodelet's getName(), or the node's ros::this_node::getName()) names the loggers
// (ROS_*_NAMED, as NODELET_* do) and the diagnostics; every message also names the sensor.
//
// Parameters (private): ~device_id (#1: the first device; #n, a serial, an OpenNI2 URI, or an
// .oni file), ~sensor_name (the namespace's last part), ~width ~height ~fps (320 240 30),
// ~publish_depth (false), ~nite2_path (""), ~use_nite (true), ~external_skeletons (""),
// ~external_max_age (0.1 s), ~frame_prefix ("": of the optical frame, e.g. rigA/),
// ~background/{learning_frames, foreground_threshold_mm,
// min_user_pixels, max_depth_mm, max_users, max_depth_step_mm}.
// Publishes (in its namespace) skeletons, user_mask (mono8 labels), camera_info (at the mask's
// resolution) and, if asked, depth/image_raw (16UC1, mm, 0 = no reading) with depth/camera_info
// (at the depth's resolution), all of a capture with one stamp and frame. Diagnostics (status
// "<name>: device", hardware_id the device's serial, or ~device_id while it is not open or has
// none): device open or not, frames per second, NiTE2 or depth-only, the last error. Service
// ~relearn_background (std_srvs/Empty).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/driver/depth_user_segmenter.h"
#include "skeleton_fusion/driver/device_clock.h"
#include "skeleton_fusion/driver/openni2_device.h"

namespace skeleton_fusion {

namespace driver {
class Nite2Library;
class Nite2UserTracker;
}  // namespace driver

class XtionDriverRos {
 public:
  XtionDriverRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name);
  ~XtionDriverRos();

 private:
  // What the diagnostics report; written by the device thread, under status_mutex_.
  struct Status {
    bool open = false;
    std::string uri, serial;
    std::string mode = "not started";  // "NiTE2 <version>" or "depth only (...)"
    long frames = 0;                   // captures published
    std::string last_error;
  };

  void run();
  bool openDevice();
  void closeDevice();
  void capture();
  void publish(const ros::Time& stamp, const std::vector<uint16_t>& labels, int width, int height,
               SkeletonArray skeletons, const driver::OpenNi2Device::DepthFrame& depth);
  void onExternalSkeletons(const SkeletonArray::ConstPtr& skeletons);
  bool onRelearn(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  void sleepInterruptibly(double seconds);
  void noteError(const std::string& error);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_, pnh_;
  std::string name_;  // of the nodelet or node: the loggers' and diagnostics' name
  std::string device_id_, sensor_name_, optical_frame_, nite2_path_, external_topic_;
  driver::OpenNi2Device::DepthMode mode_;
  bool publish_depth_ = false;
  bool use_nite_ = true;
  double external_max_age_ = 0.1;

  ros::Publisher skeletons_publisher_, mask_publisher_, info_publisher_, depth_publisher_,
      depth_info_publisher_;
  ros::Subscriber external_subscriber_;
  ros::ServiceServer relearn_service_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  diagnostic_updater::Updater diagnostics_;
  ros::Timer diagnostics_timer_;
  std::mutex status_mutex_;
  Status status_;
  long frames_reported_ = 0;  // status_.frames at the last diagnostics update
  ros::WallTime reported_at_;

  // The device thread's own.
  driver::OpenNi2Device device_;
  std::shared_ptr<driver::Nite2Library> nite_;  // a holder of the process's NiTE2
  std::unique_ptr<driver::Nite2UserTracker> tracker_;
  bool nite_tried_ = false;
  driver::DeviceClockMapper clock_;
  driver::OpenNi2Device::DepthFrame depth_;

  std::mutex segmenter_mutex_;  // the relearn service and the device thread
  std::unique_ptr<driver::DepthUserSegmenter> segmenter_;
  std::mutex external_mutex_;
  SkeletonArray::ConstPtr external_;  // the latest from the other detector, in our frame

  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace skeleton_fusion
