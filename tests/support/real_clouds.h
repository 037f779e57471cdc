#pragma once
// Loads a cloud of the shared real data with graspd's own reader.

#include <string>

#include "core/cloud/point_cloud.h"

namespace graspd::testing {

// DataPath(relative) read with graspd::ReadCloudFile; a read error fails the
// calling test through ADD_FAILURE and returns an empty cloud. Callers check
// presence first with GRASPD_REQUIRE_DATA.
PointCloud LoadDataCloud(const std::string& relative);

}  // namespace graspd::testing
