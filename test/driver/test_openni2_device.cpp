// Tests of OpenNi2Device: resolveDeviceId on hand-made device lists, then the real OpenNI2
// with its Dummy driver (a fake 320x240 depth device in /usr/lib/x86_64-linux-gnu/OpenNI2/
// Drivers, found from libOpenNI2's own directory, so from any working directory). The Dummy
// driver lists its device only once it has been opened, so tests that need it listed open it
// first; no test depends on another having run. Disconnection cannot be provoked with Dummy
// and is not tested here.
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "skeleton_fusion/driver/openni2_device.h"

using namespace skeleton_fusion::driver;

namespace {

using DeviceInfo = OpenNi2Device::DeviceInfo;
using ReadResult = OpenNi2Device::ReadResult;

constexpr int kReadTimeoutMs = 1000;  // Dummy sends a frame every 33 ms

DeviceInfo device(const std::string& uri, const std::string& name,
                  const std::string& serial = "") {
  DeviceInfo info;
  info.uri = uri;
  info.name = name;
  info.vendor = "PrimeSense";
  info.usb_vendor_id = 0x1d27;
  info.usb_product_id = 0x0601;
  info.serial = serial;
  return info;
}

// Three Xtions as OpenNI2 lists them: vendor/product@bus/address.
std::vector<DeviceInfo> threeXtions() {
  return {device("1d27/0601@1/5", "PS1080"), device("1d27/0601@2/7", "PS1080 B"),
          device("1d27/0601@2/9", "PS1080 C")};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

void printWarnings(const OpenNi2Device& camera) {
  for (const std::string& warning : camera.warnings()) {
    std::printf("warning: %s\n", warning.c_str());
  }
}

TEST(ResolveDeviceId, EmptyAndHashOneGiveTheFirstDevice) {
  std::string error;
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("", threeXtions(), &error), "1d27/0601@1/5");
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("#1", threeXtions(), &error), "1d27/0601@1/5");
}

TEST(ResolveDeviceId, HashTwoOfThreeGivesTheSecond) {
  std::string error;
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("#2", threeXtions(), &error), "1d27/0601@2/7")
      << error;
}

TEST(ResolveDeviceId, HashFourOfThreeListsAllThree) {
  std::string error;
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("#4", threeXtions(), &error), "");
  std::printf("error: %s\n", error.c_str());
  EXPECT_TRUE(contains(error, "'#4'")) << error;
  EXPECT_TRUE(contains(error, "3 devices seen")) << error;
  for (const DeviceInfo& info : threeXtions()) {
    EXPECT_TRUE(contains(error, "'" + info.uri + "' (" + info.name)) << error;
  }
}

TEST(ResolveDeviceId, BadDeviceNumbersAreRefused) {
  for (const std::string id : {"#0", "#x", "#-1", "#2x", "#99999999999999999999"}) {
    std::string error;
    EXPECT_EQ(OpenNi2Device::resolveDeviceId(id, threeXtions(), &error), "") << id;
    EXPECT_TRUE(contains(error, "'" + id + "'")) << error;
  }
}

TEST(ResolveDeviceId, MissingOniFileIsNamed) {
  const std::string path = "/nonexistent/recordings/session 1.oni";
  std::string error;
  EXPECT_EQ(OpenNi2Device::resolveDeviceId(path, threeXtions(), &error), "");
  std::printf("error: %s\n", error.c_str());
  EXPECT_TRUE(contains(error, "no recording at " + path)) << error;
}

TEST(ResolveDeviceId, RelativeMissingOniFileIsNamedAbsolute) {
  std::string error;
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("missing.ONI", {}, &error), "");
  const std::string absolute = (std::filesystem::current_path() / "missing.ONI").string();
  EXPECT_TRUE(contains(error, absolute)) << error;
}

