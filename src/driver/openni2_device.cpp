#include "skeleton_fusion/driver/openni2_device.h"

#include <OpenNI.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

namespace skeleton_fusion::driver {

namespace {

constexpr double kPi = 3.14159265358979323846;
// The Xtion's depth field of view from its datasheet, for devices that do not report theirs.
constexpr double kNominalHorizontalFovRad = 58.0 * kPi / 180.0;
constexpr double kNominalVerticalFovRad = 45.0 * kPi / 180.0;
// The vendor OpenNI2's Dummy driver gives its devices ("Dummy", "Oz", "PingPong").
constexpr const char* kDummyVendor = "Table Tennis";
// The Dummy driver's frame thread sleeps 33 ms between frames and is never joined: see close().
constexpr int kDummyFirstFrameWaitMs = 1000;
constexpr int kDummyThreadExitWaitMs = 80;

std::mutex openni_init_mutex;
bool openni_initialised = false;

// OpenNI2, initialised on first success and never shut down (see the header comment). A failed
// initialisation is retried on the next call.
bool ensureOpenNi(std::string* error) {
  std::lock_guard<std::mutex> lock(openni_init_mutex);
  if (openni_initialised) return true;
  if (openni::OpenNI::initialize() != openni::STATUS_OK) {
    // OpenNI2 counts initialize() calls, failed ones too.
    const std::string why = openni::OpenNI::getExtendedError();
    openni::OpenNI::shutdown();
    if (error != nullptr) *error = why.empty() ? "OpenNI::initialize failed" : why;
    return false;
  }
  openni_initialised = true;
  return true;
}

// OpenNI2's extended error, which comes as tab-indented lines between blank ones, on one line.
std::string openNiError() {
  std::istringstream lines(openni::OpenNI::getExtendedError());
  std::string line, joined;
  while (std::getline(lines, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const auto last = line.find_last_not_of(" \t\r");
    if (!joined.empty()) joined += "; ";
    joined += line.substr(first, last - first + 1);
  }
  return joined;
}

std::string statusName(openni::Status status) {
  switch (status) {
    case openni::STATUS_OK: return "OK";
    case openni::STATUS_ERROR: return "ERROR";
    case openni::STATUS_NOT_IMPLEMENTED: return "NOT_IMPLEMENTED";
    case openni::STATUS_NOT_SUPPORTED: return "NOT_SUPPORTED";
    case openni::STATUS_BAD_PARAMETER: return "BAD_PARAMETER";
    case openni::STATUS_OUT_OF_FLOW: return "OUT_OF_FLOW";
    case openni::STATUS_NO_DEVICE: return "NO_DEVICE";
    case openni::STATUS_TIME_OUT: return "TIME_OUT";
  }
  return "status " + std::to_string(static_cast<int>(status));
}

// "NOT_IMPLEMENTED (Stream getProperty(7) failed)", for the call just made.
std::string describe(openni::Status status) {
  const std::string details = openNiError();
  return details.empty() ? statusName(status) : statusName(status) + " (" + details + ")";
}

std::string pixelFormatName(openni::PixelFormat format) {
  switch (format) {
    case openni::PIXEL_FORMAT_DEPTH_1_MM: return "DEPTH_1_MM";
    case openni::PIXEL_FORMAT_DEPTH_100_UM: return "DEPTH_100_UM";
    case openni::PIXEL_FORMAT_SHIFT_9_2: return "SHIFT_9_2";
    case openni::PIXEL_FORMAT_SHIFT_9_3: return "SHIFT_9_3";
    default: return "pixel format " + std::to_string(static_cast<int>(format));
  }
}

std::string modeText(int width, int height, int fps) {
  return std::to_string(width) + "x" + std::to_string(height) + "@" + std::to_string(fps);
}

std::string modeText(const openni::VideoMode& mode) {
  return modeText(mode.getResolutionX(), mode.getResolutionY(), mode.getFps()) + " " +
         pixelFormatName(mode.getPixelFormat());
}

OpenNi2Device::DeviceInfo toDeviceInfo(const openni::DeviceInfo& info) {
  OpenNi2Device::DeviceInfo converted;
  converted.uri = info.getUri();
  converted.name = info.getName();
  converted.vendor = info.getVendor();
  converted.usb_vendor_id = info.getUsbVendorId();
  converted.usb_product_id = info.getUsbProductId();
  return converted;
}

// The serial of an open device; empty, with `why`, when it reports none.
std::string readSerial(openni::Device& device, std::string* why) {
  char serial[ONI_MAX_STR] = {};
  int size = sizeof(serial);
  const openni::Status status =
      device.getProperty(ONI_DEVICE_PROPERTY_SERIAL_NUMBER, serial, &size);
  if (status != openni::STATUS_OK) {
    *why = describe(status);
    return "";
  }
  serial[sizeof(serial) - 1] = '\0';
  if (serial[0] == '\0') *why = "empty serial number";
  return serial;
}

std::string deviceListText(const std::vector<OpenNi2Device::DeviceInfo>& devices) {
  if (devices.empty()) return "no OpenNI2 device was seen";
  std::string text = std::to_string(devices.size()) +
                     (devices.size() == 1 ? " device" : " devices") + " seen:";
  for (std::size_t i = 0; i < devices.size(); ++i) {
    const OpenNi2Device::DeviceInfo& device = devices[i];
    text += (i == 0 ? " #" : ", #") + std::to_string(i + 1) + " '" + device.uri + "' (" +
            (device.name.empty() ? "no name" : device.name);
    if (!device.serial.empty()) text += ", serial " + device.serial;
    text += ")";
  }
  return text;
}

bool allDigits(const std::string& text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

bool endsWithOni(const std::string& text) {
  if (text.size() < 4) return false;
  std::string suffix = text.substr(text.size() - 4);
  std::transform(suffix.begin(), suffix.end(), suffix.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return suffix == ".oni";
}

// "<bus>@<address>", both decimal, as lsusb prints them.
bool isBusAddress(const std::string& device_id) {
  const auto at = device_id.find('@');
  return at != std::string::npos && allDigits(device_id.substr(0, at)) &&
         allDigits(device_id.substr(at + 1));
}

// Neither a device number, a bus address nor a recording: only a serial could still match.
bool couldBeSerial(const std::string& device_id) {
  return !device_id.empty() && device_id[0] != '#' && !endsWithOni(device_id) &&
         !isBusAddress(device_id);
}

bool fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}

}  // namespace

struct OpenNi2Device::OpenNiHandles {
  // Flags the device of `uri` as gone when its driver reports it unplugged. Called on the
  // driver's thread, hence the atomic.
  class DisconnectionListener : public openni::OpenNI::DeviceDisconnectedListener {
   public:
    void onDeviceDisconnected(const openni::DeviceInfo* info) override {
      if (info != nullptr && uri == info->getUri()) disconnected = true;
    }
    std::string uri;  // set before the listener is added
    std::atomic<bool> disconnected{false};
  };

  openni::Device device;
  openni::VideoStream depth;
  DisconnectionListener listener;
  bool listener_added = false;
};

std::vector<OpenNi2Device::DeviceInfo> OpenNi2Device::listDevices(std::string* error) {
  std::vector<DeviceInfo> devices;
  std::string why;
  if (!ensureOpenNi(&why)) {
    fail(error, "OpenNI2 did not initialise: " + why);
    return devices;
  }
  openni::Array<openni::DeviceInfo> listed;
  openni::OpenNI::enumerateDevices(&listed);
  for (int i = 0; i < listed.getSize(); ++i) devices.push_back(toDeviceInfo(listed[i]));
  return devices;
}

std::vector<OpenNi2Device::DeviceInfo> OpenNi2Device::listDevicesWithSerials(
    std::vector<std::string>* notes) {
  std::string why;
  std::vector<DeviceInfo> devices = listDevices(&why);
  if (!why.empty() && notes != nullptr) notes->push_back(why);
  for (DeviceInfo& info : devices) {
    // OpenNI2 counts the opens of a device within the process, so a device already open here
    // stays open; one held by another process fails to open and is skipped.
    openni::Device device;
    const openni::Status status = device.open(info.uri.c_str());
    if (status != openni::STATUS_OK) {
      if (notes != nullptr) {
        notes->push_back("serial of '" + info.uri + "' not read: it did not open: " +
                         describe(status));
      }
      continue;
    }
    info.serial = readSerial(device, &why);
    if (info.serial.empty() && notes != nullptr) {
      notes->push_back("'" + info.uri + "' reports no serial number: " + why);
    }
    device.close();
  }
  return devices;
}

std::string OpenNi2Device::resolveDeviceId(const std::string& device_id,
                                           const std::vector<DeviceInfo>& devices,
                                           std::string* error) {
  const std::string id = device_id.empty() ? "#1" : device_id;
  const std::string quoted = "device_id '" + device_id + "'";
  const auto nothing = [&](const std::string& why) {
    fail(error, quoted + ": " + why);
    return std::string();
  };

  if (id[0] == '#') {
    const std::string number = id.substr(1);
    // Nine digits at most: a larger number is out of range anyway and would overflow stoi.
    if (!allDigits(number) || number.size() > 9 || std::stoi(number) < 1) {
      return nothing("'#' must be followed by a device number from 1; " +
                     deviceListText(devices));
    }
    const std::size_t index = static_cast<std::size_t>(std::stoi(number)) - 1;
    if (index >= devices.size()) {
      return nothing("there is no device " + id + ": " + deviceListText(devices));
    }
    return devices[index].uri;
  }

  if (endsWithOni(id)) {
    std::error_code no_absolute, no_status;
    std::filesystem::path path = std::filesystem::absolute(id, no_absolute);
    if (no_absolute) path = id;
    if (!std::filesystem::is_regular_file(path, no_status)) {
      // Relative paths are relative to the node's working directory (~/.ros under roslaunch).
      return nothing("no recording at " + path.string());
    }
    return path.string();
  }

  for (const DeviceInfo& device : devices) {
    if (device.uri == id) return id;
  }
  // The Dummy driver lists its device only once it has been opened.
  if (id == "Dummy") return id;

  if (isBusAddress(id)) {
    const auto at = id.find('@');
    const int bus = std::stoi(id.substr(0, at));
    const int address = std::stoi(id.substr(at + 1));
    // PS1080 URIs end in "@<bus>/<address>".
    for (const DeviceInfo& device : devices) {
      const auto uri_at = device.uri.rfind('@');
      const auto slash = device.uri.find('/', uri_at == std::string::npos ? 0 : uri_at);
      if (uri_at == std::string::npos || slash == std::string::npos) continue;
      const std::string uri_bus = device.uri.substr(uri_at + 1, slash - uri_at - 1);
      const std::string uri_address = device.uri.substr(slash + 1);
      if (!allDigits(uri_bus) || !allDigits(uri_address) || uri_bus.size() > 9 ||
          uri_address.size() > 9) {
        continue;
      }
      if (std::stoi(uri_bus) == bus && (address == 0 || std::stoi(uri_address) == address)) {
        return device.uri;
      }
    }
    return nothing("no device on USB bus " + std::to_string(bus) +
                   (address == 0 ? "" : " at address " + std::to_string(address)) + ": " +
                   deviceListText(devices));
  }

  for (const DeviceInfo& device : devices) {
    if (!device.serial.empty() && device.serial == id) return device.uri;
  }
  const bool serials_known = std::any_of(devices.begin(), devices.end(),
                                         [](const DeviceInfo& d) { return !d.serial.empty(); });
  return nothing(std::string("neither a device number (#n), a bus@address, an .oni path, a "
                             "listed URI nor a serial number") +
                 (serials_known || devices.empty() ? "" : " (no device's serial is known)") + "; " +
                 deviceListText(devices));
}

OpenNi2Device::OpenNi2Device() : handles_(std::make_unique<OpenNiHandles>()) {}

OpenNi2Device::~OpenNi2Device() { close(); }

bool OpenNi2Device::isOpen() const { return open_; }

void* OpenNi2Device::nativeDevice() { return open_ ? &handles_->device : nullptr; }

bool OpenNi2Device::failOpen(const std::string& message, std::string* error) {
  close();
  return fail(error, message);
}

bool OpenNi2Device::open(const std::string& device_id, const DepthMode& mode,
                         std::string* error) {
  close();
  warnings_.clear();
  const std::string quoted = "OpenNI2 device '" + device_id + "'";
  if (mode.width <= 0 || mode.height <= 0 || mode.fps <= 0) {
    return fail(error, "cannot open " + quoted + ": depth mode " +
                           modeText(mode.width, mode.height, mode.fps) + " is not positive");
  }
  std::string why;
  if (!ensureOpenNi(&why)) {
    return fail(error, "cannot open " + quoted + ": OpenNI2 did not initialise: " + why);
  }

  std::string uri = resolveDeviceId(device_id, listDevices(), &why);
  if (uri.empty() && couldBeSerial(device_id)) {
    uri = resolveDeviceId(device_id, listDevicesWithSerials(&warnings_), &why);
  }
  if (uri.empty()) return fail(error, "cannot open OpenNI2 device: " + why);
  const std::string opening = "cannot open " + quoted +
                              (uri == device_id ? "" : " (URI '" + uri + "')") + ": ";

  openni::Device& device = handles_->device;
  openni::Status status = device.open(uri.c_str());
  if (status != openni::STATUS_OK) return fail(error, opening + describe(status));
  open_ = true;  // from here on, failures close again
  info_ = toDeviceInfo(device.getDeviceInfo());
  info_.serial = readSerial(device, &why);
  if (info_.serial.empty()) warnings_.push_back("the device reports no serial number: " + why);

  const openni::SensorInfo* sensor = device.getSensorInfo(openni::SENSOR_DEPTH);
  if (sensor == nullptr) return failOpen(opening + "it has no depth sensor", error);
  const openni::Array<openni::VideoMode>& modes = sensor->getSupportedVideoModes();
  const openni::VideoMode* chosen = nullptr;
  std::string supported;
  for (int i = 0; i < modes.getSize(); ++i) {
    const openni::VideoMode& candidate = modes[i];
    supported += (i == 0 ? "" : ", ") + modeText(candidate);
    if (chosen == nullptr && candidate.getResolutionX() == mode.width &&
        candidate.getResolutionY() == mode.height && candidate.getFps() == mode.fps &&
        candidate.getPixelFormat() == openni::PIXEL_FORMAT_DEPTH_1_MM) {
      chosen = &candidate;
    }
  }
  if (chosen == nullptr) {
    return failOpen(opening + "no depth mode " + modeText(mode.width, mode.height, mode.fps) +
                        " DEPTH_1_MM; supported: " + (supported.empty() ? "none" : supported),
                    error);
  }

  openni::VideoStream& depth = handles_->depth;
  status = depth.create(device, openni::SENSOR_DEPTH);
  if (status != openni::STATUS_OK) {
    return failOpen(opening + "no depth stream: " + describe(status), error);
  }
  status = depth.setVideoMode(*chosen);
  if (status != openni::STATUS_OK) {
    // The Dummy driver refuses every mode change, but is already in its only mode.
    const openni::VideoMode current = depth.getVideoMode();
    if (current.getResolutionX() != mode.width || current.getResolutionY() != mode.height ||
        current.getFps() != mode.fps ||
        current.getPixelFormat() != openni::PIXEL_FORMAT_DEPTH_1_MM) {
      return failOpen(opening + "setting depth mode " + modeText(*chosen) + " failed: " +
                          describe(status) + "; the stream is in " + modeText(current),
                      error);
    }
    warnings_.push_back("the device does not set depth modes (" + describe(status) +
                        "), but is already in " + modeText(current));
  }
  mode_ = mode;

  status = depth.setMirroringEnabled(false);
  if (status != openni::STATUS_OK) {
    warnings_.push_back("depth mirroring could not be switched off: " + describe(status) +
                        "; the device says mirroring is " +
                        (depth.getMirroringEnabled() ? "on" : "off or unknown"));
  }

  float horizontal = 0.0f;
  float vertical = 0.0f;
  const openni::Status horizontal_status =
      depth.getProperty<float>(openni::STREAM_PROPERTY_HORIZONTAL_FOV, &horizontal);
  const openni::Status vertical_status =
      depth.getProperty<float>(openni::STREAM_PROPERTY_VERTICAL_FOV, &vertical);
  const auto plausible = [](float fov) { return std::isfinite(fov) && fov > 0.0f && fov < kPi; };
  fov_from_device_ = horizontal_status == openni::STATUS_OK &&
                     vertical_status == openni::STATUS_OK && plausible(horizontal) &&
                     plausible(vertical);
  if (fov_from_device_) {
    horizontal_fov_rad_ = horizontal;
    vertical_fov_rad_ = vertical;
  } else {
    horizontal_fov_rad_ = kNominalHorizontalFovRad;
    vertical_fov_rad_ = kNominalVerticalFovRad;
    warnings_.push_back("the device reports no usable field of view (horizontal " +
                        statusName(horizontal_status) + " " + std::to_string(horizontal) +
                        " rad, vertical " + statusName(vertical_status) + " " +
                        std::to_string(vertical) +
                        " rad); using the Xtion's nominal 58 x 45 degrees");
  }

  status = depth.start();
  if (status != openni::STATUS_OK) {
    return failOpen(opening + "the depth stream did not start: " + describe(status), error);
  }
  stream_started_ = true;
  frame_seen_ = false;

  // A device OpenNI2 does not list after opening it could not be watched by listing.
  listed_at_open_ = stillListed();
  handles_->listener.uri = info_.uri;
  handles_->listener.disconnected = false;
  status = openni::OpenNI::addDeviceDisconnectedListener(&handles_->listener);
  handles_->listener_added = status == openni::STATUS_OK;
  if (!handles_->listener_added) {
    warnings_.push_back("no disconnection listener: " + describe(status));
  }
  return true;
}

bool OpenNi2Device::stillListed() const {
  openni::Array<openni::DeviceInfo> listed;
  openni::OpenNI::enumerateDevices(&listed);
  for (int i = 0; i < listed.getSize(); ++i) {
    if (info_.uri == listed[i].getUri()) return true;
  }
  return false;
}

void OpenNi2Device::close() {
  if (!open_) return;
  if (handles_->listener_added) {
    openni::OpenNI::removeDeviceDisconnectedListener(&handles_->listener);
    handles_->listener_added = false;
  }
  openni::VideoStream& depth = handles_->depth;
  if (depth.isValid()) {
    if (stream_started_ && info_.vendor == kDummyVendor) {
      // The Dummy driver's stream thread sets its running flag itself once started, and
      // stop() only clears the flag, without joining: destroying the stream before the thread
      // has started, or before it has seen the flag cleared, makes it run on freed memory
      // (valgrind shows it; it crashes). A frame proves the thread is running; one frame
      // period later it has left.
      if (!frame_seen_) {
        openni::VideoStream* streams[] = {&depth};
        int ready = -1;
        openni::OpenNI::waitForAnyStream(streams, 1, &ready, kDummyFirstFrameWaitMs);
      }
      depth.stop();
      std::this_thread::sleep_for(std::chrono::milliseconds(kDummyThreadExitWaitMs));
    } else if (stream_started_) {
      depth.stop();
    }
    depth.destroy();
  }
  handles_->device.close();
  open_ = false;
  stream_started_ = false;
  frame_seen_ = false;
}

OpenNi2Device::ReadResult OpenNi2Device::readDepth(int timeout_ms, DepthFrame* out,
                                                   std::string* error) {
  if (!open_) {
    fail(error, "readDepth: no OpenNI2 device is open");
    return ReadResult::kDisconnected;
  }
  const std::string device = "OpenNI2 device '" + info_.uri + "'";
  if (handles_->listener.disconnected) {
    fail(error, device + " was disconnected (OpenNI2 reported it)");
    return ReadResult::kDisconnected;
  }

  openni::VideoStream* streams[] = {&handles_->depth};
  int ready = -1;
  openni::Status status =
      openni::OpenNI::waitForAnyStream(streams, 1, &ready, std::max(timeout_ms, 0));
  if (status == openni::STATUS_TIME_OUT) {
    if (listed_at_open_ && !stillListed()) {
      fail(error, device + " is no longer listed by OpenNI2 (unplugged?)");
      return ReadResult::kDisconnected;
    }
    fail(error, "no depth frame from " + device + " within " +
                    std::to_string(std::max(timeout_ms, 0)) + " ms");
    return ReadResult::kTimeout;
  }
  if (status != openni::STATUS_OK) {
    fail(error, "waiting for a depth frame from " + device + " failed: " + describe(status));
    return ReadResult::kDisconnected;
  }

  openni::VideoFrameRef frame;
  status = handles_->depth.readFrame(&frame);
  if (status != openni::STATUS_OK) {
    fail(error, "reading a depth frame from " + device + " failed: " + describe(status));
    return ReadResult::kDisconnected;
  }
  frame_seen_ = true;
  // An invalid VideoFrameRef has no frame behind it: its getters would dereference null.
  if (!frame.isValid()) {
    fail(error, "dropped an empty depth frame from " + device);
    return ReadResult::kTimeout;
  }

  const int width = frame.getWidth();
  const int height = frame.getHeight();
  const int stride = frame.getStrideInBytes();
  const int row_bytes = width * static_cast<int>(sizeof(uint16_t));
  const openni::PixelFormat format = frame.getVideoMode().getPixelFormat();
  const bool usable = frame.getData() != nullptr && width > 0 && height > 0 &&
                      stride >= row_bytes && format == openni::PIXEL_FORMAT_DEPTH_1_MM &&
                      static_cast<long long>(frame.getDataSize()) >=
                          static_cast<long long>(stride) * (height - 1) + row_bytes;
  if (!usable) {
    fail(error, "dropped a malformed depth frame " + std::to_string(frame.getFrameIndex()) +
                    " from " + device + ": " + std::to_string(width) + "x" +
                    std::to_string(height) + ", stride " + std::to_string(stride) + ", " +
                    std::to_string(frame.getDataSize()) + " bytes, " + pixelFormatName(format));
    return ReadResult::kTimeout;
  }

  out->timestamp_us = frame.getTimestamp();
  out->frame_index = frame.getFrameIndex();
  out->width = width;
  out->height = height;
  out->depth_mm.resize(static_cast<std::size_t>(width) * height);
  const auto* rows = static_cast<const unsigned char*>(frame.getData());
  for (int y = 0; y < height; ++y) {
    std::memcpy(out->depth_mm.data() + static_cast<std::size_t>(y) * width,
                rows + static_cast<std::size_t>(y) * stride, row_bytes);
  }
  return ReadResult::kFrame;
}

}  // namespace skeleton_fusion::driver
