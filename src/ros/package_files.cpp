#include "skeleton_fusion/ros/package_files.h"

#include <ros/package.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace skeleton_fusion {

namespace fs = std::filesystem;

std::string packageFile(const std::string& relative) {
  const std::string root = ros::package::getPath("skeleton_fusion");
  if (root.empty()) {
    throw std::runtime_error(
        "the package skeleton_fusion is not on ROS_PACKAGE_PATH, so its default " + relative +
        " cannot be found: source your workspace's setup.bash (devel or install), or name the "
        "file yourself");
  }
  return (fs::path(root) / relative).string();
}

namespace {
// A package file named by file or by name: a value without '/' and not ending in .yaml names
// config/<prefix>_NAME.yaml (`default_name`, if not empty, names config/<prefix>.yaml);
// anything else is a file, returned as given. `kind` ("error model profile") for the message.
std::string namedConfigFile(const std::string& file_or_name, const std::string& prefix,
                            const std::string& default_name, const std::string& kind) {
  const std::string suffix = ".yaml";
  const bool is_file = file_or_name.find('/') != std::string::npos ||
                       (file_or_name.size() >= suffix.size() &&
                        file_or_name.compare(file_or_name.size() - suffix.size(),
                                             suffix.size(), suffix) == 0);
  if (is_file) return file_or_name;
  const bool is_default = !default_name.empty() && file_or_name == default_name;
  const std::string relative = "config/" + prefix + (is_default ? "" : "_" + file_or_name) + suffix;
  const std::string path = packageFile(relative);
  if (fs::exists(path)) return path;
  std::vector<std::string> names;
  if (!default_name.empty()) names.push_back(default_name);
  const size_t first_named = names.size();
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(fs::path(path).parent_path(), error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix + "_", 0) == 0 && entry.path().extension() == suffix) {
      names.push_back(name.substr(prefix.size() + 1, name.size() - prefix.size() - 1 - suffix.size()));
    }
  }
  std::sort(names.begin() + first_named, names.end());
  std::string known;
  for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
  throw std::runtime_error("no " + kind + " '" + file_or_name + "' (no " + path + "); the package's " +
                           kind + "s: " + known + ", or name a .yaml file");
}
}  // namespace

std::string errorModelFile(const std::string& file_or_profile) {
  return namedConfigFile(file_or_profile, "nite_error_model", "default", "error model profile");
}

std::string sceneFile(const std::string& file_or_name) {
  return namedConfigFile(file_or_name, "scene", "", "scene");
}

std::string packageExecutable(const std::string& name) {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  const fs::path candidate = self.parent_path() / name;
  if (error || access(candidate.c_str(), X_OK) != 0) {
    throw std::runtime_error(candidate.string() + " is not there (or not executable): the " +
                             "package's scripts are installed beside its executables");
  }
  return candidate.string();
}

int runProgram(const std::string& program, const std::vector<std::string>& arguments) {
  std::vector<std::string> words{program};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ);
  if (spawned != 0) {
    throw std::runtime_error("cannot run " + program + ": " + std::strerror(spawned));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waiting for " + program + ": " + std::strerror(errno));
  }
  if (!WIFEXITED(status)) throw std::runtime_error(program + " was killed");
  return WEXITSTATUS(status);
}

}  // namespace skeleton_fusion