TEST(ResolveDeviceId, ExistingOniFileGivesItsAbsolutePath) {
  const std::filesystem::path path = std::filesystem::path(testing::TempDir()) /
                                     ("openni2_device_test_" + std::to_string(getpid()) + ".oni");
  std::ofstream(path.string()) << "not a real recording";
  std::string error;
  // Recordings resolve without being listed.
  EXPECT_EQ(OpenNi2Device::resolveDeviceId(path.string(), {}, &error),
            std::filesystem::absolute(path).string())
      << error;
  std::filesystem::remove(path);
}

TEST(ResolveDeviceId, ListedUriIsTakenVerbatim) {
  std::string error;
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("1d27/0601@2/9", threeXtions(), &error),
            "1d27/0601@2/9")
      << error;
}

TEST(ResolveDeviceId, DummyIsTakenVerbatimEvenUnlisted) {
  std::string error;
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("Dummy", {}, &error), "Dummy") << error;
}

TEST(ResolveDeviceId, BusAtAddressMatchesTheUri) {
  std::string error;
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("2@9", threeXtions(), &error), "1d27/0601@2/9");
  // Address 0: the first device on that bus.
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("2@0", threeXtions(), &error), "1d27/0601@2/7");
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("3@1", threeXtions(), &error), "");
  EXPECT_TRUE(contains(error, "no device on USB bus 3 at address 1")) << error;
  EXPECT_TRUE(contains(error, "'1d27/0601@1/5'")) << error;
}

TEST(ResolveDeviceId, SerialMatchesWhenSerialsAreKnown) {
  std::vector<DeviceInfo> devices = threeXtions();
  std::string error;
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("1207250121", devices, &error), "");
  EXPECT_TRUE(contains(error, "no device's serial is known")) << error;

  devices[1].serial = "1207250121";
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("1207250121", devices, &error), "1d27/0601@2/7")
      << error;
  EXPECT_EQ(OpenNi2Device::resolveDeviceId("0000000000", devices, &error), "");
  EXPECT_TRUE(contains(error, "serial 1207250121")) << error;
  EXPECT_FALSE(contains(error, "no device's serial is known")) << error;
}

TEST(ResolveDeviceId, EmptyListSaysNoDeviceWasSeen) {
  for (const std::string id : {"", "#1", "1@5", "1207250121", "1d27/0601@1/5"}) {
    std::string error;
    EXPECT_EQ(OpenNi2Device::resolveDeviceId(id, {}, &error), "") << id;
    EXPECT_TRUE(contains(error, "no OpenNI2 device was seen")) << id << ": " << error;
  }
}

TEST(DummyDevice, IsListedOnceOpened) {
  OpenNi2Device camera;
  std::string error;
  ASSERT_TRUE(camera.open("Dummy", OpenNi2Device::DepthMode(), &error)) << error;
  const std::vector<DeviceInfo> devices = OpenNi2Device::listDevices(&error);
  bool listed = false;
  for (const DeviceInfo& info : devices) {
    std::printf("listed: uri '%s' name '%s' vendor '%s' usb %04x:%04x\n", info.uri.c_str(),
                info.name.c_str(), info.vendor.c_str(), info.usb_vendor_id,
                info.usb_product_id);
    if (info.uri == "Dummy") {
      listed = true;
      EXPECT_EQ(info.vendor, "Table Tennis");
    }
  }
  EXPECT_TRUE(listed);
  EXPECT_EQ(camera.info().uri, "Dummy");
}

