#include "skeleton_fusion/ros/evaluation_ros.h"

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <tf2/exceptions.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "skeleton_fusion/eval/evaluation_report.h"
#include "skeleton_fusion/ros/evaluation_rows.h"
#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/param_reading.h"

namespace skeleton_fusion {

namespace {

// A MoCap frame whose markers have not all come within this of a newer frame is used as it is.
constexpr double kMarkerWait = 0.1;  // s
constexpr double kTfSamplePeriod = 0.01;  // s: TF sources are read at 100 Hz

std::vector<std::string> stringList(const XmlRpc::XmlRpcValue& value, const std::string& key) {
  if (value.getType() == XmlRpc::XmlRpcValue::TypeString) return {static_cast<std::string>(value)};
  if (value.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    throw std::invalid_argument("~truth/joints/" + key + " must be a name or a list of names");
  }
  std::vector<std::string> items;
  for (int i = 0; i < value.size(); ++i) {
    if (value[i].getType() != XmlRpc::XmlRpcValue::TypeString) {
      throw std::invalid_argument("~truth/joints/" + key + " item " + std::to_string(i) +
                                  " must be a name");
    }
    items.push_back(static_cast<std::string>(value[i]));
  }
  return items;
}

bool writeText(const std::string& path, const std::string& text) {
  std::ofstream file(path);
  file << text;
  return static_cast<bool>(file);
}

}  // namespace

EvaluationRos::EvaluationRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name)
    : nh_(nh), pnh_(pnh), name_(name) {
  std::string source, latency;
  std::vector<std::string> estimates;
  world_frame_ = frameParam(pnh_, "world_frame", "world");
  source = stringParam(pnh_, "truth/source", "skeleton_array");
  truth_topic_ = stringParam(pnh_, "truth/topic", "mocap/skeletons");
  // ~latency is "auto" or a number (roslaunch makes value="0" an int, "0.05" a double).
  XmlRpc::XmlRpcValue latency_value;
  if (pnh_.getParam("latency", latency_value)) {
    if (latency_value.getType() == XmlRpc::XmlRpcValue::TypeString) {
      latency = static_cast<std::string>(latency_value);
    } else if (latency_value.getType() == XmlRpc::XmlRpcValue::TypeInt) {
      latency = std::to_string(static_cast<int>(latency_value));
    } else if (latency_value.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
      latency = std::to_string(static_cast<double>(latency_value));
    }
  } else {
    latency = "auto";
  }
  pnh_.param("estimates", estimates, std::vector<std::string>{"fusion/skeletons"});
  pnh_.param<std::string>("json", json_path_, "");
  pnh_.param<std::string>("csv", csv_path_, "");
  double summary_period = 5.0;
  summary_period = numberParam(pnh_, "summary_period", summary_period);
  if (!(summary_period > 0.0)) {
    throw std::invalid_argument("~summary_period " + std::to_string(summary_period) +
                                " s must be positive");
  }
  eval::EvaluationOptions options;
  const double range = numberParam(pnh_, "latency_range", 0.25);
  if (!(range > 0.0)) {
    throw std::invalid_argument("~latency_range " + std::to_string(range) + " s must be positive");
  }
  options.latency_search.min_latency = -range;
  options.latency_search.max_latency = range;
  options.match_gate = numberParam(pnh_, "match_gate", eval::kDefaultMatchGate);
  if (!(options.match_gate > 0.0) || !std::isfinite(options.match_gate)) {
    throw std::invalid_argument("~match_gate " + std::to_string(options.match_gate) +
                                " m must be positive and finite");
  }
  if (latency != "auto") {
    char* end = nullptr;
    const double seconds = std::strtod(latency.c_str(), &end);
    if (end == latency.c_str() || *end != '\0' || !std::isfinite(seconds)) {
      throw std::invalid_argument("~latency is '" + latency + "'; expected auto or seconds");
    }
    options.fixed_latency = seconds;
  }
  session_ = std::make_unique<eval::EvaluationSession>(options);

  if (source == "skeleton_array") {
    source_ = TruthSource::kSkeletonArray;
  } else if (source == "tf") {
    source_ = TruthSource::kTf;
  } else if (source == "pose") {
    source_ = TruthSource::kPose;
  } else if (source == "point") {
    source_ = TruthSource::kPoint;
  } else {
    throw std::invalid_argument("~truth/source is '" + source +
                                "'; expected skeleton_array, tf, pose or point");
  }
  if (source_ != TruthSource::kSkeletonArray) {
    XmlRpc::XmlRpcValue joints;
    if (!pnh_.getParam("truth/joints", joints) ||
        joints.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
      throw std::invalid_argument("~truth/source " + source +
                                  " needs ~truth/joints: a map from joint names to " +
                                  (source_ == TruthSource::kTf ? "TF frames" : "topics"));
    }
    for (auto& entry : joints) {
      const int joint = core::jointIndex(entry.first);
      if (joint < 0) {
        throw std::invalid_argument("~truth/joints: '" + entry.first +
                                    "' is not a joint (head, neck, torso, left_shoulder, ...)");
      }
      joint_sources_[joint] = stringList(entry.second, entry.first);
      marker_count_ += static_cast<int>(joint_sources_[joint].size());
    }
    if (marker_count_ == 0) throw std::invalid_argument("~truth/joints maps no joint");
  }
  if (estimates.empty()) throw std::invalid_argument("~estimates lists no topic");
  for (const std::string& topic : estimates) {
    if (evaluationRowOf(topic, truth_topic_).first.empty()) {
      throw std::invalid_argument("~estimates: '" + topic +
                                  "' is not <sensor>/skeletons or fusion[/<method>]/skeletons");
    }
  }

  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
  summary_publisher_ = nh_.advertise<std_msgs::String>("evaluation/summary", 1, true);
  switch (source_) {
    case TruthSource::kSkeletonArray:
      subscribers_.push_back(nh_.subscribe(truth_topic_, 200, &EvaluationRos::onTruthArray, this));
      break;
    case TruthSource::kTf:
      tf_timer_ = nh_.createTimer(ros::Duration(kTfSamplePeriod), &EvaluationRos::sampleTfTruth, this);
      break;
    case TruthSource::kPose:
    case TruthSource::kPoint:
      for (int joint = 0; joint < core::kJointCount; ++joint) {
        for (const std::string& topic : joint_sources_[joint]) {
          if (source_ == TruthSource::kPose) {
            subscribers_.push_back(nh_.subscribe<geometry_msgs::PoseStamped>(topic, 200,
                [this, joint](const geometry_msgs::PoseStamped::ConstPtr& m) {
                  onMarker(joint, m->header.stamp, m->header.frame_id,
                           {m->pose.position.x, m->pose.position.y, m->pose.position.z});
                }));
          } else {
            subscribers_.push_back(nh_.subscribe<geometry_msgs::PointStamped>(topic, 200,
                [this, joint](const geometry_msgs::PointStamped::ConstPtr& m) {
                  onMarker(joint, m->header.stamp, m->header.frame_id,
                           {m->point.x, m->point.y, m->point.z});
                }));
          }
        }
      }
      break;
  }
  for (const std::string& topic : estimates) {
    subscribers_.push_back(nh_.subscribe<SkeletonArray>(topic, 100,
        [this, topic](const SkeletonArray::ConstPtr& array) { onEstimate(topic, array); }));
  }
  summary_timer_ = nh_.createTimer(ros::Duration(summary_period), &EvaluationRos::summarise, this);
  ROS_INFO_NAMED(name_, "%s: truth from %s (%s), %zu estimate topics, latency %s, summary every %.0f s", name_.c_str(),
           source.c_str(), source_ == TruthSource::kSkeletonArray ? truth_topic_.c_str() : "~truth/joints",
           estimates.size(), latency.c_str(), summary_period);
}

