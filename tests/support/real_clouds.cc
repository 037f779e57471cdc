#include "tests/support/real_clouds.h"

#include <gtest/gtest.h>

#include "core/io/cloud_file.h"
#include "tests/support/test_data.h"

namespace graspd::testing {

PointCloud LoadDataCloud(const std::string& relative) {
  const std::string path = DataPath(relative).string();
  Result<std::string> bytes = ReadFileToString(path);
  if (!bytes.ok()) {
    ADD_FAILURE() << bytes.error().ToString();
    return {};
  }
  Result<CloudFileFormat> format = CloudFormatFromPath(path);
  if (!format.ok()) {
    ADD_FAILURE() << format.error().ToString();
    return {};
  }
  Result<PointCloud> cloud = ReadCloudFile(*bytes, *format, path);
  if (!cloud.ok()) {
    ADD_FAILURE() << cloud.error().ToString();
    return {};
  }
  return std::move(cloud).value();
}

}  // namespace graspd::testing
