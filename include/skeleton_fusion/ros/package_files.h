// The package's own files wherever it was built or installed: config/ and rviz/ under the
// package's path (the source tree in a devel space, share/skeleton_fusion in an install space,
// as rospack finds it), and its scripts beside its executables (lib/skeleton_fusion).
#pragma once

#include <string>
#include <vector>

namespace skeleton_fusion {

// `relative` (e.g. "config/rig_3_xtion.yaml") under the package's path. Throws
// std::runtime_error saying what to do when rospack does not know the package.
std::string packageFile(const std::string& relative);

// A NiTE error model named by file or by profile: a name without '/' and not ending in .yaml
// is a profile, "default" the package's config/nite_error_model.yaml and NAME its
// config/nite_error_model_NAME.yaml; anything else is a file, returned as given. Throws
// std::runtime_error naming the profile and listing the package's profiles when there is no
// such profile.
std::string errorModelFile(const std::string& file_or_profile);

// A scene named by file or by name: a name without '/' and not ending in .yaml is the package's
// config/scene_NAME.yaml (e.g. two_people_crossing); anything else is a file, returned as given.
// Throws std::runtime_error listing the package's scenes when there is no such scene.
std::string sceneFile(const std::string& file_or_name);

// An executable of the package (e.g. "plot_accuracy"), beside the running executable, as
// catkin installs (and relays in a devel space) the package's scripts. Throws
// std::runtime_error naming the path looked at when it is not there.
std::string packageExecutable(const std::string& name);

// Runs `program` with `arguments` (no shell: nothing in them is interpreted) and waits.
// Returns its exit status; throws std::runtime_error when it cannot be started or is killed.
int runProgram(const std::string& program, const std::vector<std::string>& arguments);

}  // namespace skeleton_fusion
