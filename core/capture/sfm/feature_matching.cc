#include "core/capture/sfm/feature_matching.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/check.h"

namespace graspd {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Undistorts full-resolution pixels to ideal pinhole pixels of the same K.
std::vector<Eigen::Vector2d> Undistort(const std::vector<Eigen::Vector2f>& image_px,
                                       const CaptureCameraModel& camera) {
  std::vector<Eigen::Vector2d> out(image_px.size());
  if (image_px.empty()) return out;
  if (camera.distortion.empty()) {
    for (std::size_t i = 0; i < image_px.size(); ++i) out[i] = image_px[i].cast<double>();
    return out;
  }
  const PinholeIntrinsics& in = camera.intrinsics;
  const cv::Matx33d K(in.fx_px, 0, in.cx_px, 0, in.fy_px, in.cy_px, 0, 0, 1);
  cv::Mat src(static_cast<int>(image_px.size()), 1, CV_32FC2,
              const_cast<Eigen::Vector2f*>(image_px.data()));
  cv::Mat dst;
  // More iterations than the default 5: phone lenses distort up to a few % at the corners.
  cv::undistortPoints(src, dst, K, camera.distortion, cv::noArray(), K,
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-6));
  for (std::size_t i = 0; i < image_px.size(); ++i) {
    const cv::Vec2f p = dst.at<cv::Vec2f>(static_cast<int>(i));
    out[i] = Eigen::Vector2d(p[0], p[1]);
  }
  return out;
}

}  // namespace

Eigen::Matrix3d CameraMatrix(const PinholeIntrinsics& in) {
  Eigen::Matrix3d K;
  K << in.fx_px, 0, in.cx_px, 0, in.fy_px, in.cy_px, 0, 0, 1;
  return K;
}