bool EvaluationRos::toWorld(const std::string& frame, const ros::Time& stamp,
                            Eigen::Isometry3d* transform) {
  if (frame == world_frame_ || frame.empty()) {
    *transform = Eigen::Isometry3d::Identity();
    return true;
  }
  try {
    *transform = fromMsg(tf_buffer_.lookupTransform(world_frame_, frame, stamp).transform);
    return true;
  } catch (const tf2::TransformException& error) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: no transform from %s to %s at %.3f (%s)", name_.c_str(), frame.c_str(),
                      world_frame_.c_str(), stamp.toSec(), error.what());
    return false;
  }
}

void EvaluationRos::onTruthArray(const SkeletonArray::ConstPtr& array) {
  Eigen::Isometry3d to_world;
  if (!toWorld(array->header.frame_id, array->header.stamp, &to_world)) return;
  const std::vector<eval::IdentifiedSkeleton> people = identifiedSkeletonsOf(*array, &to_world);
  std::lock_guard<std::mutex> lock(mutex_);
  session_->addTruth(array->header.stamp.toSec(), people);  // none: nobody is there
  if (!people.empty()) ++truth_samples_;
}

void EvaluationRos::onMarker(int joint, const ros::Time& stamp, const std::string& frame_id,
                             const Eigen::Vector3d& position) {
  Eigen::Isometry3d to_world;
  if (!toWorld(frame_id, stamp, &to_world)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!last_truth_stamp_.isZero() && stamp <= last_truth_stamp_) return;  // its frame is done
  PendingTruth& pending = pending_truth_[stamp];
  if (pending.messages == 0) pending.sums.fill(Eigen::Vector3d::Zero());
  pending.sums[joint] += to_world * position;
  ++pending.counts[joint];
  ++pending.messages;
  flushPendingTruth(false);
}

