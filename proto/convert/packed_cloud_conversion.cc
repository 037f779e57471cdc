#include "proto/convert/packed_cloud_conversion.h"

namespace graspd {
namespace {

v1::PointFieldType ToProtoFieldType(PackedFieldType type) {
  switch (type) {
    case PackedFieldType::kInt8:
      return v1::POINT_FIELD_TYPE_INT8;
    case PackedFieldType::kUint8:
      return v1::POINT_FIELD_TYPE_UINT8;
    case PackedFieldType::kInt16:
      return v1::POINT_FIELD_TYPE_INT16;
    case PackedFieldType::kUint16:
      return v1::POINT_FIELD_TYPE_UINT16;
    case PackedFieldType::kInt32:
      return v1::POINT_FIELD_TYPE_INT32;
    case PackedFieldType::kUint32:
      return v1::POINT_FIELD_TYPE_UINT32;
    case PackedFieldType::kFloat32:
      return v1::POINT_FIELD_TYPE_FLOAT32;
    case PackedFieldType::kFloat64:
      return v1::POINT_FIELD_TYPE_FLOAT64;
  }
  return v1::POINT_FIELD_TYPE_UNSPECIFIED;
}

}  // namespace

void ToProto(const PackedCloud& packed, v1::PackedPointCloud& out) {
  out.Clear();
  out.set_frame_id(packed.frame_id);
  out.set_width(packed.width);
  out.set_height(packed.height);
  for (const PackedField& f : packed.fields) {
    v1::PointField* pf = out.add_fields();
    pf->set_name(f.name);
    pf->set_offset_bytes(f.offset_bytes);
    pf->set_type(ToProtoFieldType(f.type));
    pf->set_count(f.count);
  }
  out.set_point_step_bytes(packed.point_step_bytes);
  out.set_row_step_bytes(packed.row_step_bytes);
  out.set_data(packed.data);
}

}  // namespace graspd
