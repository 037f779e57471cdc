// ArucoMarkerTracker: cv::aruco::detectMarkers, then per configured marker
// solvePnP (IPPE_SQUARE) + solvePnPRefineLM and the reprojection error.
#include "core/markers/aruco_marker_tracker.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/markers/aruco_dictionary.h"

namespace graspd {

struct ArucoMarkerTracker::State {
  CameraModel camera;
  std::vector<MarkerSpec> markers;
  std::unordered_map<int, double> side_by_id;
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  cv::Ptr<cv::aruco::DetectorParameters> parameters;
  cv::Mat camera_matrix;  // 3x3 CV_64F
  cv::Mat distortion;     // 1xN CV_64F, empty for none
};

namespace {

// The marker's corners in M, in the detector's order (IPPE_SQUARE requires it).
std::vector<cv::Point3d> MarkerCorners_M(double side) {
  const double h = side / 2;
  return {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
}

Pose ToPose(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Pose X;
  X.setIdentity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) X.linear()(i, j) = r.at<double>(i, j);
    X.translation()(i) = tvec.at<double>(i);
  }
  return X;
}

// Sub-pixel corners with a search window of about half a marker cell. The
// detector's own CORNER_REFINE_SUBPIX uses a fixed window (5 px half-size),
// which on markers under ~40 px reaches past the black border into the bits
// and the surroundings and biases the corners (on OpenCV's ChArUco photos
// the single-marker distances came out 5-15 % long; with this window 1-3 %).
void RefineCorners(const cv::Mat& image, int marker_bits, std::vector<cv::Point2f>& corners) {
  double perimeter_px = 0;
  for (std::size_t i = 0; i < 4; ++i) perimeter_px += cv::norm(corners[i] - corners[(i + 1) % 4]);
  const double cell_px = perimeter_px / 4 / (marker_bits + 2);
  const int half = std::clamp(static_cast<int>(std::lround(cell_px / 2)), 1, 10);
  cv::cornerSubPix(image, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01));
}

// RMS distance between the corners and their projection under (rvec, tvec).
double ReprojectionErrorPx(const std::vector<cv::Point3d>& object,
                           const std::vector<cv::Point2d>& image, const cv::Mat& camera_matrix,
                           const cv::Mat& distortion, const cv::Mat& rvec, const cv::Mat& tvec) {
  std::vector<cv::Point2d> projected;
  cv::projectPoints(object, rvec, tvec, camera_matrix, distortion, projected);
  double sum_sq = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const cv::Point2d d = projected[i] - image[i];
    sum_sq += d.dot(d);
  }
  return std::sqrt(sum_sq / 4);
}

// Above this the IPPE solution is taken to be wrong rather than noisy.
constexpr double kFallbackErrorPx = 2.0;

// Pose of one detected marker; false when PnP fails (degenerate corners).
bool EstimatePose(const cv::Mat& camera_matrix, const cv::Mat& distortion,
                  const std::vector<cv::Point2f>& corners, double side, MarkerObservation& out) {
  const std::vector<cv::Point3d> object = MarkerCorners_M(side);
  const std::vector<cv::Point2d> image(corners.begin(), corners.end());
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(object, image, camera_matrix, distortion, rvec, tvec, false,
                    cv::SOLVEPNP_IPPE_SQUARE)) {
    return false;
  }
  cv::solvePnPRefineLM(object, image, camera_matrix, distortion, rvec, tvec);
  double error_px = ReprojectionErrorPx(object, image, camera_matrix, distortion, rvec, tvec);
  if (!(error_px <= kFallbackErrorPx)) {
    // OpenCV 4.6's IPPE_SQUARE returns a mirrored pose for a marker seen
    // exactly face-on and upright (its rotation is 180 degrees about x, where
    // the rotation-vector conversion breaks down); SQPnP does not.
    cv::Mat rvec2, tvec2;
    if (cv::solvePnP(object, image, camera_matrix, distortion, rvec2, tvec2, false,
                     cv::SOLVEPNP_SQPNP)) {
      cv::solvePnPRefineLM(object, image, camera_matrix, distortion, rvec2, tvec2);
      const double error2_px =
          ReprojectionErrorPx(object, image, camera_matrix, distortion, rvec2, tvec2);
      if (error2_px < error_px || !std::isfinite(error_px)) {
        rvec = rvec2;
        tvec = tvec2;
        error_px = error2_px;
      }
    }
  }
  out.X_CM = ToPose(rvec, tvec);
  out.reprojection_error_px = error_px;
  for (std::size_t i = 0; i < 4; ++i) out.corners_px[i] = {image[i].x, image[i].y};
  return std::isfinite(out.reprojection_error_px) && out.X_CM.matrix().allFinite();
}

}  // namespace

