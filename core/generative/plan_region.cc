#include "core/generative/plan_region.h"

#include <algorithm>
#include <cmath>

namespace graspd {
namespace {

constexpr int kAnalyticDefaultCropPx = 224;

ImageBox Intersect(const ImageBox& a, const ImageBox& b) {
  const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const int x1 = std::min(a.x + a.width, b.x + b.width),
            y1 = std::min(a.y + a.height, b.y + b.height);
  return ImageBox{x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

// A square of `side` (clamped to the image) centred at `c`, shifted inside.
ImageBox SquareInside(const Eigen::Vector2d& c, int side, int width, int height) {
  const int w = std::min(side, width), h = std::min(side, height);
  const int x = std::clamp(static_cast<int>(std::floor(c.x())) - w / 2, 0, width - w);
  const int y = std::clamp(static_cast<int>(std::floor(c.y())) - h / 2, 0, height - h);
  return ImageBox{x, y, w, h};
}

int RoundToMultiple(int v, int m) {
  return std::max(m, static_cast<int>(std::lround(double(v) / m)) * m);
}

}  // namespace

Eigen::Vector2d PlanRegion::ToImage(double u_map, double v_map) const {
  return Eigen::Vector2d(crop.x + (u_map + 0.5) * ScaleU() - 0.5,
                         crop.y + (v_map + 0.5) * ScaleV() - 0.5);
}

ImageBox PlanRegion::MaskInMap() const {
  const double su = ScaleU(), sv = ScaleV();
  const int x0 = static_cast<int>(std::floor((mask.x - crop.x) / su));
  const int y0 = static_cast<int>(std::floor((mask.y - crop.y) / sv));
  const int x1 = static_cast<int>(std::ceil((mask.x + mask.width - crop.x) / su));
  const int y1 = static_cast<int>(std::ceil((mask.y + mask.height - crop.y) / sv));
  return Intersect(ImageBox{x0, y0, x1 - x0, y1 - y0}, ImageBox{0, 0, map_width, map_height});
}

PlanRegion ChoosePlanRegion(const DepthPlanRequest& request, const RegionPolicy& policy) {
  const int w = static_cast<int>(request.depth->width_px);
  const int h = static_cast<int>(request.depth->height_px);
  const ImageBox image{0, 0, w, h};
  const bool network = policy.fixed_width > 0;
  PlanRegion region;
  const Eigen::Vector2d centre = request.crop_center_px.value_or(Eigen::Vector2d(0.5 * w, 0.5 * h));
  if (request.target_box && !request.crop_to_target) {
    region.mask = Intersect(*request.target_box, image);
    region.crop = image;
    if (!network) {
      // No input edges to avoid: the maps need only the box and the support
      // around it (half the box's size on each side).
      const ImageBox& m = region.mask;
      region.crop = Intersect(
          ImageBox{m.x - m.width / 2, m.y - m.height / 2, 2 * m.width, 2 * m.height}, image);
    }
  } else if (request.target_box) {
    const ImageBox t = Intersect(*request.target_box, image);
    const Eigen::Vector2d c(t.x + 0.5 * t.width, t.y + 0.5 * t.height);
    region.crop = SquareInside(c, std::max(t.width, t.height), w, h);
    region.mask = Intersect(t, region.crop);
  } else {
    int side = request.crop_size_px;
    if (side == 0) {
      side = network ? policy.fixed_width
                     : (request.crop_center_px ? kAnalyticDefaultCropPx : std::max(w, h));
    }
    region.crop = SquareInside(centre, side, w, h);
    region.mask = region.crop;
  }
  if (!network) {
    region.map_width = region.crop.width;
    region.map_height = region.crop.height;
  } else if (policy.any_size && region.crop.width == w && region.crop.height == h) {
    region.map_width = RoundToMultiple(w, policy.size_multiple);
    region.map_height = RoundToMultiple(h, policy.size_multiple);
  } else {
    region.map_width = policy.fixed_width;
    region.map_height = policy.fixed_height;
  }
  return region;
}

}  // namespace graspd
