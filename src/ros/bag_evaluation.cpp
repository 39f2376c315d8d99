#include "skeleton_fusion/ros/bag_evaluation.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <vector>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/ros/conversions.h"
#include "skeleton_fusion/ros/topic_names.h"
#include "skeleton_fusion/ros/bag_file.h"

namespace skeleton_fusion {

namespace {

// "the bag's topics: /mocap/skeletons (skeleton_fusion/SkeletonArray, 241 messages), ...", for
// messages that say why there is nothing to evaluate.
std::string topicsOf(const rosbag::Bag& bag) {
  std::vector<std::pair<std::string, std::string>> topics;  // topic, type
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* connection : all.getConnections()) {
    const std::pair<std::string, std::string> topic(connection->topic, connection->datatype);
    if (std::find(topics.begin(), topics.end(), topic) == topics.end()) topics.push_back(topic);
  }
  if (topics.empty()) return "the bag has no messages";
  std::sort(topics.begin(), topics.end());
  std::string text = "the bag's topics: ";
  for (size_t i = 0; i < topics.size(); ++i) {
    const long count = static_cast<long>(rosbag::View(bag, rosbag::TopicQuery(topics[i].first)).size());
    text += (i > 0 ? ", " : "") + topics[i].first + " (" + topics[i].second + ", " +
            std::to_string(count) + (count == 1 ? " message)" : " messages)");
  }
  return text;
}

}  // namespace

BagEvaluation evaluateBag(const BagEvaluationOptions& options,
                          const std::function<void(long, long)>& progress) {
  rosbag::Bag bag;
  openBagForReading(options.bag, &bag);
  tf2::BufferCore transforms(ros::Duration(24 * 3600.0));
  for (const rosbag::MessageInstance& message : rosbag::View(bag, rosbag::TopicQuery("/tf_static"))) {
    if (auto tf = message.instantiate<tf2_msgs::TFMessage>()) {
      for (const auto& transform : tf->transforms) transforms.setTransform(transform, "bag", true);
    }
  }
  for (const rosbag::MessageInstance& message : rosbag::View(bag, rosbag::TopicQuery("/tf"))) {
    if (auto tf = message.instantiate<tf2_msgs::TFMessage>()) {
      for (const auto& transform : tf->transforms) transforms.setTransform(transform, "bag", false);
    }
  }

  BagEvaluation evaluation;
  eval::EvaluationSession session(options.evaluation);
  rosbag::View view(bag);
  bool has_truth_topic = false;
  std::string other_truth;  // a SkeletonArray topic that is no row: truth under another name
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    const bool is_truth =
        withoutLeadingSlash(connection->topic) == withoutLeadingSlash(options.truth_topic);
    has_truth_topic = has_truth_topic || is_truth;
    if (!is_truth && connection->datatype == "skeleton_fusion/SkeletonArray" &&
        evaluationRowOf(connection->topic, options.truth_topic).first.empty()) {
      other_truth = connection->topic;
    }
  }
  if (!has_truth_topic && !other_truth.empty()) {
    // Truth there under another name: a mistyped --truth, not a recording without MoCap.
    throw std::invalid_argument(options.bag + ": no ground truth topic " + options.truth_topic +
                                "; " + topicsOf(bag));
  }
  evaluation.truth_topic_found = has_truth_topic;
  if (!has_truth_topic && options.evaluation.alignment.rigid) {
    throw std::invalid_argument(options.bag + ": --align rigid needs the ground truth, and there "
                                "is no topic " + options.truth_topic + "; " + topicsOf(bag));
  }
  // Rows in a fixed order: sensors by name, the methods from the baseline up, the main output.
  std::vector<std::pair<std::string, bool>> rows;
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    if (connection->datatype != "skeleton_fusion/SkeletonArray") continue;
    const auto row = evaluationRowOf(connection->topic, options.truth_topic);
    if (!row.first.empty() && std::find(rows.begin(), rows.end(), row) == rows.end()) {
      rows.push_back(row);
    }
  }
  const std::vector<std::string>& methods = core::fusionMethodNames();
  auto rank = [&methods](const std::pair<std::string, bool>& row) {
    if (row.second) return 0;
    const auto method = std::find(methods.begin(), methods.end(), row.first);
    if (method != methods.end()) return 1 + static_cast<int>(method - methods.begin());
    return row.first == "fusion" ? 100 : 101;
  };
  std::sort(rows.begin(), rows.end(), [&rank](const auto& a, const auto& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a.first < b.first;
  });
  for (const auto& row : rows) session.declareStream(row.first, row.second);
  const long total = static_cast<long>(view.size());
  long done = 0;
  for (const rosbag::MessageInstance& message : view) {
    if (progress && ++done % 2000 == 0) progress(done, total);
    if (message.getDataType() != "skeleton_fusion/SkeletonArray") continue;
    const SkeletonArray::ConstPtr array = message.instantiate<SkeletonArray>();
    if (!array) continue;
    const double stamp = array->header.stamp.toSec();
    const std::string& topic = message.getTopic();
    if (withoutLeadingSlash(topic) == withoutLeadingSlash(options.truth_topic)) {
      ++evaluation.truth_messages;
      if (evaluation.truth_frame.empty()) evaluation.truth_frame = array->header.frame_id;
      session.addTruth(stamp, identifiedSkeletonsOf(*array, nullptr));
      continue;
    }
    const auto [row, is_sensor] = evaluationRowOf(topic, options.truth_topic);
    if (row.empty()) continue;
    ++evaluation.estimate_messages;
    std::optional<Eigen::Isometry3d> to_world;
    if (!array->skeletons.empty() && array->header.frame_id != options.world_frame) {
      try {
        to_world = fromMsg(transforms.lookupTransform(options.world_frame, array->header.frame_id,
                                                      array->header.stamp).transform);
      } catch (const tf2::TransformException&) {
        ++evaluation.no_transform;
        continue;
      }
    }
    session.addEstimates(row, is_sensor, stamp,
                         identifiedSkeletonsOf(*array, to_world ? &*to_world : nullptr));
  }
  if (progress) progress(total, total);
  if (evaluation.estimate_messages == 0) {
    throw std::invalid_argument(options.bag + ": nothing to evaluate: no <sensor>/skeletons or "
                                "/fusion/.../skeletons topic; " + topicsOf(bag));
  }
  try {
    evaluation.result = session.result();
  } catch (const std::invalid_argument& error) {  // the alignment's: which bag, too
    throw std::invalid_argument(options.bag + ": " + error.what());
  }
  long scored = 0;
  for (const eval::ReportRow& row : evaluation.result.rows) scored += row.summary.frames;
  if (scored == 0 && evaluation.result.truth) {
    // Estimates, but none at an instant the truth covers (or none with a transform).
    std::string why = "none of the " + std::to_string(evaluation.estimate_messages) +
                      " estimates lies within the ground truth (" +
                      std::to_string(evaluation.truth_messages) + " messages on " +
                      options.truth_topic + ", " + std::to_string(session.truthSamples()) +
                      " with a person)";
    if (evaluation.no_transform > 0) {
      why += "; " + std::to_string(evaluation.no_transform) + " sensor skeletons had no "
             "transform to " + options.world_frame;
    }
    throw std::invalid_argument(options.bag + ": nothing to evaluate: " + why + "; " +
                                topicsOf(bag));
  }
  return evaluation;
}

}  // namespace skeleton_fusion
