#pragma once
// A virtual depth camera (docs/architecture.md, Pipeline D): renders a point cloud, seen from
// X_WC with pinhole intrinsics, into a depth image (metres along the optical
// axis, OpenCV axes), optionally over a ground plane as background, then
// fills the holes between the sparse points. Thread-safe (pure).
//
// Rendering: each point in front of the camera (z > 1 mm) lands in the pixel
// (round(fx x / z + cx), round(fy y / z + cy)) — pixel centres at integer
// coordinates — and, with splat_radius_px > 0, in the pixels of the square of
// that half-side around it; each pixel keeps the nearest depth (z-buffer).
// The object's silhouette is the morphological closing (square of
// 2 * close_radius_px + 1) of the covered pixels: uncovered pixels inside it
// are holes (depth 0, hole_mask 1); every other uncovered pixel gets the
// background plane's depth along its ray when the ray meets the plane in
// front of the camera, else 0.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"
#include "core/io/rgbd_image.h"

namespace graspd {

struct VirtualDepthOptions {
  int splat_radius_px = 0;
  int close_radius_px = 0;            // 0 = no holes (only the covered pixels are object)
  std::optional<Plane> background_W;  // rendered where the object does not cover
};

struct RenderedDepth {
  DepthImage depth;                    // metres; 0 = nothing (or a hole)
  std::vector<std::uint8_t> covered;   // 1 where a point (or its splat) landed
  std::vector<std::uint8_t> holes;     // 1 inside the silhouette but uncovered
  std::optional<ImageBox> object_box;  // bounding box of the covered pixels
  std::size_t points_in_view = 0;
  std::size_t hole_pixels = 0;
};

// Precondition: intrinsics with positive size and focal lengths.
RenderedDepth RenderVirtualDepth(const std::vector<Eigen::Vector3f>& points_W, const Pose& X_WC,
                                 const PinholeIntrinsics& intrinsics,
                                 const VirtualDepthOptions& options);

// Fills the hole pixels from the object's pixels only, layer by layer inwards
// (each hole pixel the mean of its already-known 8-neighbours: covered or
// filled in an earlier layer); other pixels are unchanged. Not cv::inpaint:
// it reads the table's pixels as known, so the holes along the silhouette
// took table depth, and on float depth it overshot far beyond the known
// range at the silhouette's gradients. O(hole pixels).
void InpaintHoles(RenderedDepth* rendered);

}  // namespace graspd
