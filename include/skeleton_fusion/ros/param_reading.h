// Reading one parameter of the parameter server with a message that names it: what every ROS
// class of the package uses for its numbers, strings and lists.
#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

namespace skeleton_fusion {

// A numeric parameter (int or double on the server), `fallback` when absent. Throws
// std::invalid_argument naming the key when it is not a finite number.
double numberParam(const ros::NodeHandle& pnh, const std::string& key, double fallback);

// A number within [min, max] (in `unit`, for the message), `fallback` when absent. Throws
// std::invalid_argument naming the key, the value and the range.
double numberParam(const ros::NodeHandle& pnh, const std::string& key, double fallback, double min,
                   double max, const std::string& unit);

// An integer parameter within [min, max], `fallback` when absent. Throws std::invalid_argument
// naming the key, the value and the range.
int integerParam(const ros::NodeHandle& pnh, const std::string& key, int fallback, int min, int max);

// A string parameter, `fallback` when absent. Throws std::invalid_argument naming the key
// when it is set to something else than a string.
std::string stringParam(const ros::NodeHandle& pnh, const std::string& key,
                        const std::string& fallback);

// A list of strings, `fallback` when absent. Throws std::invalid_argument naming the key when
// it is not a list of strings.
std::vector<std::string> stringListParam(const ros::NodeHandle& pnh, const std::string& key,
                                         const std::vector<std::string>& fallback);

// A frame id as tf2 takes it: a leading slash is dropped (tf2 frames have none). Throws
// std::invalid_argument naming the key when it is empty.
std::string frameParam(const ros::NodeHandle& pnh, const std::string& key,
                       const std::string& fallback);

}  // namespace skeleton_fusion