TEST(DummyDevice, OpensAndReadsTenFrames) {
  OpenNi2Device camera;
  std::string error;
  ASSERT_TRUE(camera.open("Dummy", OpenNi2Device::DepthMode{320, 240, 30}, &error)) << error;
  printWarnings(camera);
  EXPECT_TRUE(camera.isOpen());
  EXPECT_NE(camera.nativeDevice(), nullptr);
  EXPECT_EQ(camera.serial(), "");  // Dummy has no serial number property
  EXPECT_EQ(camera.depthMode().width, 320);

  const double horizontal = camera.horizontalFieldOfView();
  const double vertical = camera.verticalFieldOfView();
  std::printf("field of view %.4f x %.4f rad (%s)\n", horizontal, vertical,
              camera.fieldOfViewFromDevice() ? "from the device" : "nominal");
  EXPECT_GT(horizontal, 0.8);  // an Xtion has about 1.01 x 0.79 rad
  EXPECT_LT(horizontal, 1.3);
  EXPECT_GT(vertical, 0.6);
  EXPECT_LT(vertical, horizontal);

  OpenNi2Device::DepthFrame frame;
  int last_index = -1;
  uint64_t last_timestamp = 0;
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(camera.readDepth(kReadTimeoutMs, &frame, &error), ReadResult::kFrame)
        << "frame " << i << ": " << error;
    std::printf("frame %d: index %d, timestamp %llu us\n", i, frame.frame_index,
                static_cast<unsigned long long>(frame.timestamp_us));
    EXPECT_EQ(frame.width, 320);
    EXPECT_EQ(frame.height, 240);
    ASSERT_EQ(frame.depth_mm.size(), 76800u);
    EXPECT_GT(frame.frame_index, last_index);
    EXPECT_GE(frame.timestamp_us, last_timestamp);
    // Dummy's frames: the top row all 2000 mm, stamped 33 ms per frame index.
    EXPECT_EQ(frame.depth_mm[0], 2000);
    EXPECT_EQ(frame.depth_mm[319], 2000);
    EXPECT_EQ(frame.timestamp_us, 33000u * static_cast<uint64_t>(frame.frame_index));
    last_index = frame.frame_index;
    last_timestamp = frame.timestamp_us;
  }
}

TEST(DummyDevice, ZeroTimeoutReturnsAtOnce) {
  OpenNi2Device camera;
  std::string error;
  ASSERT_TRUE(camera.open("Dummy", OpenNi2Device::DepthMode(), &error)) << error;
  OpenNi2Device::DepthFrame frame;
  ASSERT_EQ(camera.readDepth(kReadTimeoutMs, &frame, &error), ReadResult::kFrame) << error;
  const auto start = std::chrono::steady_clock::now();
  const ReadResult result = camera.readDepth(0, &frame, &error);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Right after a frame, the next one is 33 ms away: almost always a timeout.
  EXPECT_TRUE(result == ReadResult::kTimeout || result == ReadResult::kFrame);
  if (result == ReadResult::kTimeout) {
    EXPECT_TRUE(contains(error, "within 0 ms")) << error;
  }
  EXPECT_LT(elapsed_s, 0.5);
}

TEST(DummyDevice, UnsupportedModeFailsListingTheSupportedOnes) {
  OpenNi2Device camera;
  std::string error;
  EXPECT_FALSE(camera.open("Dummy", OpenNi2Device::DepthMode{1234, 77, 30}, &error));
  std::printf("error: %s\n", error.c_str());
  EXPECT_FALSE(camera.isOpen());
  EXPECT_EQ(camera.nativeDevice(), nullptr);
  EXPECT_TRUE(contains(error, "'Dummy'")) << error;
  EXPECT_TRUE(contains(error, "1234x77@30")) << error;
  EXPECT_TRUE(contains(error, "supported: 320x240@30 DEPTH_1_MM")) << error;
}

TEST(DummyDevice, NonPositiveModeFails) {
  OpenNi2Device camera;
  std::string error;
  EXPECT_FALSE(camera.open("Dummy", OpenNi2Device::DepthMode{320, 240, 0}, &error));
  EXPECT_TRUE(contains(error, "320x240@0")) << error;
}

