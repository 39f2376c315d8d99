#include "skeleton_fusion/driver/device_clock.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace skeleton_fusion::driver {

std::string DeviceClockMapperParams::validationError() const {
  std::ostringstream error;
  if (window_size < 1) {
    error << "window_size " << window_size << " must be at least 1";
  } else if (!(reset_threshold_s > 0.0) || !std::isfinite(reset_threshold_s)) {
    error << "reset_threshold_s " << reset_threshold_s << " s must be positive";
  } else if (!(offset_quantile >= 0.0 && offset_quantile <= 1.0)) {
    error << "offset_quantile " << offset_quantile << " must be within 0..1";
  }
  return error.str();
}

DeviceClockMapper::DeviceClockMapper(const Params& params) : params_(params) {
  const std::string error = params.validationError();
  if (!error.empty()) throw std::invalid_argument("DeviceClockMapper: " + error);
  window_.assign(params_.window_size, 0.0);
  scratch_.assign(params_.window_size, 0.0);
}

void DeviceClockMapper::clear() {
  count_ = 0;
  next_ = 0;
  has_last_device_ = false;
  offset_ = 0.0;
}

double DeviceClockMapper::toHost(uint64_t device_us, double host_receive_s) {
  const double device_s = static_cast<double>(device_us) * 1e-6;
  if (!std::isfinite(host_receive_s)) return device_s + offset_;
  const double raw_offset = host_receive_s - device_s;
  const bool went_back = has_last_device_ && device_us < last_device_us_;
  const bool jumped = count_ > 0 && std::abs(raw_offset - offset_) > params_.reset_threshold_s;
  if (went_back || jumped) {
    count_ = 0;
    next_ = 0;
    ++resets_;
  }
  has_last_device_ = true;
  last_device_us_ = device_us;
  window_[next_] = raw_offset;
  next_ = (next_ + 1) % params_.window_size;
  count_ = std::min(count_ + 1, params_.window_size);
  updateOffset();
  return device_s + offset_;
}

void DeviceClockMapper::updateOffset() {
  // The window's order statistic at offset_quantile, interpolated between neighbours.
  std::copy(window_.begin(), window_.begin() + count_, scratch_.begin());
  const auto begin = scratch_.begin();
  const auto end = scratch_.begin() + count_;
  const double position = params_.offset_quantile * (count_ - 1);
  const int below = static_cast<int>(std::floor(position));
  const double fraction = position - below;
  std::nth_element(begin, begin + below, end);
  const double lower = scratch_[below];
  if (fraction == 0.0 || below + 1 >= count_) {
    offset_ = lower;
    return;
  }
  const double upper = *std::min_element(begin + below + 1, end);  // all >= lower after nth
  offset_ = lower + fraction * (upper - lower);
}

}  // namespace skeleton_fusion::driver
