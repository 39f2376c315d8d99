// Maps a sensor's device timestamps (microseconds, as OpenNI2's VideoFrameRef::getTimestamp())
// to host time (double seconds), so that a frame is stamped when it was captured rather than
// when the driver happened to receive it. ROS-free: the caller passes the host receive time.
//
// Each frame gives a raw offset, host receive time minus device time. The receive time is
// always later than the capture, by the transfer and scheduling delay, so the raw offset is
// the true offset plus a positive delay. The mapper keeps the last window_size raw offsets and
// maps device time + an order statistic of them: the median by default (as openni2_camera),
// which ignores occasional long delays but keeps the median delay in the stamps (a constant
// bias of a few milliseconds, and a jitter of about the delay spread over sqrt(window_size)).
// offset_quantile = 0 takes the window's smallest offset instead, the least delayed frame,
// which tracks the capture time more closely when delays are only ever late. Nothing else is
// subtracted.
//
// A device clock jump (device time going backwards, e.g. the device reopened, or a raw offset
// farther than reset_threshold_s from the current offset) empties the window, is counted in
// resets(), and the offset is learnt again from that frame on. A host stall longer than
// reset_threshold_s looks the same, and costs two resets (into the stall and out of it).
//
// Not thread-safe; no allocation after construction.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace skeleton_fusion::driver {

struct DeviceClockMapperParams {
  int window_size = 31;            // frames whose raw offsets the statistic is taken over
  double reset_threshold_s = 0.5;  // s; a raw offset farther than this from the current one
                                   // is a device clock jump
  double offset_quantile = 0.5;    // 0..1 within the window: 0.5 the median (of an even count,
                                   // the mean of the two middle ones), 0 the smallest offset

  // Empty when usable, else the first bad key with its value.
  std::string validationError() const;
};

class DeviceClockMapper {
 public:
  using Params = DeviceClockMapperParams;

  // Throws std::invalid_argument naming the bad value.
  explicit DeviceClockMapper(const Params& params = Params());

  // The host time (s) at which the frame with this device stamp (us) was captured, given when
  // it was received (s, host clock). A non-finite receive time is not recorded: the frame is
  // mapped with the current offset.
  double toHost(uint64_t device_us, double host_receive_s);

  // s, host minus device time, as applied by the last toHost(); 0 before the first frame.
  double currentOffset() const { return offset_; }
  // Device clock jumps seen (the window emptied).
  int resets() const { return resets_; }
  // Offsets in the window, up to window_size.
  int windowFill() const { return count_; }
  // Forgets the window (not counted as a reset), e.g. when the device is reopened on purpose.
  void clear();

  const Params& params() const { return params_; }

 private:
  void updateOffset();

  Params params_;
  std::vector<double> window_;   // ring buffer of raw offsets (s)
  std::vector<double> scratch_;  // for the order statistic
  int count_ = 0;
  int next_ = 0;                 // ring buffer slot the next offset goes to
  bool has_last_device_ = false;
  uint64_t last_device_us_ = 0;
  double offset_ = 0.0;
  int resets_ = 0;
};

}  // namespace skeleton_fusion::driver
