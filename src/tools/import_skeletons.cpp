// import_skeletons: a tabular skeleton recording (one row per frame: Kinect v2 or Azure Kinect
// exports, MoCap files, OpenSim TRC marker files) into a bag, as the format file describes it
// (config/import_format_*.yaml).
//   rosrun skeleton_fusion import_skeletons --format FORMAT.yaml --input FILE --output OUT.bag
//       [--sensor NAME] [--rate HZ | --duration S] [--start S] [--append] [--frame NAME]
//       [--sensor-position X,Y,Z] [--sensor-look-at X,Y,Z] [--world-frame NAME]
// A sensor's rows go to /<sensor>/skeletons in <sensor>_depth_optical_frame with /tf_static
// world -> that frame; ground truth to /mocap/skeletons in the MoCap frame. Bad rows are
// dropped and named by line. A bad command line exits 2; an unreadable format file or
// recording, a bag that cannot be written, or no valid row exits 1.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "command_line.h"
#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/ros/import_bag.h"

namespace core = skeleton_fusion::core;
namespace import = skeleton_fusion::import;
namespace tools = skeleton_fusion::tools;

namespace {

// "X,Y,Z" in metres, or false after command_line.fail().
bool pointFromText(const tools::CommandLine& command_line, const std::string& name,
                   const std::string& text, Eigen::Vector3d* point) {
  std::stringstream stream(text);
  std::string item;
  int count = 0;
  while (std::getline(stream, item, ',')) {
    if (count == 3 || !command_line.toNumber(name, item, tools::Bounds::closed(-1000.0, 1000.0, "m"),
                                             &(*point)[count])) {
      if (count == 3) command_line.fail("--" + name + " " + text + " is not X,Y,Z (three numbers, metres)");
      return false;
    }
    ++count;
  }
  if (count != 3) command_line.fail("--" + name + " " + text + " is not X,Y,Z (three numbers, metres)");
  return count == 3;
}

}  // namespace

int main(int argc, char** argv) {
  std::string format_path, input, output, sensor = "kinect", frame, world_frame = "world";
  std::string position_text = "0,0,1", look_at_text = "1,0,1";
  double rate = 0.0, duration = 0.0, start = 1.0;
  bool append = false;
  tools::CommandLine command_line(
      "import_skeletons",
      "--format FORMAT.yaml --input FILE --output OUT.bag [--sensor NAME] [--rate HZ | --duration S] "
      "[--start S] [--append]",
      "A tabular skeleton recording (one row per frame) into a bag, as the format file describes it\n"
      "(config/import_format_*.yaml): a sensor's rows on /<sensor>/skeletons in\n"
      "<sensor>_depth_optical_frame with /tf_static world -> that frame, or ground truth on\n"
      "/mocap/skeletons. Bad rows are dropped and named by line; the others keep their stamps.");
  command_line.required("format", &format_path, "FORMAT.yaml", "the format file (config/import_format_*.yaml)");
  command_line.required("input", &input, "FILE", "the recording");
  command_line.required("output", &output, "OUT.bag", "the bag written (or appended to, --append)");
  command_line.text("sensor", &sensor, "NAME", "a sensor format's name: topic /NAME/skeletons, frame NAME_depth_optical_frame");
  command_line.number("rate", &rate, "HZ", tools::Bounds::closed(0.0, 100000.0, "Hz"),
                      "row i at START + i / HZ, whatever the file's timestamps (0: the format's timestamps or rate)");
  command_line.number("duration", &duration, "S", tools::Bounds::closed(0.0, 86400.0, "s"),
                      "the rows evenly over S seconds, the first at START and the last at START + S, so that "
                      "two files of one interval at different rates align (0: --rate or the format's timing)");
  command_line.number("start", &start, "S", tools::Bounds::aboveZero(4e9, "s"), "the stamp of the first row");
  command_line.flag("append", &append, "add to OUT.bag (a sensor's file and its MoCap file in one bag) instead of replacing it");
  command_line.text("frame", &frame, "NAME", "a ground-truth format's frame", "the format's frame, else mocap");
  command_line.text("world-frame", &world_frame, "NAME", "the parent of the sensor's frame in /tf_static");
  command_line.text("sensor-position", &position_text, "X,Y,Z", "a sensor's position in the world frame (m)");
  command_line.text("sensor-look-at", &look_at_text, "X,Y,Z", "a world point on the sensor's optical axis (m); image up towards world +z");
  if (const auto status = command_line.parse(argc, argv)) return *status;
  if (rate > 0.0 && duration > 0.0) return command_line.fail("--rate and --duration exclude each other");
  Eigen::Vector3d position, look_at;
  if (!pointFromText(command_line, "sensor-position", position_text, &position) ||
      !pointFromText(command_line, "sensor-look-at", look_at_text, &look_at)) {
    return tools::kUsageError;
  }
  const Eigen::Vector3d axis = look_at - position;
  if (axis.norm() < 1e-6 || axis.normalized().cross(Eigen::Vector3d::UnitZ()).norm() < 1e-6) {
    return command_line.fail("--sensor-look-at " + look_at_text +
                             " must be away from --sensor-position and not straight above or below it");
  }
  try {
    const import::ImportFormat format = import::loadImportFormat(format_path);
    if (format.output == import::OutputKind::kSensor && command_line.given("frame")) {
      return command_line.fail("--frame is for ground-truth formats; " + format_path +
                               " is a sensor's (its frame is " + sensor + "_depth_optical_frame)");
    }
    import::RecordingTiming timing;
    timing.start = start;
    timing.rate = rate;
    timing.duration = duration;
    const import::Recording recording = import::readRecording(format, input, timing);
    std::cerr << recording.summary();
    if (recording.frames.empty()) {
      std::cerr << "import_skeletons: no valid row in " << input << ": nothing written\n";
      return 1;
    }
    skeleton_fusion::ImportBagOptions options;
    options.output = output;
    options.append = append;
    options.sensor = sensor;
    options.world_frame = world_frame;
    options.sensor_to_world =
        core::PinholeCamera::lookingAt(core::CameraIntrinsics(), position, look_at).worldToCamera().inverse();
    options.truth_frame = command_line.given("frame") ? frame : format.frame;
    const skeleton_fusion::ImportBagSummary summary =
        skeleton_fusion::writeImportBag(recording, format.output, options);
    std::cerr << output << ": " << summary.messages << " messages on " << summary.topic << " (frame "
              << summary.frame << ", " << summary.skeletons << " with a skeleton)"
              << (summary.tf_written ? ", /tf_static " + world_frame + " -> " + summary.frame : "")
              << (append ? " (appended)" : "") << "\n";
  } catch (const std::exception& error) {
    std::cerr << "import_skeletons: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
