#pragma once
// Phone captures on disk, as graspctl uploads them and tests load them:
//  - nerfstudio / instant-ngp `transforms.json` folders (camera-to-world 4x4
//    per frame in OpenGL axes, shared or per-frame intrinsics fl_x, fl_y, cx,
//    cy, w, h and OpenCV distortion k1, k2, p1, p2[, k3]); frames whose image
//    is listed but missing are skipped and reported;
//  - the ARKit-style export defined in docs/arkit_capture.md (per frame: image
//    file, camera-to-world in ARKit's OpenGL-like axes, intrinsics, optional
//    depth file, raw feature points with identifiers in world coordinates);
//  - a plain PLY cloud (handled by core/io; not here).
// Paths in the files are relative to the file's folder. Thread-safe.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/capture/sfm/capture_types.h"
#include "core/common/result.h"

namespace graspd {

enum class CapturePoseConvention { kOpenCv, kOpenGl };

struct CaptureFrameFile {
  std::string name;                           // file name, for diagnostics
  std::string image_path;                     // absolute or relative to the cwd
  std::array<double, 16> camera_to_world{};   // row-major 4x4, as written (convention, units)
  std::string depth_path;                     // empty when none
  double depth_scale_m = 0.001;               // for 16-bit depth PNGs
  std::vector<CaptureFeaturePoint> features;  // capture units
};

struct CaptureFileSet {
  CaptureCameraModel camera;
  CapturePoseConvention convention = CapturePoseConvention::kOpenGl;
  std::vector<CaptureFrameFile> frames;  // present on disk, in file order
  std::vector<std::string> skipped;      // "images/0005.jpg: listed but missing"
  // When the file states its units (ARKit: metres, so 1); transforms.json
  // poses are in arbitrary units and leave this empty.
  std::optional<double> meters_per_unit;
};

// INVALID_ARGUMENT naming the JSON key ("frames[3].transform_matrix", "fl_x")
// for missing or malformed entries; NOT_FOUND for a missing file.
Result<CaptureFileSet> ReadTransformsJson(const std::string& path);
Result<CaptureFileSet> ReadArkitCapture(const std::string& path);
// Either, by content: a folder holding transforms.json, a transforms.json, or
// an ARKit-style capture.json.
Result<CaptureFileSet> ReadCaptureFiles(const std::string& path);

// camera_to_world (row-major, given convention, capture units) → X_WC with
// OpenCV camera axes in metres. INVALID_ARGUMENT naming `field` when the
// rotation is not orthonormal with determinant +1 (tolerance 1e-3), the last
// row is not 0 0 0 1, or a value is not finite.
Result<Pose> CameraToWorldToPose(const std::array<double, 16>& camera_to_world,
                                 CapturePoseConvention convention, double meters_per_unit,
                                 const std::string& field);

// Decodes the images (and depth) of up to max_frames frames (0 = all) into
// core frames. INVALID_ARGUMENT naming "frames[i].image" for an image that
// does not decode or has the wrong size.
Result<std::vector<CaptureFrame>> LoadCaptureFrames(const CaptureFileSet& files,
                                                    double meters_per_unit,
                                                    std::size_t max_frames = 0);

}  // namespace graspd