FrameFeatures ExtractOrbFeatures(const ColorImage& image, const CaptureCameraModel& camera,
                                 int max_features, double max_image_side_px) {
  FrameFeatures features;
  GRASPD_CHECK(image.rgb.size() == std::size_t{image.width_px} * image.height_px * 3);
  if (image.width_px == 0 || image.height_px == 0 || max_features <= 0) return features;
  const cv::Mat rgb(static_cast<int>(image.height_px), static_cast<int>(image.width_px), CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  const double side = std::max(image.width_px, image.height_px);
  const double scale = side > max_image_side_px ? max_image_side_px / side : 1.0;
  if (scale < 1.0) cv::resize(gray, gray, cv::Size(), scale, scale, cv::INTER_AREA);

  cv::Ptr<cv::ORB> orb = cv::ORB::create(max_features);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  orb->detectAndCompute(gray, cv::noArray(), keypoints, descriptors);
  if (keypoints.empty() || descriptors.empty()) return features;
  GRASPD_CHECK(descriptors.type() == CV_8U &&
               descriptors.cols == static_cast<int>(kOrbDescriptorBytes));

  features.image_px.reserve(keypoints.size());
  for (const cv::KeyPoint& kp : keypoints) {
    // Pixel centres: (u + 0.5) / scale - 0.5 maps the small image to the full one.
    features.image_px.emplace_back(static_cast<float>((kp.pt.x + 0.5) / scale - 0.5),
                                   static_cast<float>((kp.pt.y + 0.5) / scale - 0.5));
  }
  features.undistorted_px = Undistort(features.image_px, camera);
  features.descriptors.resize(keypoints.size() * kOrbDescriptorBytes);
  for (int r = 0; r < descriptors.rows; ++r) {
    std::copy_n(descriptors.ptr<std::uint8_t>(r), kOrbDescriptorBytes,
                features.descriptors.data() + static_cast<std::size_t>(r) * kOrbDescriptorBytes);
  }
  return features;
}

Eigen::Matrix3d FundamentalFromPoses(const Eigen::Matrix3d& K, const Pose& X_WA, const Pose& X_WB) {
  const Pose X_BA = X_WB.inverse() * X_WA;  // p_B = R p_A + t
  const Eigen::Matrix3d E = Skew(X_BA.translation()) * X_BA.linear();
  const Eigen::Matrix3d K_inv = K.inverse();
  return K_inv.transpose() * E * K_inv;
}

double EpipolarDistancePx(const Eigen::Matrix3d& F_BA, const Eigen::Vector2d& x_A,
                          const Eigen::Vector2d& x_B) {
  const Eigen::Vector3d a = x_A.homogeneous(), b = x_B.homogeneous();
  const Eigen::Vector3d line_B = F_BA * a;              // in B
  const Eigen::Vector3d line_A = F_BA.transpose() * b;  // in A
  const double residual = std::abs(b.dot(line_B));
  const double norm_B = line_B.head<2>().norm(), norm_A = line_A.head<2>().norm();
  if (norm_B <= 0.0 || norm_A <= 0.0) return std::numeric_limits<double>::infinity();
  return std::max(residual / norm_B, residual / norm_A);
}

namespace {

// Keypoints of one frame in square cells (compressed rows), so that the
// keypoints near an epipolar line are found without scanning them all.
class KeypointGrid {
 public:
  KeypointGrid(const std::vector<Eigen::Vector2d>& px, double width, double height, double cell)
      : cell_(cell),
        cols_(std::max(1, static_cast<int>(std::ceil(width / cell)))),
        rows_(std::max(1, static_cast<int>(std::ceil(height / cell)))),
        start_(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_) + 1, 0),
        index_(px.size(), 0) {
    std::vector<std::size_t> cell_of(px.size());
    for (std::size_t i = 0; i < px.size(); ++i) {
      cell_of[i] = Cell(Col(px[i].x()), Row(px[i].y()));
      ++start_[cell_of[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < px.size(); ++i) {
      index_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
    }
  }

  // Calls visit(i) for every keypoint in a cell the band |line . x| <= d
  // crosses (line normalized so that line.head<2>() is a unit vector).
  template <typename Visit>
  void ForEachNearLine(const Eigen::Vector3d& line, double d, Visit&& visit) const {
    const bool y_of_x = std::abs(line.y()) >= std::abs(line.x());
    const int outer = y_of_x ? cols_ : rows_;
    const double slope_scale = 1.0 / std::abs(y_of_x ? line.y() : line.x());
    for (int o = 0; o < outer; ++o) {
      // Along the outer axis the cell spans [t0, t1]; the line's other
      // coordinate over it, widened by the band.
      const double t0 = o * cell_, t1 = (o + 1) * cell_;
      const double s0 =
          y_of_x ? -(line.x() * t0 + line.z()) / line.y() : -(line.y() * t0 + line.z()) / line.x();
      const double s1 =
          y_of_x ? -(line.x() * t1 + line.z()) / line.y() : -(line.y() * t1 + line.z()) / line.x();
      const double lo = std::min(s0, s1) - d * slope_scale, hi = std::max(s0, s1) + d * slope_scale;
      const int inner_count = y_of_x ? rows_ : cols_;
      const int i0 = std::max(0, static_cast<int>(std::floor(lo / cell_)));
      const int i1 = std::min(inner_count - 1, static_cast<int>(std::floor(hi / cell_)));
      for (int i = i0; i <= i1; ++i) {
        const std::size_t c = y_of_x ? Cell(o, i) : Cell(i, o);
        for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) visit(index_[k]);
      }
    }
  }

 private:
  int Col(double x) const {
    return std::clamp(static_cast<int>(std::floor(x / cell_)), 0, cols_ - 1);
  }
  int Row(double y) const {
    return std::clamp(static_cast<int>(std::floor(y / cell_)), 0, rows_ - 1);
  }
  std::size_t Cell(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
           static_cast<std::size_t>(col);
  }

  double cell_;
  int cols_, rows_;
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> index_;
};

int Hamming(const std::uint8_t* a, const std::uint8_t* b) {
  int distance = 0;
  for (std::size_t w = 0; w < kOrbDescriptorBytes; w += 8) {
    std::uint64_t x, y;
    std::memcpy(&x, a + w, 8);
    std::memcpy(&y, b + w, 8);
    distance += std::popcount(x ^ y);
  }
  return distance;
}

}  // namespace

std::vector<KeypointMatch> MatchOrbFeatures(const FrameFeatures& a, const FrameFeatures& b,
                                            const Eigen::Matrix3d& F_BA, double ratio,
                                            double max_epipolar_px, MatchCounts* counts) {
  std::vector<KeypointMatch> matches;
  if (counts != nullptr) *counts = {};
  if (a.size() == 0 || b.size() == 0) return matches;
  double width = 1.0, height = 1.0;
  for (const Eigen::Vector2d& p : b.undistorted_px) {
    width = std::max(width, p.x() + 1.0);
    height = std::max(height, p.y() + 1.0);
  }
  const KeypointGrid grid(b.undistorted_px, width, height, 32.0);

  // Guided matching: the ratio test among the keypoints of B near the
  // epipolar line of each keypoint of A; then one match per keypoint of B
  // (the closest).
  std::vector<int> best_for_b(b.size(), -1);
  std::vector<int> best_distance(b.size(), std::numeric_limits<int>::max());
  std::size_t candidates = 0, ratio_passed = 0;
  for (std::size_t ia = 0; ia < a.size(); ++ia) {
    Eigen::Vector3d line = F_BA * a.undistorted_px[ia].homogeneous();
    const double norm = line.head<2>().norm();
    if (!(norm > 0.0)) continue;
    line /= norm;
    const std::uint8_t* da = a.descriptors.data() + ia * kOrbDescriptorBytes;
    int best = std::numeric_limits<int>::max(), second = std::numeric_limits<int>::max();
    std::uint32_t best_ib = 0;
    grid.ForEachNearLine(line, max_epipolar_px, [&](std::uint32_t ib) {
      if (std::abs(line.dot(b.undistorted_px[ib].homogeneous())) > max_epipolar_px) return;
      ++candidates;
      const int distance = Hamming(da, b.descriptors.data() + ib * kOrbDescriptorBytes);
      if (distance < best) {
        second = best;
        best = distance;
        best_ib = ib;
      } else if (distance < second) {
        second = distance;
      }
    });
    if (best > kMaxHammingDistance) continue;
    if (second != std::numeric_limits<int>::max() && !(best < ratio * second)) continue;
    ++ratio_passed;
    if (best < best_distance[best_ib]) {
      best_distance[best_ib] = best;
      best_for_b[best_ib] = static_cast<int>(ia);
    }
  }
  for (std::size_t ib = 0; ib < b.size(); ++ib) {
    if (best_for_b[ib] < 0) continue;
    const auto ia = static_cast<std::size_t>(best_for_b[ib]);
    // The band was measured in B; the symmetric check also bounds it in A.
    if (EpipolarDistancePx(F_BA, a.undistorted_px[ia], b.undistorted_px[ib]) > max_epipolar_px) {
      continue;
    }
    matches.push_back({static_cast<std::uint32_t>(ia), static_cast<std::uint32_t>(ib)});
  }
  if (counts != nullptr) {
    counts->candidates = candidates;
    counts->ratio_passed = ratio_passed;
    counts->matches = matches.size();
  }
  return matches;
}

}  // namespace graspd
