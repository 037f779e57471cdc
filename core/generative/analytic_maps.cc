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

// The support's inverse depth as a quadratic in the pixel (a plane seen by a
// pinhole camera is linear in it; the quadratic terms absorb lens and sensor
// distortion). Coordinates are scaled by 1/scale for conditioning.
struct SupportSurface {
  cv::Vec6d k{0, 0, 0, 0, 0, 0};  // 1/z = k·(1, u, v, u², uv, v²)
  double scale = 1;
  static cv::Vec6d Terms(double u, double v, double scale) {
    const double x = u / scale, y = v / scale;
    return cv::Vec6d(1, x, y, x * x, x * y, y * y);
  }
  double DepthAt(double u, double v) const {
    const double w = k.dot(Terms(u, v, scale));
    return w > 1e-9 ? 1.0 / w : 1e9;
  }
};

struct Sample {
  double u, v, z;
};

// Least squares over the samples within tolerance of `s` (the support only).
SupportSurface Refit(const std::vector<Sample>& samples, const SupportSurface& s,
                     double tolerance_m, bool quadratic) {
  cv::Matx66d ata = cv::Matx66d::zeros();
  cv::Vec6d atb(0, 0, 0, 0, 0, 0);
  int n = 0;
  for (const Sample& p : samples) {
    if (std::abs(p.z - s.DepthAt(p.u, p.v)) >= tolerance_m) continue;
    cv::Vec6d t = SupportSurface::Terms(p.u, p.v, s.scale);
    if (!quadratic) t[3] = t[4] = t[5] = 0;
    ata += t * t.t();
    atb += t * (1 / p.z);
    ++n;
  }
  if (!quadratic) ata(3, 3) = ata(4, 4) = ata(5, 5) = 1;
  SupportSurface out = s;
  cv::Vec6d k;
  if (n >= 12 && cv::solve(ata, atb, k, cv::DECOMP_SVD)) out.k = k;
  return out;
}

// The support: of the RANSAC planes, the one with the most inliers and the
// fewest points behind it (a table has nothing behind it), then refined.
SupportSurface FitSupport(const cv::Mat& depth_m, double tolerance_m) {
  std::vector<Sample> samples;
  for (int v = 0; v < depth_m.rows; v += 4) {
    for (int u = 0; u < depth_m.cols; u += 4) {
      const double z = depth_m.at<float>(v, u);
      if (z > 0) samples.push_back({double(u), double(v), z});
    }
  }
  SupportSurface best;
  best.scale = std::max(1, std::max(depth_m.cols, depth_m.rows));
  if (samples.size() < 3) return best;
  // Hypotheses are scored on at most ~1500 of the samples (plenty for a
  // support that fills much of the view); the refits use them all.
  std::vector<Sample> scoring;
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / 1500);
  for (std::size_t i = 0; i < samples.size(); i += stride) scoring.push_back(samples[i]);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, samples.size() - 1);
  double best_score = -1e18;
  for (int it = 0; it < 200; ++it) {
    const Sample &p = samples[pick(rng)], &q = samples[pick(rng)], &r = samples[pick(rng)];
    const double sc = best.scale;
    const cv::Matx33d m(1, p.u / sc, p.v / sc, 1, q.u / sc, q.v / sc, 1, r.u / sc, r.v / sc);
    if (std::abs(cv::determinant(m)) < 1e-9) continue;
    const cv::Vec3d abc = m.inv() * cv::Vec3d(1 / p.z, 1 / q.z, 1 / r.z);
    SupportSurface plane = best;
    plane.k = cv::Vec6d(abc[0], abc[1], abc[2], 0, 0, 0);
    double score = 0;
    for (const Sample& s : scoring) {
      const double res = s.z - plane.DepthAt(s.u, s.v);
      if (std::abs(res) < tolerance_m) {
        score += 1;
      } else if (res > 3 * tolerance_m) {
        score -= 4;
      }
    }
    if (score > best_score) {
      best_score = score;
      best = plane;
    }
  }
  best = Refit(samples, best, tolerance_m, false);
  for (int round = 0; round < 3; ++round) best = Refit(samples, best, 1.5 * tolerance_m, true);
  return best;
}

