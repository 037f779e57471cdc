#pragma once
// graspd.v1 images and RGB-D frames → core views and decoded images, for the
// server (validation of requests) and graspctl (local decoding for --png).
// Thread-safe (pure functions); views point into the message, which must
// outlive them.

#include <string>

#include "core/common/result.h"
#include "core/io/rgbd_image.h"
#include "graspd/v1/sensor.pb.h"

namespace graspd {

// INVALID_ARGUMENT naming `field`.encoding / .depth_scale_m for an unset or
// unknown encoding or a non-positive scale (0 means the default 1 mm).
Result<ImageView> ToImageView(const v1::Image& image, const std::string& field);
PinholeIntrinsics ToIntrinsics(const v1::CameraIntrinsics& intrinsics);

// The frame decoded (not back-projected). INVALID_ARGUMENT naming
// `field`.depth.data / .color / .intrinsics... as DecodeRgbd; `limits` as there.
Result<RgbdImages> DecodeRgbdFrame(const v1::RgbdFrame& frame, const std::string& field,
                                   const DecodeLimits& limits = DecodeLimits());

}  // namespace graspd
