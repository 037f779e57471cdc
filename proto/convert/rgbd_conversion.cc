#include "proto/convert/rgbd_conversion.h"

#include <cmath>
#include <optional>

namespace graspd {

Result<ImageView> ToImageView(const v1::Image& in, const std::string& field) {
  ImageView view;
  view.width_px = in.width_px();
  view.height_px = in.height_px();
  view.data = in.data();
  if (in.depth_scale_m() != 0) view.depth_scale_m = in.depth_scale_m();
  switch (in.encoding()) {
    case v1::IMAGE_ENCODING_RGB8:
      view.encoding = ImageEncoding::kRgb8;
      break;
    case v1::IMAGE_ENCODING_DEPTH_U16:
      view.encoding = ImageEncoding::kDepthU16;
      break;
    case v1::IMAGE_ENCODING_DEPTH_F32:
      view.encoding = ImageEncoding::kDepthF32;
      break;
    case v1::IMAGE_ENCODING_PNG:
      view.encoding = ImageEncoding::kPng;
      break;
    case v1::IMAGE_ENCODING_JPEG:
      view.encoding = ImageEncoding::kJpeg;
      break;
    default:
      return InvalidArgument(
          field + ".encoding",
          in.encoding() == 0 ? "required" : "unknown value " + std::to_string(in.encoding()));
  }
  if (!(view.depth_scale_m > 0) || !std::isfinite(view.depth_scale_m)) {
    return InvalidArgument(field + ".depth_scale_m", "must be positive and finite");
  }
  return view;
}

PinholeIntrinsics ToIntrinsics(const v1::CameraIntrinsics& k) {
  return PinholeIntrinsics{k.width_px(), k.height_px(), k.fx_px(), k.fy_px(), k.cx_px(), k.cy_px()};
}

Result<RgbdImages> DecodeRgbdFrame(const v1::RgbdFrame& in, const std::string& field,
                                   const DecodeLimits& limits) {
  if (!in.has_depth() || in.depth().data().empty()) {
    return InvalidArgument(field + ".depth.data", "empty");
  }
  Result<ImageView> depth = ToImageView(in.depth(), field + ".depth");
  if (!depth.ok()) return depth.error();
  std::optional<ImageView> color;
  if (in.has_color() && !in.color().data().empty()) {
    Result<ImageView> c = ToImageView(in.color(), field + ".color");
    if (!c.ok()) return c.error();
    color = *c;
  }
  const v1::CameraIntrinsics& k = in.intrinsics();
  const PinholeIntrinsics intrinsics = ToIntrinsics(k);
  return DecodeRgbd(*depth, color ? &*color : nullptr, intrinsics, field, limits);
}

}  // namespace graspd
