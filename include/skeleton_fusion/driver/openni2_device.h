// One OpenNI2 depth camera (an Xtion, through Debian's OpenNI2 2.2), giving ROS-free depth
// frames: uint16 millimetres, row-major without padding, stamped with the device clock.
// OpenNI.h stays out of this header; nativeDevice() hands the openni::Device to NiTE2.
//
// Device ids are those openni2_camera takes (resolveDeviceId): empty or "#1" the first device
// OpenNI2 lists, "#n" the n-th, "<bus>@<address>" the device at that USB bus and address (as
// lsusb prints them; address 0 = the first on that bus), a path ending in ".oni" (a recording,
// which must exist), a URI as OpenNI2 lists it (or "Dummy", OpenNI2's fake 320x240 device,
// which is listed only once it has been opened), or a serial number. Serials can only be read
// from an open device, so matching one opens every listed device briefly (about a second per
// Xtion; a device held by another process cannot be opened and is skipped with a note).
//
// The depth stream is started in the asked width x height @ fps with PIXEL_FORMAT_DEPTH_1_MM,
// unmirrored (NiTE's skeleton conversion assumes it). readDepth() waits at most its timeout,
// so that a reading thread can be stopped promptly. OpenNI2 does not report a lost device
// through its waits (they only time out), so a device counts as disconnected when OpenNI2
// calls its disconnection listener for our URI, or, on a timeout, when OpenNI2 no longer lists
// the URI it listed at open.
//
// Field of view: the depth stream's, in radians. Devices that do not report it (Dummy, .oni
// recordings) get the Xtion's nominal 58 x 45 degrees, with fieldOfViewFromDevice() false and
// a warning.
//
// OpenNI2 is initialised once per process, on first use, and never shut down: shutting it down
// would close every device and stream of the process, NiTE's included. OpenNI2 counts its own
// initialisations, so NiTE initialising it as well is harmless, but not concurrently with the
// first use here (OpenNI2's counter is not atomic). While it loads its drivers, OpenNI2 changes
// the process's working directory for a moment: start it before threads that open relative
// paths.
//
// Thread-safety: listDevices() and resolveDeviceId() may be called from any thread. Distinct
// instances may be used from distinct threads. One instance is used from one thread at a time:
// close() (and open(), which closes first) must not overlap readDepth(); stop the reading
// thread first. open() blocks for as long as OpenNI2 takes to open the device (about a second
// for an Xtion, more when matching a serial): call it from a thread or timer, not onInit().
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace skeleton_fusion::driver {

class OpenNi2Device {
 public:
  struct DeviceInfo {
    std::string uri;     // OpenNI2's, e.g. "1d27/0601@1/5" (vendor/product@bus/address)
    std::string name;    // e.g. "PS1080"
    std::string vendor;  // e.g. "PrimeSense"
    uint16_t usb_vendor_id = 0;
    uint16_t usb_product_id = 0;
    std::string serial;  // empty unless read (listDevicesWithSerials(), or after open())
  };

  struct DepthMode {
    int width = 320;
    int height = 240;
    int fps = 30;
  };

  struct DepthFrame {
    uint64_t timestamp_us = 0;  // device clock (see DeviceClockMapper)
    int frame_index = 0;
    int width = 0;
    int height = 0;
    std::vector<uint16_t> depth_mm;  // row-major width * height, 0 = no reading
  };

  enum class ReadResult {
    kFrame,         // `out` holds a new frame
    kTimeout,       // no usable frame within the timeout (`error` says whether one was dropped)
    kDisconnected,  // the device is gone, or none is open: close() and open() again
  };

  // Devices OpenNI2 lists now, without opening any (serials empty). Empty, with `error`, when
  // OpenNI2 cannot be initialised.
  static std::vector<DeviceInfo> listDevices(std::string* error = nullptr);
  // listDevices() with each device opened briefly to read its serial; `notes` (may be null)
  // gets one line per device whose serial could not be read.
  static std::vector<DeviceInfo> listDevicesWithSerials(std::vector<std::string>* notes);

  // The URI to open for `device_id` (forms in the header comment) among `devices`, opening
  // nothing: serials are matched against the serials in `devices`, when filled in. An .oni path
  // is checked to exist and returned absolute. Empty, with `error` naming device_id and every
  // device seen (or saying that none was), when nothing matches.
  static std::string resolveDeviceId(const std::string& device_id,
                                     const std::vector<DeviceInfo>& devices, std::string* error);

  OpenNi2Device();
  ~OpenNi2Device();  // close()
  OpenNi2Device(const OpenNi2Device&) = delete;
  OpenNi2Device& operator=(const OpenNi2Device&) = delete;

  // Closes any open device, then opens `device_id` and starts its depth stream in `mode`. When
  // device_id matches no form but a serial, the devices are opened to read their serials.
  // False, with `error` naming device_id and the cause (the supported modes, when `mode` is not
  // one of them), and nothing left open. warnings() then lists the non-fatal notes.
  bool open(const std::string& device_id, const DepthMode& mode, std::string* error);
  // Stops the stream and closes the device; nothing when none is open. A Dummy device takes
  // about 0.1 s (its driver's frame thread must have left first, see the .cpp).
  void close();
  bool isOpen() const;

  // Waits up to timeout_ms (a negative one counts as 0) for the next depth frame and copies it
  // into `out`. Anything but kFrame fills `error`; `out` is then left as it was.
  ReadResult readDepth(int timeout_ms, DepthFrame* out, std::string* error);

  // Of the device last opened (kept after close() and after an open() that failed late).
  const DeviceInfo& info() const { return info_; }
  // Empty when the device reports none (Dummy, .oni recordings).
  std::string serial() const { return info_.serial; }
  const DepthMode& depthMode() const { return mode_; }
  // The open device's openni::Device* (for niteInitializeUserTrackerByDevice), or nullptr.
  void* nativeDevice();
  // Radians, of the depth stream (see the header comment).
  double horizontalFieldOfView() const { return horizontal_fov_rad_; }
  double verticalFieldOfView() const { return vertical_fov_rad_; }
  bool fieldOfViewFromDevice() const { return fov_from_device_; }

  // Non-fatal notes of the last open() (mirroring not settable, no serial, nominal field of
  // view, devices skipped in serial matching), for the log.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct OpenNiHandles;  // openni::Device, VideoStream and the disconnection listener

  bool failOpen(const std::string& message, std::string* error);
  bool stillListed() const;

  std::unique_ptr<OpenNiHandles> handles_;
  bool open_ = false;
  bool stream_started_ = false;
  bool frame_seen_ = false;          // since the stream started (see close())
  bool listed_at_open_ = false;      // OpenNI2 listed our URI right after opening it
  DeviceInfo info_;
  DepthMode mode_;
  double horizontal_fov_rad_ = 0.0;
  double vertical_fov_rad_ = 0.0;
  bool fov_from_device_ = false;
  std::vector<std::string> warnings_;
};

}  // namespace skeleton_fusion::driver
