#include "skeleton_fusion/ros/param_reading.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "skeleton_fusion/ros/topic_names.h"

namespace skeleton_fusion {

namespace {

std::string fullName(const ros::NodeHandle& pnh, const std::string& key) {
  return pnh.resolveName(key);
}

// What a parameter is on the server, as its refusal names it: "a string ('abc')", "a list".
std::string typeFound(const ros::NodeHandle& pnh, const std::string& key) {
  XmlRpc::XmlRpcValue value;
  if (!pnh.getParam(key, value)) return "unreadable";
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean: return std::string("a boolean (") + (bool(value) ? "true" : "false") + ")";
    case XmlRpc::XmlRpcValue::TypeInt: return "an integer (" + std::to_string(int(value)) + ")";
    case XmlRpc::XmlRpcValue::TypeDouble: return "a number (" + std::to_string(double(value)) + ")";
    case XmlRpc::XmlRpcValue::TypeString: return "a string ('" + std::string(value) + "')";
    case XmlRpc::XmlRpcValue::TypeArray: return "a list of " + std::to_string(value.size());
    case XmlRpc::XmlRpcValue::TypeStruct: return "a map (a namespace of parameters)";
    default: return "of another type";
  }
}

}  // namespace

double numberParam(const ros::NodeHandle& pnh, const std::string& key, double fallback) {
  // roscpp reads an int parameter as a double, and a double as a rounded int: read doubles.
  double value = fallback;
  if (!pnh.hasParam(key)) return value;
  if (!pnh.getParam(key, value)) {
    throw std::invalid_argument("parameter " + fullName(pnh, key) + " must be a number; it is " +
                                typeFound(pnh, key));
  }
  if (!std::isfinite(value)) {
    std::ostringstream message;
    message << "parameter " << fullName(pnh, key) << " is " << value << "; it must be a finite number";
    throw std::invalid_argument(message.str());
  }
  return value;
}

double numberParam(const ros::NodeHandle& pnh, const std::string& key, double fallback, double min,
                   double max, const std::string& unit) {
  const double value = numberParam(pnh, key, fallback);
  if (value < min || value > max) {
    std::ostringstream message;
    message << "parameter " << fullName(pnh, key) << " is " << value << "; it must be in " << min
            << ".." << max << " " << unit;
    throw std::invalid_argument(message.str());
  }
  return value;
}

int integerParam(const ros::NodeHandle& pnh, const std::string& key, int fallback, int min, int max) {
  const double value = numberParam(pnh, key, fallback);
  if (value != std::floor(value) || value < min || value > max) {
    std::ostringstream message;
    message << "parameter " << fullName(pnh, key) << " is " << value << "; it must be an integer in "
            << min << ".." << max;
    throw std::invalid_argument(message.str());
  }
  return static_cast<int>(value);
}

std::string stringParam(const ros::NodeHandle& pnh, const std::string& key,
                        const std::string& fallback) {
  std::string value = fallback;
  if (pnh.hasParam(key) && !pnh.getParam(key, value)) {
    throw std::invalid_argument("parameter " + fullName(pnh, key) + " must be a string; it is " +
                                typeFound(pnh, key));
  }
  return value;
}

std::vector<std::string> stringListParam(const ros::NodeHandle& pnh, const std::string& key,
                                         const std::vector<std::string>& fallback) {
  if (!pnh.hasParam(key)) return fallback;
  XmlRpc::XmlRpcValue list;
  pnh.getParam(key, list);
  if (list.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    throw std::invalid_argument("parameter " + fullName(pnh, key) +
                                " must be a list of strings, e.g. [xtion1, xtion2]; it is " +
                                typeFound(pnh, key));
  }
  std::vector<std::string> values;
  for (int k = 0; k < list.size(); ++k) {
    if (list[k].getType() != XmlRpc::XmlRpcValue::TypeString) {
      throw std::invalid_argument("parameter " + fullName(pnh, key) + ": item " +
                                  std::to_string(k + 1) + " is not a string (" + list[k].toXml() + ")");
    }
    values.push_back(static_cast<std::string>(list[k]));
  }
  return values;
}

std::string frameParam(const ros::NodeHandle& pnh, const std::string& key,
                       const std::string& fallback) {
  const std::string frame = withoutLeadingSlash(stringParam(pnh, key, fallback));
  if (frame.empty()) {
    throw std::invalid_argument("parameter " + fullName(pnh, key) + " is empty; it must name a frame");
  }
  return frame;
}

}  // namespace skeleton_fusion