ArucoMarkerTracker::ArucoMarkerTracker(std::shared_ptr<const State> state)
    : state_(std::move(state)) {}

Result<ArucoMarkerTracker> ArucoMarkerTracker::Create(const CameraModel& camera,
                                                      const std::string& dictionary,
                                                      std::vector<MarkerSpec> markers) {
  if (auto e = ValidateCameraModel(camera, "camera")) return *e;
  auto dict = markers_internal::ResolveDictionary(dictionary);
  if (!dict.ok()) return dict.error();
  if (markers.empty()) return InvalidArgument("markers", "no markers to track");
  auto state = std::make_shared<State>();
  const int dictionary_size = (*dict)->bytesList.rows;
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const std::string field = "markers[" + std::to_string(i) + "]";
    const MarkerSpec& m = markers[i];
    if (m.id < 0 || m.id >= dictionary_size) {
      return InvalidArgument(field + ".id", "id " + std::to_string(m.id) +
                                                " is not in the dictionary (0.." +
                                                std::to_string(dictionary_size - 1) + ")");
    }
    if (!(std::isfinite(m.side_m) && m.side_m > 0)) {
      return InvalidArgument(field + ".side_m", "must be positive and finite");
    }
    if (!state->side_by_id.emplace(m.id, m.side_m).second) {
      return InvalidArgument(field + ".id", "id " + std::to_string(m.id) + " listed twice");
    }
  }
  state->camera = camera;
  state->markers = std::move(markers);
  state->dictionary = *dict;
  state->parameters = cv::aruco::DetectorParameters::create();
  // Corners are refined per marker in Detect (RefineCorners) instead.
  state->parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
  state->camera_matrix = (cv::Mat_<double>(3, 3) << camera.fx_px, 0, camera.cx_px, 0, camera.fy_px,
                          camera.cy_px, 0, 0, 1);
  if (!camera.distortion.empty()) state->distortion = cv::Mat(camera.distortion, true).t();
  return ArucoMarkerTracker(std::move(state));
}

Result<std::vector<MarkerObservation>> ArucoMarkerTracker::Detect(
    const GrayImage& image, std::vector<int>* unknown_ids) const {
  const State& s = *state_;
  if (image.width_px == 0 || image.height_px == 0) {
    return InvalidArgument("image", "zero-size image");
  }
  if (image.pixels.size() != std::size_t{image.width_px} * image.height_px) {
    return InvalidArgument("image", std::to_string(image.pixels.size()) + " pixels for " +
                                        std::to_string(image.width_px) + "x" +
                                        std::to_string(image.height_px));
  }
  if (image.width_px != s.camera.width_px) {
    return InvalidArgument("image.width_px", std::to_string(image.width_px) + " != camera width " +
                                                 std::to_string(s.camera.width_px));
  }
  if (image.height_px != s.camera.height_px) {
    return InvalidArgument("image.height_px", std::to_string(image.height_px) +
                                                  " != camera height " +
                                                  std::to_string(s.camera.height_px));
  }
  const cv::Mat view(static_cast<int>(image.height_px), static_cast<int>(image.width_px), CV_8UC1,
                     const_cast<std::uint8_t*>(image.pixels.data()));
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(view, s.dictionary, corners, ids, s.parameters);

  std::vector<MarkerObservation> found;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const auto side = s.side_by_id.find(ids[i]);
    if (side == s.side_by_id.end()) {
      if (unknown_ids != nullptr) unknown_ids->push_back(ids[i]);
      continue;
    }
    MarkerObservation obs;
    obs.id = ids[i];
    RefineCorners(view, s.dictionary->markerSize, corners[i]);
    if (EstimatePose(s.camera_matrix, s.distortion, corners[i], side->second, obs))
      found.push_back(obs);
  }
  std::sort(found.begin(), found.end(),
            [](const MarkerObservation& a, const MarkerObservation& b) { return a.id < b.id; });
  return found;
}

const CameraModel& ArucoMarkerTracker::camera() const { return state_->camera; }
const std::vector<MarkerSpec>& ArucoMarkerTracker::markers() const { return state_->markers; }

}  // namespace graspd
