#include "server/conversion/scene_decoding.h"

#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "core/io/packed_cloud.h"
#include "core/io/rgbd_image.h"
#include "proto/convert/rgbd_conversion.h"

namespace graspd::server {
namespace {

using CloudPtr = std::shared_ptr<const PointCloud>;

Result<PackedFieldType> ToFieldType(int type, const std::string& field) {
  switch (type) {
    case v1::POINT_FIELD_TYPE_INT8:
      return PackedFieldType::kInt8;
    case v1::POINT_FIELD_TYPE_UINT8:
      return PackedFieldType::kUint8;
    case v1::POINT_FIELD_TYPE_INT16:
      return PackedFieldType::kInt16;
    case v1::POINT_FIELD_TYPE_UINT16:
      return PackedFieldType::kUint16;
    case v1::POINT_FIELD_TYPE_INT32:
      return PackedFieldType::kInt32;
    case v1::POINT_FIELD_TYPE_UINT32:
      return PackedFieldType::kUint32;
    case v1::POINT_FIELD_TYPE_FLOAT32:
      return PackedFieldType::kFloat32;
    case v1::POINT_FIELD_TYPE_FLOAT64:
      return PackedFieldType::kFloat64;
    default:
      return InvalidArgument(field,
                             type == 0 ? "required" : "unknown value " + std::to_string(type));
  }
}

Result<CloudPtr> Share(Result<PointCloud> cloud) {
  if (!cloud.ok()) return cloud.error();
  return CloudPtr(std::make_shared<const PointCloud>(std::move(cloud).value()));
}

Result<CloudPtr> DecodeFile(const v1::CloudFile& in, const DecodeLimits& limits) {
  if (in.data().empty()) return InvalidArgument("cloud_file.data", "empty");
  Result<CloudFileFormat> format =
      ResolveCloudFileFormat(in.format(), in.data(), "cloud_file.format");
  if (!format.ok()) return format.error();
  Result<PointCloud> cloud = ReadCloudFile(in.data(), *format, "cloud_file.data", limits);
  if (!cloud.ok()) return cloud.error();
  if (!in.frame_id().empty()) cloud->frame_id = in.frame_id();
  if (cloud->empty()) return InvalidArgument("cloud_file.data", "the file holds no points");
  return Share(std::move(cloud));
}

Result<CloudPtr> DecodeRgbdCloud(const v1::RgbdFrame& in, const DecodeLimits& limits) {
  Result<RgbdImages> images = DecodeRgbdFrame(in, "rgbd", limits);
  if (!images.ok()) return images.error();
  PointCloud cloud = BackProjectRgbd(*images);
  cloud.frame_id = in.depth().frame_id();
  return Share(std::move(cloud));
}

}  // namespace

Result<CloudFileFormat> ResolveCloudFileFormat(v1::CloudFileFormat format, std::string_view bytes,
                                               const std::string& field) {
  switch (static_cast<int>(format)) {
    case v1::CLOUD_FILE_FORMAT_PCD:
      return CloudFileFormat::kPcd;
    case v1::CLOUD_FILE_FORMAT_PLY:
      return CloudFileFormat::kPly;
    case v1::CLOUD_FILE_FORMAT_UNSPECIFIED:
      return bytes.starts_with("ply") ? CloudFileFormat::kPly : CloudFileFormat::kPcd;
    default:
      return InvalidArgument(field, "unknown value " + std::to_string(static_cast<int>(format)));
  }
}

Result<CloudPtr> DecodeScene(const v1::PlanGraspsRequest& request, const SceneStore& store,
                             const std::string& client, const DecodeLimits& limits) {
  switch (request.scene_case()) {
    case v1::PlanGraspsRequest::kCloud:
      return Share(DecodePackedCloud(request.cloud(), "cloud"));
    case v1::PlanGraspsRequest::kCloudFile:
      return DecodeFile(request.cloud_file(), limits);
    case v1::PlanGraspsRequest::kRgbd:
      return DecodeRgbdCloud(request.rgbd(), limits);
    case v1::PlanGraspsRequest::kSceneName: {
      if (request.scene_name().empty()) return InvalidArgument("scene_name", "empty");
      return store.Find(client, request.scene_name());
    }
    case v1::PlanGraspsRequest::SCENE_NOT_SET:
      break;
  }
  return InvalidArgument("scene", "one of cloud, cloud_file, rgbd, scene_name is required");
}

Result<PointCloud> DecodePackedCloud(const v1::PackedPointCloud& in, const std::string& field) {
  if (static_cast<std::uint64_t>(in.width()) * in.height() == 0 || in.data().empty()) {
    return InvalidArgument(field, "empty cloud (width " + std::to_string(in.width()) +
                                      " x height " + std::to_string(in.height()) + ", " +
                                      std::to_string(in.data().size()) + " data bytes)");
  }
  PackedCloudView view;
  view.width = in.width();
  view.height = in.height();
  view.point_step_bytes = in.point_step_bytes();
  view.row_step_bytes = in.row_step_bytes();
  view.data = in.data();
  view.frame_id = in.frame_id();
  for (int i = 0; i < in.fields_size(); ++i) {
    const v1::PointField& f = in.fields(i);
    Result<PackedFieldType> type =
        ToFieldType(f.type(), field + ".fields[" + std::to_string(i) + "].type");
    if (!type.ok()) return type.error();
    view.fields.push_back(PackedField{f.name(), f.offset_bytes(), *type, f.count()});
  }
  return UnpackCloud(view, field);
}

}  // namespace graspd::server
