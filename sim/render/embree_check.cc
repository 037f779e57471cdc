#include "sim/render/embree_check.h"

#include <string>

#include "core/common/check.h"

namespace graspd::sim::internal {
namespace {

const char* EmbreeErrorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN:
      return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION:
      return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED:
      return "RTC_ERROR_CANCELLED";
  }
  return "unknown RTCError";
}

void AbortOnEmbreeError(void* /*user*/, RTCError code, const char* message) {
  const std::string what =
      std::string("Embree: ") + EmbreeErrorName(code) + ": " + (message ? message : "");
  GRASPD_CHECK_MSG(code == RTC_ERROR_NONE, what.c_str());
}

}  // namespace

RTCDevice NewCheckedEmbreeDevice() {
  RTCDevice device = rtcNewDevice(nullptr);
  GRASPD_CHECK_MSG(device != nullptr, EmbreeErrorName(rtcGetDeviceError(nullptr)));
  rtcSetDeviceErrorFunction(device, AbortOnEmbreeError, nullptr);
  return device;
}

void CheckEmbree(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE) {
    const std::string message = std::string(what) + ": " + EmbreeErrorName(code);
    GRASPD_CHECK_MSG(code == RTC_ERROR_NONE, message.c_str());
  }
}

}  // namespace graspd::sim::internal