void EvaluationRos::flushPendingTruth(bool all) {
  // Frames go out in stamp order, once complete or once a newer one is kMarkerWait ahead.
  while (!pending_truth_.empty()) {
    auto oldest = pending_truth_.begin();
    const ros::Time newest = pending_truth_.rbegin()->first;
    const bool complete = oldest->second.messages >= marker_count_;
    if (!all && !complete && (newest - oldest->first).toSec() < kMarkerWait) break;
    core::Skeleton truth;
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      if (oldest->second.counts[joint] == 0) continue;
      truth.positions[joint] = oldest->second.sums[joint] / oldest->second.counts[joint];
      truth.confidences[joint] = 1.0;
    }
    session_->addTruth(oldest->first.toSec(), truth);
    ++truth_samples_;
    last_truth_stamp_ = oldest->first;
    pending_truth_.erase(oldest);
  }
}

void EvaluationRos::sampleTfTruth(const ros::TimerEvent&) {
  // The newest instant every joint's frames are known at (a bridge broadcasts them together).
  ros::Time stamp;
  bool first = true;
  try {
    for (const auto& frames : joint_sources_) {
      for (const std::string& frame : frames) {
        const ros::Time latest = tf_buffer_.lookupTransform(world_frame_, frame, ros::Time(0)).header.stamp;
        if (first || latest < stamp) stamp = latest;
        first = false;
      }
    }
    if (first || (!last_truth_stamp_.isZero() && stamp <= last_truth_stamp_)) return;
    core::Skeleton truth;
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      if (joint_sources_[joint].empty()) continue;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const std::string& frame : joint_sources_[joint]) {
        const auto& t = tf_buffer_.lookupTransform(world_frame_, frame, stamp).transform.translation;
        sum += Eigen::Vector3d(t.x, t.y, t.z);
      }
      truth.positions[joint] = sum / static_cast<double>(joint_sources_[joint].size());
      truth.confidences[joint] = 1.0;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    session_->addTruth(stamp.toSec(), truth);
    ++truth_samples_;
    last_truth_stamp_ = stamp;
  } catch (const tf2::TransformException& error) {
    ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: MoCap frames not available in %s (%s)", name_.c_str(), world_frame_.c_str(),
                      error.what());
  }
}

void EvaluationRos::onEstimate(const std::string& topic, const SkeletonArray::ConstPtr& array) {
  const auto [row, is_sensor] = evaluationRowOf(topic, truth_topic_);
  const double stamp = array->header.stamp.toSec();
  Eigen::Isometry3d to_world = Eigen::Isometry3d::Identity();
  if (!array->skeletons.empty() && !toWorld(array->header.frame_id, array->header.stamp, &to_world)) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++no_transform_;
    return;
  }
  const std::vector<eval::IdentifiedSkeleton> skeletons = identifiedSkeletonsOf(*array, &to_world);
  std::lock_guard<std::mutex> lock(mutex_);
  session_->addEstimates(row, is_sensor, stamp, skeletons);
  ++estimates_;
}

void EvaluationRos::summarise(const ros::TimerEvent&) {
  eval::EvaluationResult result;
  long truth_samples, estimates, no_transform;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (source_ == TruthSource::kPose || source_ == TruthSource::kPoint) {
      // A frame still waiting for markers long after the last one will not be completed.
      if (!pending_truth_.empty() &&
          (ros::Time::now() - pending_truth_.rbegin()->first).toSec() > kMarkerWait) {
        flushPendingTruth(true);
      }
    }
    result = session_->result();
    truth_samples = truth_samples_;
    estimates = estimates_;
    no_transform = no_transform_;
  }
  std_msgs::String summary;
  summary.data = eval::reportJson(result.rows, result.latency, result.frames);
  summary_publisher_.publish(summary);
  if (!json_path_.empty() && !writeText(json_path_, summary.data)) {
    ROS_WARN_THROTTLE_NAMED(60.0, name_, "%s: cannot write %s", name_.c_str(), json_path_.c_str());
  }
  if (!csv_path_.empty() && !writeText(csv_path_, eval::reportCsv(result.rows))) {
    ROS_WARN_THROTTLE_NAMED(60.0, name_, "%s: cannot write %s", name_.c_str(), csv_path_.c_str());
  }
  for (const eval::ReportRow& row : result.rows) {
    if (row.name != "fusion") continue;
    const eval::AccuracyFigures& f = row.summary.overall;
    const eval::TrackingFigures t = row.tracking.value_or(eval::TrackingFigures());
    ROS_INFO_NAMED(name_, "%s: fusion %.1f/%.1f/%.1f/%.1f %% within 50/100/150/200 mm, MPJPE %.1f mm, "
             "%ld identity switches, MOTA %.1f %%, IDF1 %.1f %% "
             "(%ld truth samples, %ld estimates, latency %.1f ms)", name_.c_str(),
             100 * f.within[0], 100 * f.within[1], 100 * f.within[2], 100 * f.within[3],
             1e3 * f.mpjpe, t.id_switches, 100 * t.mota, 100 * t.idf1, truth_samples, estimates,
             1e3 * result.latency);
  }
  if (no_transform > 0) {
    ROS_WARN_THROTTLE_NAMED(60.0, name_, "%s: %ld estimates had no transform to %s", name_.c_str(), no_transform,
                      world_frame_.c_str());
  }
}

}  // namespace skeleton_fusion
