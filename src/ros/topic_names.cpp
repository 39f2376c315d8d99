#include "skeleton_fusion/ros/topic_names.h"

namespace skeleton_fusion {

std::string withoutLeadingSlash(std::string name) {
  while (!name.empty() && name.front() == '/') name.erase(0, 1);
  return name;
}

std::string skeletonsTopicStem(const std::string& topic) {
  static const std::string suffix = "/skeletons";
  const std::string name = withoutLeadingSlash(topic);
  if (name.size() <= suffix.size() ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return "";
  }
  return name.substr(0, name.size() - suffix.size());
}

std::string nameInNamespaceOf(const std::string& private_namespace, const std::string& name) {
  if (!name.empty() && name.front() == '/') return name;
  const size_t slash = private_namespace.find_last_of('/');
  const std::string parent = slash == std::string::npos ? "" : private_namespace.substr(0, slash);
  return parent + "/" + name;
}

}  // namespace skeleton_fusion
