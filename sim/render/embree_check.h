#pragma once
// Always-on checks of Embree calls (private to sim/render; include only from .cc files).
// Embree reports errors through a per-device callback; InstallEmbreeErrorHandler makes every
// error a GRASPD_CHECK failure, since graspd only ever passes Embree well-formed data.

#include <embree3/rtcore.h>

namespace graspd::sim::internal {

// Creates a device whose every error aborts with Embree's message.
RTCDevice NewCheckedEmbreeDevice();

// Aborts if `device` holds a pending error (belt and braces after calls that return handles).
void CheckEmbree(RTCDevice device, const char* what);

}  // namespace graspd::sim::internal
