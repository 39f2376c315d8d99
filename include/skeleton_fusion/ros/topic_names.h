// The package's topic names as the bag tools and the evaluation read them.
#pragma once

#include <string>

namespace skeleton_fusion {

// "xtion1/skeletons" for "/xtion1/skeletons": a bag holds resolved (absolute) names.
std::string withoutLeadingSlash(std::string name);

// The namespace of a .../skeletons topic ("xtion1" for "/xtion1/skeletons", "fusion/full" for
// "/fusion/full/skeletons"); empty when the topic is not one.
std::string skeletonsTopicStem(const std::string& topic);

// `name` resolved in the namespace that holds a private namespace, e.g. for
// "/rigA/azure1_adapter": "azure1/skeletons" -> "/rigA/azure1/skeletons", and for
// "/azure1_adapter": "/azure1/skeletons"; an absolute name is returned as it is. A nodelet's
// private namespace is its loader's name, while its own node handle takes the manager's
// namespace when it is loaded from the root namespace (roscpp's handle for "/" is the
// process's namespace), where the loader's remappings do not apply.
std::string nameInNamespaceOf(const std::string& private_namespace, const std::string& name);

}  // namespace skeleton_fusion