TEST(DummyDevice, HashNineFailsListingTheDevices) {
  OpenNi2Device camera;
  std::string error;
  ASSERT_TRUE(camera.open("Dummy", OpenNi2Device::DepthMode(), &error)) << error;  // now listed
  camera.close();
  EXPECT_FALSE(camera.open("#9", OpenNi2Device::DepthMode(), &error));
  std::printf("error: %s\n", error.c_str());
  EXPECT_FALSE(camera.isOpen());
  EXPECT_TRUE(contains(error, "'#9'")) << error;
  EXPECT_TRUE(contains(error, "'Dummy'")) << error;
}

TEST(DummyDevice, MissingRecordingFailsNamingIt) {
  OpenNi2Device camera;
  std::string error;
  EXPECT_FALSE(camera.open("/nonexistent/take.oni", OpenNi2Device::DepthMode(), &error));
  EXPECT_TRUE(contains(error, "no recording at /nonexistent/take.oni")) << error;
}

TEST(DummyDevice, UnknownSerialFailsAfterReadingTheSerials) {
  OpenNi2Device camera;
  std::string error;
  ASSERT_TRUE(camera.open("Dummy", OpenNi2Device::DepthMode(), &error)) << error;  // now listed
  camera.close();
  EXPECT_FALSE(camera.open("NOSUCHSERIAL", OpenNi2Device::DepthMode(), &error));
  std::printf("error: %s\n", error.c_str());
  printWarnings(camera);
  EXPECT_TRUE(contains(error, "'NOSUCHSERIAL'")) << error;
  EXPECT_TRUE(contains(error, "'Dummy'")) << error;
  // Dummy was opened to read its serial, and has none.
  bool noted = false;
  for (const std::string& warning : camera.warnings()) {
    noted = noted || contains(warning, "'Dummy' reports no serial number");
  }
  EXPECT_TRUE(noted);
}

TEST(DummyDevice, CloseThenOpenAgain) {
  OpenNi2Device camera;
  std::string error;
  OpenNi2Device::DepthFrame frame;
  for (int cycle = 0; cycle < 3; ++cycle) {
    ASSERT_TRUE(camera.open("Dummy", OpenNi2Device::DepthMode(), &error))
        << "cycle " << cycle << ": " << error;
    ASSERT_EQ(camera.readDepth(kReadTimeoutMs, &frame, &error), ReadResult::kFrame)
        << "cycle " << cycle << ": " << error;
    EXPECT_EQ(frame.depth_mm.size(), 76800u);
    for (const std::string& warning : camera.warnings()) {
      EXPECT_FALSE(contains(warning, "disconnection listener")) << warning;
    }
    camera.close();
    EXPECT_FALSE(camera.isOpen());
    EXPECT_EQ(camera.nativeDevice(), nullptr);
    EXPECT_EQ(camera.info().uri, "Dummy");  // kept after close
  }
  // Opening without a read in between, and opening while open (which closes first).
  ASSERT_TRUE(camera.open("Dummy", OpenNi2Device::DepthMode(), &error)) << error;
  ASSERT_TRUE(camera.open("Dummy", OpenNi2Device::DepthMode(), &error)) << error;
  EXPECT_EQ(camera.readDepth(kReadTimeoutMs, &frame, &error), ReadResult::kFrame) << error;
}

TEST(DummyDevice, ReadWithoutAnOpenDeviceIsAnError) {
  OpenNi2Device never_opened;
  OpenNi2Device::DepthFrame frame;
  frame.frame_index = 42;
  std::string error;
  EXPECT_EQ(never_opened.readDepth(10, &frame, &error), ReadResult::kDisconnected);
  EXPECT_TRUE(contains(error, "no OpenNI2 device is open")) << error;
  EXPECT_EQ(frame.frame_index, 42);  // left as it was

  OpenNi2Device closed;
  ASSERT_TRUE(closed.open("Dummy", OpenNi2Device::DepthMode(), &error)) << error;
  closed.close();
  closed.close();  // twice is harmless
  error.clear();
  EXPECT_EQ(closed.readDepth(10, &frame, &error), ReadResult::kDisconnected);
  EXPECT_FALSE(error.empty());
}

}  // namespace
