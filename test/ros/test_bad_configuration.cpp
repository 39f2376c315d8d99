// rostest (bad_configuration.test): every refused configuration is refused loudly. A node exits
// non-zero at once with a message naming the value (so that required="true" and respawn
// react); a nodelet never throws into its manager: it stays inert and publishes an ERROR
// diagnostic naming the value. Also the parameter readers' own refusals (param_reading.h).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <cstdio>
#include <limits>
#include <map>
#include <vector>
#include <mutex>
#include <string>

#include "skeleton_fusion/ros/param_reading.h"

namespace sf = skeleton_fusion;

namespace {

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs a shell command line (the test's own fixed strings) to its end.
Outcome run(const std::string& command) {
  Outcome outcome;
  FILE* pipe = popen(("timeout 30 " + command + " 2>&1").c_str(), "r");
  if (!pipe) return outcome;
  char buffer[512];
  while (fgets(buffer, sizeof(buffer), pipe)) outcome.output += buffer;
  const int status = pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

XmlRpc::XmlRpcValue list(const std::vector<std::string>& items) {
  XmlRpc::XmlRpcValue value;
  value.setSize(static_cast<int>(items.size()));
  for (size_t k = 0; k < items.size(); ++k) value[static_cast<int>(k)] = items[k];
  return value;
}

struct NodeCase {
  const char* node;
  std::vector<std::pair<std::string, XmlRpc::XmlRpcValue>> parameters;  // private, set first
  const char* named;  // what the message must say
};

}  // namespace

TEST(BadConfiguration, NodesExitNonZeroNamingTheValue) {
  std::vector<std::string> seventeen;
  for (int k = 1; k <= 17; ++k) seventeen.push_back("s" + std::to_string(k));
  const NodeCase cases[] = {
      {"fusion_node", {{"method", "fancy"}}, "fancy"},
      {"fusion_node", {{"sensors", list(seventeen)}}, "17 sensors"},
      {"fusion_node", {{"sensors", list({})}}, "0 sensors"},
      {"fusion_node", {{"sensors", "xtion1"}}, "must be a list of strings"},
      {"fusion_node", {{"sensors", list({"xtion1", "xtion2", "xtion1"})}}, "xtion1 twice"},
      {"fusion_node", {{"method", 3}}, "must be a string"},
      {"fusion_node", {{"mu", -0.5}}, "mu is -0.5"},
      {"fusion_node", {{"mu", "abc"}}, "mu must be a number; it is a string ('abc')"},
      {"fusion_node", {{"sigma", 0.0}}, "sigma is 0; it must be 0 < value <= 10"},
      {"fusion_node", {{"window", 1e12}}, "window is 1e+12"},
      {"fusion_node", {{"sensors", list({"xtion1", ""})}}, "item 2 is empty"},
      {"fusion_node", {{"max_wait", -1.0}}, "max_wait is -1; it must be in 0..10 s"},
      {"fusion_node", {{"max_wait", 60.0}}, "max_wait is 60; it must be in 0..10 s"},
      {"fusion_node", {{"sync_window", 5.0}}, "sync_window is 5; it must be in 0..1 s"},
      {"fusion_node", {{"gone_after", 0.0}}, "gone_after is 0; it must be in 0.01..60 s"},
      {"fusion_node", {{"kalman/gate", std::numeric_limits<double>::infinity()}}, "gate is inf"},
      {"fusion_node", {{"window", 10}, {"lag", 10}}, "lag 10"},
      {"fusion_node", {{"window", 0}}, "window is 0"},
      {"fusion_node", {{"sigma", std::nan("")}}, "sigma is nan"},
      {"fusion_node", {{"max_wait", std::nan("")}}, "max_wait is nan"},
      {"fusion_node", {{"world_frame", "/"}}, "world_frame is empty"},
      {"simulator_node", {{"rig", "/nonexistent/rig.yaml"}}, "/nonexistent/rig.yaml"},
      {"simulator_node", {{"mocap_rate", 1e9}}, "mocap_rate"},
      {"evaluation_node", {{"latency", "soon"}}, "soon"},
      {"xtion_driver_node", {{"sensor_name", "xtion1"}, {"background/max_users", 300}}, "max_users"},
      {"xtion_driver_node", {}, "sensor_name is empty"},
  };
  ros::NodeHandle nh;
  int index = 0;
  for (const NodeCase& bad : cases) {
    const std::string name = "refused_" + std::to_string(++index);  // parameters of its own
    std::string described = bad.node;
    for (const auto& parameter : bad.parameters) {
      nh.setParam(name + "/" + parameter.first, parameter.second);
      described += " ~" + parameter.first + "=" + parameter.second.toXml();
    }
    const Outcome outcome = run(std::string("rosrun skeleton_fusion ") + bad.node + " __name:=" + name);
    EXPECT_EQ(outcome.exit_code, 1) << described << ":\n" << outcome.output;
    EXPECT_NE(outcome.output.find(bad.named), std::string::npos)
        << described << " does not say '" << bad.named << "':\n" << outcome.output;
  }
}

TEST(BadConfiguration, NodeletsStayInertWithAnErrorDiagnostic) {
  ros::NodeHandle nh;
  std::mutex mutex;
  std::map<std::string, std::string> errors;  // status name -> message, level ERROR
  auto subscriber = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 50,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& array) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& status : array->status) {
          if (status.level == diagnostic_msgs::DiagnosticStatus::ERROR) errors[status.name] = status.message;
        }
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  // Each nodelet in a manager of its own (standalone); the process must still be running
  // (the manager was not taken down) while it reports the refusal.
  const char* loads[][2] = {{"skeleton_fusion/FusionNodelet", "_method:=fancy"},
                            {"skeleton_fusion/SimulatorNodelet", "_rig:=/nonexistent/rig.yaml"}};
  for (const auto& load : loads) {
    const std::string name = std::string("inert_") + (std::string(load[0]).find("Fusion") != std::string::npos ? "fusion" : "simulator");
    const std::string command = std::string("exec /usr/lib/nodelet/nodelet standalone ") + load[0] +
                                " __name:=" + name + " " + load[1] + " > /dev/null 2>&1";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    const std::string status_name = name + ": configuration";
    std::string message;
    for (int i = 0; i < 200 && message.empty(); ++i) {
      ros::WallDuration(0.1).sleep();
      std::lock_guard<std::mutex> lock(mutex);
      if (errors.count(status_name)) message = errors[status_name];
    }
    int status = 0;
    const bool still_running = waitpid(pid, &status, WNOHANG) == 0;
    kill(pid, SIGINT);
    waitpid(pid, &status, 0);
    EXPECT_TRUE(still_running) << load[0] << ": the process ended";
    EXPECT_NE(message.find("configuration refused"), std::string::npos) << load[0] << ": no ERROR diagnostic '" << status_name << "'";
    EXPECT_NE(message.find(std::string(load[1]).substr(std::string(load[1]).find(":=") + 2)), std::string::npos)
        << load[0] << ": " << message;
  }
}

