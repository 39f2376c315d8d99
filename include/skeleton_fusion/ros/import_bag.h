// Writes an imported recording (import/recording_reader.h) into a bag, as a real rig would
// have recorded it: a sensor's rows on /<sensor>/skeletons in <sensor>_depth_optical_frame
// with a latched /tf_static world -> <sensor>_depth_optical_frame, or ground truth on
// /mocap/skeletons in the MoCap frame (no TF: `evaluate --align rigid` fits it). Appending
// puts a sensor's file and its MoCap file into one bag.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "skeleton_fusion/import/import_format.h"
#include "skeleton_fusion/import/recording_reader.h"

namespace skeleton_fusion {

// The default pose of an imported sensor: at (0, 0, 1 m), looking level along world +x, z up.
Eigen::Isometry3d defaultImportedSensorPose();

struct ImportBagOptions {
  std::string output;
  bool append = false;              // add to an existing bag (created when absent)
  std::string sensor = "kinect";    // kSensor: /<sensor>/skeletons, <sensor>_depth_optical_frame
  std::string world_frame = "world";
  // kSensor: <sensor>_depth_optical_frame -> world (the transform written to /tf_static).
  Eigen::Isometry3d sensor_to_world = defaultImportedSensorPose();
  std::string truth_frame = "mocap";  // kGroundTruth: the frame_id of /mocap/skeletons
  int user_id = 1;                    // of every skeleton written
};

struct ImportBagSummary {
  std::string topic;
  std::string frame;
  long messages = 0;
  long skeletons = 0;  // messages with a skeleton (the others have none: no joint was valid)
  bool tf_written = false;
};

// Throws std::runtime_error naming the bag and the topic when the bag cannot be written or,
// appending, already has the topic (import another sensor name, or into a new bag).
ImportBagSummary writeImportBag(const import::Recording& recording, import::OutputKind output,
                                const ImportBagOptions& options);

}  // namespace skeleton_fusion
