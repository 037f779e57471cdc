#pragma once
// Reader of the Cornell grasping dataset's per-sample files: pcdNNNNr.png
// (colour), pcdNNNNd.tiff (float32 depth, metres) and pcdNNNNcpos.txt (good
// grasp rectangles: 4 lines of "x y" per rectangle, x = column; rectangles
// with NaN rows are skipped; CRLF or LF). Thread-safe.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/result.h"
#include "core/generative/rectangle_metric.h"
#include "core/io/rgbd_image.h"

namespace graspd {

struct CornellSample {
  std::string id;     // "pcd0100"
  RgbdImages images;  // colour always set; intrinsics = CornellNominalIntrinsics()
  std::vector<GraspRectangle> positives;
};

// Cornell ships no calibration: a Kinect-like 640x480 pinhole (fx = fy = 525)
// so grasps can be lifted to the camera frame; the rectangle metric does not
// depend on it.
PinholeIntrinsics CornellNominalIntrinsics(std::uint32_t width_px, std::uint32_t height_px);

// Rectangles of a cpos/cneg file's text. INVALID_ARGUMENT naming `field` for
// a line that is not two numbers or a count of lines not divisible by 4.
Result<std::vector<GraspRectangle>> ParseCornellRectangles(const std::string& text,
                                                           const std::string& field);

// Sample ids (sorted) in `dir` with all three files. NOT_FOUND when none.
Result<std::vector<std::string>> ListCornellSamples(const std::string& dir);

// INVALID_ARGUMENT naming the file for a missing or undecodable file, a depth
// image that is not single-channel float32, or sizes that differ.
Result<CornellSample> LoadCornellSample(const std::string& dir, const std::string& id);

// The mean of all rectangles' vertices (the usual crop centre); (0,0) for none.
Eigen::Vector2d MeanOfVertices(const std::vector<GraspRectangle>& rects);

}  // namespace graspd
