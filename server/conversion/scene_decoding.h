#pragma once
// The scene of a PlanGraspsRequest as a core PointCloud: packed fields
// (UnpackCloud), PCD/PLY bytes (ReadCloudFile; format sniffed when
// unspecified), depth (+ colour) images (RgbdToCloud), or a scene `client`
// uploaded, by name (shared, not copied). Files and images decode under
// `limits` (RESOURCE_EXHAUSTED naming the limit). INVALID_ARGUMENT naming the
// field ("cloud.data", "cloud_file.data: header line 3: ...",
// "rgbd.depth.encoding"), NOT_FOUND for a scene_name `client` has not
// uploaded. Thread-safe; reads `request` only.

#include <memory>
#include <string>
#include <string_view>

#include "core/cloud/point_cloud.h"
#include "core/common/result.h"
#include "core/io/cloud_file.h"
#include "core/io/rgbd_image.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "proto/convert/rgbd_conversion.h"
#include "server/scenes/scene_store.h"

namespace graspd::server {

Result<std::shared_ptr<const PointCloud>> DecodeScene(const v1::PlanGraspsRequest& request,
                                                      const SceneStore& store,
                                                      const std::string& client,
                                                      const DecodeLimits& limits = DecodeLimits());

// A packed cloud (UnpackCloud); errors name `field` ("cloud", "view.cloud").
Result<PointCloud> DecodePackedCloud(const v1::PackedPointCloud& cloud, const std::string& field);

// PCD unless the bytes start like a PLY file; an explicit format wins.
Result<CloudFileFormat> ResolveCloudFileFormat(v1::CloudFileFormat format, std::string_view bytes,
                                               const std::string& field);

}  // namespace graspd::server
