// rostest (fusion_shutdown.test): the fusion ends cleanly while a group is being fused. The
// fusion nodelet is loaded into the manager ~manager through its load service, and once it
// publishes, unloaded through the unload service `offset` ms after a fused output (0, 6, 12 ...
// ms: the next group is fused about every 33 ms, and some offsets fall within a fusion), ~cycles
// times. Each unload must succeed within kUnloadBound, the output stop, the manager live on
// (its list service answers, without /fusion) and the nodelet load again. Then fusion_node
// (FUSION_NODE_PATH) runs as a process of its own and gets SIGINT just after a fused output:
// it must exit 0 within kExitBound, not crash or hang.
#include <gtest/gtest.h>
#include <nodelet/NodeletList.h>
#include <nodelet/NodeletLoad.h>
#include <nodelet/NodeletUnload.h>
#include <ros/ros.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "skeleton_fusion/SkeletonArray.h"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kUnloadBound = 5.0;  // s: an unload waits for the fusion's worker thread
constexpr double kExitBound = 5.0;    // s: fusion_node after SIGINT
constexpr double kOutputTimeout = 30.0;  // s: first fused output after a load (TF, grouping)

// Counts the fused outputs on /fusion/skeletons and lets the test wait for the next one.
class OutputWatch {
 public:
  explicit OutputWatch(ros::NodeHandle& nh)
      : subscriber_(nh.subscribe("/fusion/skeletons", 100, &OutputWatch::onOutput, this)) {}
  long count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }
  // Waits until `more` outputs have come after the call; false on timeout.
  bool waitFor(long more, double timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    const long target = count_ + more;
    return arrived_.wait_for(lock, std::chrono::duration<double>(timeout),
                             [&] { return count_ >= target; });
  }

 private:
  void onOutput(const skeleton_fusion::SkeletonArray::ConstPtr&) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++count_;
    }
    arrived_.notify_all();
  }
  ros::Subscriber subscriber_;
  std::mutex mutex_;
  std::condition_variable arrived_;
  long count_ = 0;
};

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool listed(ros::ServiceClient& list, const std::string& name) {
  nodelet::NodeletList request;
  if (!list.call(request)) return false;
  return std::find(request.response.nodelets.begin(), request.response.nodelets.end(), name) !=
         request.response.nodelets.end();
}

}  // namespace

TEST(FusionShutdown, NodeletUnloadedDuringFusionAgainAndAgain) {
  ros::NodeHandle nh, pnh("~");
  const std::string manager = pnh.param<std::string>("manager", "/shutdown_manager");
  const int cycles = pnh.param("cycles", 6);
  OutputWatch output(nh);
  ros::ServiceClient load = nh.serviceClient<nodelet::NodeletLoad>(manager + "/load_nodelet");
  ros::ServiceClient unload = nh.serviceClient<nodelet::NodeletUnload>(manager + "/unload_nodelet");
  ros::ServiceClient list = nh.serviceClient<nodelet::NodeletList>(manager + "/list");
  ASSERT_TRUE(load.waitForExistence(ros::Duration(30.0))) << manager << " has no load service";
  ASSERT_TRUE(unload.waitForExistence(ros::Duration(5.0)));

  for (int cycle = 0; cycle < cycles; ++cycle) {
    const int offset_ms = 6 * cycle;
    nodelet::NodeletLoad request;
    request.request.name = "/fusion";
    request.request.type = "skeleton_fusion/FusionNodelet";
    ASSERT_TRUE(load.call(request) && request.response.success) << "load " << cycle;
    ASSERT_TRUE(output.waitFor(5, kOutputTimeout)) << "cycle " << cycle << ": no fused output";
    ASSERT_TRUE(output.waitFor(1, 2.0)) << "cycle " << cycle << ": the output stopped";
    std::this_thread::sleep_for(std::chrono::milliseconds(offset_ms));

    nodelet::NodeletUnload unload_request;
    unload_request.request.name = "/fusion";
    const Clock::time_point start = Clock::now();
    ASSERT_TRUE(unload.call(unload_request)) << "cycle " << cycle << ": the manager did not answer";
    const double took = secondsSince(start);
    EXPECT_TRUE(unload_request.response.success) << "cycle " << cycle;
    EXPECT_LT(took, kUnloadBound) << "cycle " << cycle << ": unloading took " << took << " s";
    std::printf("cycle %d: unloaded %d ms after a fused output, in %.0f ms\n", cycle, offset_ms, 1e3 * took);

    // Nothing published once unloaded (an output already sent may still arrive: wait first).
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const long after_unload = output.count();
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    EXPECT_EQ(output.count(), after_unload) << "cycle " << cycle << ": output after the unload";
    ASSERT_TRUE(list.waitForExistence(ros::Duration(2.0))) << "the manager is gone";
    EXPECT_FALSE(listed(list, "/fusion")) << "cycle " << cycle << ": /fusion still loaded";
  }
}

TEST(FusionShutdown, NodeInterruptedDuringFusionExitsCleanly) {
  ros::NodeHandle nh;
  OutputWatch output(nh);
  char name[] = "__name:=fusion_node_under_test";
  char path[] = FUSION_NODE_PATH;
  char* argv[] = {path, name, nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, path, nullptr, nullptr, argv, environ), 0) << "cannot start " << path;
  const bool published = output.waitFor(5, kOutputTimeout) && output.waitFor(1, 2.0);
  if (published) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGINT);
  const Clock::time_point start = Clock::now();
  int status = 0;
  pid_t done = 0;
  while ((done = waitpid(pid, &status, WNOHANG)) == 0 && secondsSince(start) < 3 * kExitBound) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double took = secondsSince(start);
  if (done == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "fusion_node still ran " << took << " s after SIGINT";
  }
  EXPECT_TRUE(published) << "fusion_node published no fused output";
  ASSERT_TRUE(WIFEXITED(status)) << "fusion_node ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_LT(took, kExitBound) << "fusion_node took " << took << " s to exit after SIGINT";
  std::printf("fusion_node exited %d, %.0f ms after SIGINT\n", WEXITSTATUS(status), 1e3 * took);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_fusion_shutdown");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