// dynamic_reconfigure's values go through the same checks as the parameter server's: a refused
// value leaves the previous one (the service answers it, the node says so); an accepted one
// applies.
TEST(BadConfiguration, ReconfigureRefusesWhatTheParametersWould) {
  const std::string log = "/tmp/test_bad_configuration_reconfigure_" + std::to_string(getpid()) + ".log";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string command = "exec rosrun skeleton_fusion fusion_node __name:=reconfigured > " + log + " 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  ros::NodeHandle nh;
  const std::string service = "/reconfigured/set_parameters";
  const bool up = ros::service::waitForService(service, ros::Duration(20.0));
  const auto set = [&](const char* name, double value, dynamic_reconfigure::Config* answer) {
    dynamic_reconfigure::Reconfigure call;
    if (std::string(name) == "lag") {
      dynamic_reconfigure::IntParameter parameter;
      parameter.name = name;
      parameter.value = static_cast<int>(value);
      call.request.config.ints.push_back(parameter);
    } else {
      dynamic_reconfigure::DoubleParameter parameter;
      parameter.name = name;
      parameter.value = value;
      call.request.config.doubles.push_back(parameter);
    }
    const bool called = ros::service::call(service, call);
    *answer = call.response.config;
    return called;
  };
  const auto number = [](const dynamic_reconfigure::Config& config, const std::string& name) {
    for (const auto& parameter : config.doubles) if (parameter.name == name) return parameter.value;
    for (const auto& parameter : config.ints) if (parameter.name == name) return double(parameter.value);
    return -1.0;
  };
  dynamic_reconfigure::Config answer;
  if (up) {
    EXPECT_TRUE(set("lag", 50, &answer));  // window 10 (config/fusion.yaml's default)
    EXPECT_EQ(number(answer, "lag"), 5.0) << "lag 50 >= window 10 was taken";
    EXPECT_TRUE(set("sigma", std::nan(""), &answer));
    EXPECT_EQ(number(answer, "sigma"), 0.1) << "sigma NaN was taken";
    EXPECT_TRUE(set("mu", 0.25, &answer));
    EXPECT_EQ(number(answer, "mu"), 0.25) << "a valid mu was refused";
    EXPECT_TRUE(set("lag", 7, &answer));
    EXPECT_EQ(number(answer, "lag"), 7.0) << "a valid lag was refused";
  }
  ros::WallDuration(0.5).sleep();  // the log flushed
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  std::ifstream file(log);
  std::stringstream text;
  text << file.rdbuf();
  std::remove(log.c_str());
  ASSERT_TRUE(up) << service << " never came up:\n" << text.str();
  EXPECT_NE(text.str().find("reconfigure refused: lag 50 must be in 0..9 (below window 10); the previous "
                            "values are kept"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("reconfigure refused: sigma is nan; it must be a finite number"),
            std::string::npos) << text.str();
}

TEST(ParamReading, RefusalsNameTheParameter) {
  ros::NodeHandle pnh("~");
  pnh.setParam("frame_slash", std::string("/world"));
  pnh.setParam("frame_empty", std::string(""));
  EXPECT_EQ(sf::frameParam(pnh, "frame_slash", "x"), "world");
  EXPECT_EQ(sf::frameParam(pnh, "frame_absent", "world"), "world");
  EXPECT_THROW(sf::frameParam(pnh, "frame_empty", "world"), std::invalid_argument);
  pnh.setParam("count", 7);
  pnh.setParam("fraction", 2.5);
  EXPECT_EQ(sf::integerParam(pnh, "count", 1, 0, 10), 7);
  try {
    sf::integerParam(pnh, "fraction", 1, 0, 10);
    ADD_FAILURE() << "2.5 taken as an integer";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("/fraction is 2.5"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(sf::integerParam(pnh, "count", 1, 0, 5), std::invalid_argument);
  EXPECT_EQ(sf::numberParam(pnh, "fraction", 1.0, 0.0, 2.5, "m"), 2.5);
  EXPECT_EQ(sf::numberParam(pnh, "fraction_absent", 1.5, 0.0, 2.5, "m"), 1.5);
  try {
    sf::numberParam(pnh, "fraction", 1.0, 0.0, 2.0, "m");
    ADD_FAILURE() << "2.5 taken within 0..2";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("/fraction is 2.5; it must be in 0..2 m"), std::string::npos)
        << error.what();
  }
  pnh.setParam("names", std::vector<std::string>{"a", "b"});
  EXPECT_EQ(sf::stringListParam(pnh, "names", {}), (std::vector<std::string>{"a", "b"}));
  EXPECT_THROW(sf::stringListParam(pnh, "count", {}), std::invalid_argument);
  EXPECT_THROW(sf::stringParam(pnh, "count", ""), std::invalid_argument);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_bad_configuration");
  return RUN_ALL_TESTS();
}
