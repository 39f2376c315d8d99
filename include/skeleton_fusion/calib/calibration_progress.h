// How far a live calibration's collection has got, per sensor, for the console: captures with
// someone, views shared with another sensor (the pairs the calibration fits from), and the area
// of its view the person covered. A sensor with few shared views or a narrow area tells the
// walker where to go next. ROS-free.
#pragma once

#include <string>
#include <vector>

#include "skeleton_fusion/calib/sensor_recording.h"

namespace skeleton_fusion::calib {

struct ProgressParams {
  // s: a capture is shared when another sensor has a capture with someone within this (the
  // sensors' clocks may differ by some ms; their frames by half a period).
  double share_window = 0.05;
  double min_confidence = 0.5;  // torsos at or below are not counted for the area
  double percentile = 0.05;     // the area spans this to 1 - this of the torsos (outliers out)
};

struct SensorProgress {
  std::string name;
  long captures = 0;
  long with_someone = 0;
  long shared_views = 0;  // captures with someone that another sensor also saw someone at
  // The area the torsos covered in the sensor's view (0 when none): depth along the optical
  // axis and the horizontal angle off it.
  double nearest = 0.0, farthest = 0.0;  // m
  double width_degrees = 0.0;

  // One line, e.g. "xtion2: 412/450 with someone, 380 shared, area 1.4-3.6 m deep, 48 deg wide".
  std::string text() const;
};

std::vector<SensorProgress> calibrationProgress(const std::vector<SensorRecording>& recordings,
                                                const ProgressParams& params = ProgressParams());

}  // namespace skeleton_fusion::calib