// Whether component l's box reaches a side of the crop that is an image edge.
bool TouchesImageEdge(const cv::Mat& stats, int l, cv::Size size, int edges) {
  const int x = stats.at<int>(l, cv::CC_STAT_LEFT), y = stats.at<int>(l, cv::CC_STAT_TOP);
  const int w = stats.at<int>(l, cv::CC_STAT_WIDTH), h = stats.at<int>(l, cv::CC_STAT_HEIGHT);
  return ((edges & kLeftEdge) && x == 0) || ((edges & kTopEdge) && y == 0) ||
         ((edges & kRightEdge) && x + w == size.width) ||
         ((edges & kBottomEdge) && y + h == size.height);
}

// Object mask without specks; components smaller than min_area removed.
cv::Mat ObjectMask(const cv::Mat& height_m, const AnalyticMapOptions& o) {
  // Smoothed first: sensor noise is mostly per pixel, thin objects are not.
  cv::Mat smooth;
  cv::GaussianBlur(height_m, smooth, cv::Size(0, 0), o.height_sigma_px);
  cv::Mat mask = smooth > o.min_height_m;
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      const int l = labels.at<int>(v, u);
      if (l > 0 && l < n &&
          (stats.at<int>(l, cv::CC_STAT_AREA) < o.min_object_area_px ||
           TouchesImageEdge(stats, l, mask.size(), o.image_edges))) {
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
      const double opening = std::max(run * (1 + o.margin_ratio) + 2, run + 2 * o.min_clearance_px);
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

// For each closing direction, the scan of the rotated labels; each pixel keeps
// the direction with the best quality × (narrowest run / this run)².
void DirectionalMaps(const cv::Mat& labelled, const AnalyticMapOptions& o, cv::Mat* quality_out,
                     cv::Mat* angle_out, cv::Mat* width_out) {
  const double diagonal = std::hypot(labelled.cols, labelled.rows);
  const int side = static_cast<int>(std::ceil(diagonal)) + 4;
  const cv::Point2f centre(0.5f * (labelled.cols - 1), 0.5f * (labelled.rows - 1));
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
    cv::warpAffine(q, quality[k], m, labelled.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP);
    cv::warpAffine(w, width[k], m, labelled.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP);
  }
  for (int v = 0; v < labelled.rows; ++v) {
    for (int u = 0; u < labelled.cols; ++u) {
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
          quality_out->at<float>(v, u) = q;
          angle_out->at<float>(v, u) = static_cast<float>(std::numbers::pi * k / n);
          width_out->at<float>(v, u) = w;
        }
      }
    }
  }
}

}  // namespace

AnalyticMaps ComputeAnalyticMaps(const cv::Mat& depth_m, const AnalyticMapOptions& o) {
  AnalyticMaps maps;
  cv::Mat smooth;
  cv::medianBlur(depth_m, smooth, 5);
  const SupportSurface plane = FitSupport(smooth, o.plane_tolerance_m);
  maps.height_m = cv::Mat(depth_m.size(), CV_32F);
  for (int v = 0; v < depth_m.rows; ++v) {
    for (int u = 0; u < depth_m.cols; ++u) {
      maps.height_m.at<float>(v, u) =
          static_cast<float>(plane.DepthAt(u, v) - smooth.at<float>(v, u));
    }
  }
  maps.object_mask = ObjectMask(maps.height_m, o);

  maps.quality = cv::Mat(depth_m.size(), CV_32F, cv::Scalar(0));
  maps.angle_rad = cv::Mat(depth_m.size(), CV_32F, cv::Scalar(0));
  maps.width_px = cv::Mat(depth_m.size(), CV_32F, cv::Scalar(0));
  // Only the objects' bounding box (plus background around it) needs scanning.
  cv::Rect roi = cv::boundingRect(maps.object_mask);
  if (roi.empty()) return maps;
  roi = cv::Rect(roi.x - 4, roi.y - 4, roi.width + 8, roi.height + 8) &
        cv::Rect(0, 0, depth_m.cols, depth_m.rows);
  cv::Mat labelled(roi.size(), CV_8U, cv::Scalar(kBackground));
  labelled.setTo(kObject, maps.object_mask(roi));
  cv::Mat quality = maps.quality(roi), angle = maps.angle_rad(roi), width = maps.width_px(roi);
  DirectionalMaps(labelled, o, &quality, &angle, &width);
  return maps;
}

}  // namespace graspd::generative_internal
