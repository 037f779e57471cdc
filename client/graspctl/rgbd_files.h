#pragma once
// Reads an RGB-D frame from files into a graspd.v1.RgbdFrame. Depth: a 16-bit
// PNG is sent as it is (metres = value x depth_scale_m); other formats OpenCV
// reads (16-bit PGM, float32 TIFF in metres) are decoded here and sent raw.
// Colour: PNG/JPEG sent as they are, others decoded and sent as raw RGB8.
// Intrinsics: JSON {"fx","fy","cx","cy","width","height"}, or Open3D's
// camera layout {"width","height","intrinsic_matrix":[9, column-major]}.

#include <string>

#include "core/common/result.h"
#include "core/io/rgbd_image.h"
#include "graspd/v1/sensor.pb.h"

namespace graspd::graspctl {

// INVALID_ARGUMENT naming the file for an unreadable or malformed one.
Result<PinholeIntrinsics> ReadIntrinsicsJson(const std::string& path);

// `color_path` may be empty. INVALID_ARGUMENT naming the file that cannot be
// read or decoded.
Result<graspd::v1::RgbdFrame> LoadRgbdFrame(const std::string& depth_path,
                                            const std::string& color_path,
                                            const std::string& intrinsics_path,
                                            double depth_scale_m);

}  // namespace graspd::graspctl
