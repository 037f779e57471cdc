#include "core/generative/analytic_maps.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace graspd::generative_internal {
namespace {

constexpr std::uint8_t kBackground = 0, kObject = 1, kOutside = 2;

struct PlaneUv {
  double a = 0, b = 0, c = 0;  // z = a u + b v + c
};

// The supporting plane: of the RANSAC hypotheses, the one with the most
// inliers and the fewest points behind it (a table has nothing behind it).
PlaneUv FitSupportPlane(const cv::Mat& depth_m, double tolerance_m) {
  struct Sample {
    double u, v, z;
  };
  std::vector<Sample> samples;
  for (int v = 0; v < depth_m.rows; v += 4) {
    for (int u = 0; u < depth_m.cols; u += 4)
      samples.push_back({double(u), double(v), depth_m.at<float>(v, u)});
  }
  PlaneUv best{0, 0, 0};
  if (samples.size() < 3) return best;
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, samples.size() - 1);
  double best_score = -1e18;
  for (int it = 0; it < 200; ++it) {
    const Sample &p = samples[pick(rng)], &q = samples[pick(rng)], &r = samples[pick(rng)];
    const cv::Matx33d m(p.u, p.v, 1, q.u, q.v, 1, r.u, r.v, 1);
    if (std::abs(cv::determinant(m)) < 1e-6) continue;
    const cv::Vec3d abc = m.inv() * cv::Vec3d(p.z, q.z, r.z);
    double score = 0;
    for (const Sample& s : samples) {
      const double res = s.z - (abc[0] * s.u + abc[1] * s.v + abc[2]);
      if (std::abs(res) < tolerance_m)
        score += 1;
      else if (res > 3 * tolerance_m)
        score -= 4;
    }
    if (score > best_score) {
      best_score = score;
      best = {abc[0], abc[1], abc[2]};
    }
  }
  // Least squares over the inliers.
  cv::Matx33d ata = cv::Matx33d::zeros();
  cv::Vec3d atb(0, 0, 0);
  for (const Sample& s : samples) {
    if (std::abs(s.z - (best.a * s.u + best.b * s.v + best.c)) >= tolerance_m) continue;
    const cv::Vec3d row(s.u, s.v, 1);
    ata += row * row.t();
    atb += row * s.z;
  }
  cv::Vec3d abc;
  if (cv::solve(ata, atb, abc, cv::DECOMP_CHOLESKY)) best = {abc[0], abc[1], abc[2]};
  return best;
}

// Object mask without specks; components smaller than min_area removed.
cv::Mat ObjectMask(const cv::Mat& height_m, const AnalyticMapOptions& o) {
  cv::Mat mask = height_m > o.min_height_m;
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      const int l = labels.at<int>(v, u);
      if (l > 0 && l < n && stats.at<int>(l, cv::CC_STAT_AREA) < o.min_object_area_px) {
        mask.at<std::uint8_t>(v, u) = 0;
      }
    }
  }
  return mask;
}

// Quality and opening of every canvas pixel for closing along canvas +x.
void ScanRows(const cv::Mat& canvas, const AnalyticMapOptions& o, cv::Mat* quality,
              cv::Mat* width) {
  const int rows = canvas.rows, cols = canvas.cols;
  cv::Mat left(rows, cols, CV_32S, cv::Scalar(-1)), right(rows, cols, CV_32S, cv::Scalar(-1));
  for (int y = 0; y < rows; ++y) {
    const std::uint8_t* c = canvas.ptr<std::uint8_t>(y);
    for (int x = 0; x < cols;) {
      if (c[x] != kObject) {
        ++x;
        continue;
      }
      int end = x;
      while (end + 1 < cols && c[end + 1] == kObject) ++end;
      // Both ends must drop to the support, not run out of the crop.
      const bool bounded =
          x > 0 && end + 1 < cols && c[x - 1] == kBackground && c[end + 1] == kBackground;
      if (bounded) {
        for (int k = x; k <= end; ++k) {
          left.at<int>(y, k) = x;
          right.at<int>(y, k) = end;
        }
      }
      x = end + 1;
    }
  }
  *quality = cv::Mat(rows, cols, CV_32F, cv::Scalar(0));
  *width = cv::Mat(rows, cols, CV_32F, cv::Scalar(0));
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      const int l = left.at<int>(y, x);
      if (l < 0) continue;
      const int r = right.at<int>(y, x);
      const double run = r - l + 1;
      const double opening = run * (1 + o.margin_ratio) + 2;
      if (opening > o.max_width_px) continue;
      const double centred = 1.0 - std::abs((x - l) - (r - x)) / run;
      const int j = std::max(1, static_cast<int>(std::lround(0.5 * o.jaw_ratio * opening)));
      if (y - j < 0 || y + j >= rows) continue;
      const int la = left.at<int>(y - j, x), lb = left.at<int>(y + j, x);
      if (la < 0 || lb < 0) continue;  // a jaw would hang off the object's edge
      const int ra = right.at<int>(y - j, x), rb = right.at<int>(y + j, x);
      // Mean |tan| of the two edges against the jaws: 0 for antipodal faces.
      const double tilt = (std::abs(la - lb) + std::abs(ra - rb)) / (4.0 * j);
      const double parallel = std::exp(-(tilt / 0.35) * (tilt / 0.35));
      quality->at<float>(y, x) = static_cast<float>(centred * centred * parallel);
      width->at<float>(y, x) = static_cast<float>(opening);
    }
  }
}

}  // namespace

