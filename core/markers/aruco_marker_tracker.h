#pragma once
// Square fiducial markers (ArUco) in grey images: detection with OpenCV's
// aruco module (default detector parameters), sub-pixel corners
// (cornerSubPix with a window of half a marker cell, scaled to each marker),
// then per marker a pose by solvePnP (IPPE_SQUARE) refined by
// Levenberg-Marquardt (solvePnPRefineLM), with the RMS reprojection error of
// the four corners under that pose; when that error exceeds 2 px, SQPnP (+ LM)
// is tried too and the better pose kept.
//
// Frames. Camera frame C: OpenCV's (x right, y down, z forward). Marker frame
// M: OpenCV's convention for estimatePoseSingleMarkers / SOLVEPNP_IPPE_SQUARE:
// origin at the marker's centre, x to the right and y up as the marker is
// printed (looking at its face), z out of the marker towards the viewer.
// Corners in M: (-s/2, s/2, 0), (s/2, s/2, 0), (s/2, -s/2, 0), (-s/2, -s/2, 0)
// for side s: top-left, top-right, bottom-right, bottom-left, the order
// OpenCV's detector reports them in. Translations are in the unit of
// MarkerSpec::side_m (metres).
//
// Thread safety: a tracker is immutable after Create; Detect may be called
// from several threads at once. Copies share the immutable state.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/markers/camera_model.h"
#include "core/markers/gray_image.h"

namespace graspd {

struct MarkerSpec {
  int id = 0;         // index in the dictionary
  double side_m = 0;  // printed side length of the black square, metres
};

struct MarkerObservation {
  int id = 0;
  // Pixel coordinates (x right, y down; OpenCV's convention, the top-left
  // pixel's centre at (0, 0)), sub-pixel refined, in the order top-left,
  // top-right, bottom-right, bottom-left of the printed marker.
  std::array<Eigen::Vector2d, 4> corners_px;
  Pose X_CM = Pose::Identity();        // marker M in camera C
  double reprojection_error_px = 0.0;  // RMS over the 4 corners after refinement
};

class ArucoMarkerTracker {
 public:
  // `dictionary`: a predefined name ("DICT_4X4_50" ... "DICT_7X7_1000",
  // "DICT_ARUCO_ORIGINAL", "DICT_APRILTAG_16h5" ... "DICT_APRILTAG_36h11"), or
  // the text of a custom dictionary in OpenCV's FileStorage format (nmarkers,
  // markersize, marker_<i> bit strings, optional maxCorrectionBits; as
  // OpenCV's tutorial_dict.yml). `markers`: the ids to track, each once.
  // INVALID_ARGUMENT naming "camera.<member>", "dictionary",
  // "markers[i].id" (negative, outside the dictionary or repeated) or
  // "markers[i].side_m" (not positive and finite); also for an empty list.
  static Result<ArucoMarkerTracker> Create(const CameraModel& camera, const std::string& dictionary,
                                           std::vector<MarkerSpec> markers);

  // Markers of the configured ids found in `image`, sorted by id; ids not
  // configured are skipped and, when `unknown_ids` is given, appended to it
  // (each detection once). A configured marker that is not visible is simply
  // absent. The image size must equal the camera model's. INVALID_ARGUMENT
  // naming "image" (zero size, pixel count != width*height) or
  // "image.width_px" / "image.height_px" (size differs from the camera's).
  Result<std::vector<MarkerObservation>> Detect(const GrayImage& image,
                                                std::vector<int>* unknown_ids = nullptr) const;

  const CameraModel& camera() const;
  const std::vector<MarkerSpec>& markers() const;

 private:
  struct State;
  explicit ArucoMarkerTracker(std::shared_ptr<const State> state);
  std::shared_ptr<const State> state_;
};

}  // namespace graspd
