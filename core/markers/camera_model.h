#pragma once
// A calibrated pinhole camera with lens distortion, as OpenCV calibrates it.
// Camera frame C: OpenCV's (origin at the optical centre, x right, y down,
// z forward along the optical axis). Thread-safe (plain values).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"

namespace graspd {

struct CameraModel {
  std::uint32_t width_px = 0, height_px = 0;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  // OpenCV order (k1, k2, p1, p2[, k3[, k4, k5, k6[, s1, s2, s3, s4[, tx, ty]]]]):
  // 0, 4, 5, 8, 12 or 14 coefficients; empty means no distortion.
  std::vector<double> distortion;
};

// INVALID_ARGUMENT naming "<field>.width_px", "<field>.fx_px", "<field>.cx_px",
// "<field>.distortion" ... for a zero size, a focal length that is not
// positive and finite, a principal point that is not finite, a distortion
// count OpenCV does not accept or a non-finite coefficient.
MaybeError ValidateCameraModel(const CameraModel& camera, const std::string& field = "camera");

// Parses an OpenCV FileStorage YAML/XML/JSON text (e.g. OpenCV's
// tutorial_camera_params.yml) holding camera_matrix (3x3), distortion_coefficients
// (1xN or Nx1) and image_width / image_height. The size keys are optional
// (width/height stay 0 and the caller must set them, since ArucoMarkerTracker
// needs them); camera_matrix is required. INVALID_ARGUMENT naming
// "camera_yaml" (text does not parse), "camera_yaml.<key>" (a key missing,
// of the wrong shape or not a positive whole size) or "camera_yaml.<member>"
// (the values fail ValidateCameraModel, e.g. "camera_yaml.fx_px").
Result<CameraModel> ReadOpenCvCameraYaml(std::string_view yaml_text);

}  // namespace graspd