AnalyticMaps ComputeAnalyticMaps(const cv::Mat& depth_m, const AnalyticMapOptions& o) {
  AnalyticMaps maps;
  cv::Mat smooth;
  cv::medianBlur(depth_m, smooth, 5);
  const PlaneUv plane = FitSupportPlane(smooth, o.plane_tolerance_m);
  maps.height_m = cv::Mat(depth_m.size(), CV_32F);
  for (int v = 0; v < depth_m.rows; ++v) {
    for (int u = 0; u < depth_m.cols; ++u) {
      maps.height_m.at<float>(v, u) =
          static_cast<float>(plane.a * u + plane.b * v + plane.c - smooth.at<float>(v, u));
    }
  }
  maps.object_mask = ObjectMask(maps.height_m, o);

  cv::Mat labelled(depth_m.size(), CV_8U, cv::Scalar(kBackground));
  labelled.setTo(kObject, maps.object_mask);
  const double diagonal = std::hypot(depth_m.cols, depth_m.rows);
  const int side = static_cast<int>(std::ceil(diagonal)) + 4;
  const cv::Point2f centre(0.5f * (depth_m.cols - 1), 0.5f * (depth_m.rows - 1));
  const int n = std::max(1, o.angles);
  std::vector<cv::Mat> quality(n), width(n);
  for (int k = 0; k < n; ++k) {
    const double theta = std::numbers::pi * k / n;
    // Maps the closing direction (cos θ, sin θ) to canvas +x.
    cv::Mat m = cv::getRotationMatrix2D(centre, theta * 180.0 / std::numbers::pi, 1.0);
    m.at<double>(0, 2) += 0.5 * (side - 1) - centre.x;
    m.at<double>(1, 2) += 0.5 * (side - 1) - centre.y;
    cv::Mat canvas, q, w;
    cv::warpAffine(labelled, canvas, m, cv::Size(side, side), cv::INTER_NEAREST,
                   cv::BORDER_CONSTANT, cv::Scalar(kOutside));
    ScanRows(canvas, o, &q, &w);
    cv::warpAffine(q, quality[k], m, depth_m.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP);
    cv::warpAffine(w, width[k], m, depth_m.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP);
  }
  maps.quality = cv::Mat(depth_m.size(), CV_32F, cv::Scalar(0));
  maps.angle_rad = cv::Mat(depth_m.size(), CV_32F, cv::Scalar(0));
  maps.width_px = cv::Mat(depth_m.size(), CV_32F, cv::Scalar(0));
  for (int v = 0; v < depth_m.rows; ++v) {
    for (int u = 0; u < depth_m.cols; ++u) {
      float narrowest = 0;
      for (int k = 0; k < n; ++k) {
        const float w = width[k].at<float>(v, u);
        if (w > 0 && (narrowest == 0 || w < narrowest)) narrowest = w;
      }
      if (narrowest == 0) continue;
      float best = 0;
      for (int k = 0; k < n; ++k) {
        const float w = width[k].at<float>(v, u);
        if (w <= 0) continue;
        const float ratio = narrowest / w;
        const float q = quality[k].at<float>(v, u) * ratio * ratio;
        if (q > best) {
          best = q;
          maps.quality.at<float>(v, u) = q;
          maps.angle_rad.at<float>(v, u) = static_cast<float>(std::numbers::pi * k / n);
          maps.width_px.at<float>(v, u) = w;
        }
      }
    }
  }
  return maps;
}

}  // namespace graspd::generative_internal
