#include "core/antipodal/hand_evaluator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace graspd {
namespace {
// An approach may point up by at most this (sin of 10°): normal noise on a
// vertical face must not reject a level side grasp, but no hand comes from
// below the support.
constexpr float kMaxUpwardApproach = 0.17f;
// Score weights: antipodality, finger depth on the object, centring across
// the finger width, approach alignment. They sum to 1.
constexpr float kWeightAntipodal = 0.35f, kWeightDepth = 0.25f, kWeightCentre = 0.1f,
                kWeightApproach = 0.3f;
}  // namespace

HandEvaluator::HandEvaluator(HandSearchParams params,
                             const std::vector<Eigen::Vector3f>& object_points,
                             LazySurfaceNormals& object_normals, const PointKdTree& object_tree,
                             const std::vector<Eigen::Vector3f>* obstacle_points,
                             const PointKdTree* obstacle_tree)
    : params_(std::move(params)),
      object_points_(object_points),
      object_normals_(object_normals),
      object_tree_(object_tree),
      obstacle_points_(obstacle_points),
      obstacle_tree_(obstacle_tree) {
  const Gripper& g = params_.gripper;
  hand_ = {
      static_cast<float>(g.max_opening_m),      static_cast<float>(g.min_opening_m),
      static_cast<float>(g.opening_margin_m),   static_cast<float>(g.finger_depth_m),
      static_cast<float>(g.finger_width_m),     static_cast<float>(g.finger_thickness_m),
      static_cast<float>(params_.palm_depth_m), static_cast<float>(params_.approach_distance_m)};
  gather_radius_ = GatherRadius(params_);
}

float HandEvaluator::GatherRadius(const HandSearchParams& params) {
  const Gripper& g = params.gripper;
  double d_min = 0, d_max = 0;
  if (!params.depths_m.empty()) {
    d_min = *std::min_element(params.depths_m.begin(), params.depths_m.end());
    d_max = *std::max_element(params.depths_m.begin(), params.depths_m.end());
  }
  // The centred fingers never reach past max_opening/2 + margin/2 + thickness; opened to the full
  // stroke around held points up to max_opening/2 away, the far one reaches max_opening +
  // thickness.
  const double x = params.widest_clear_opening
                       ? g.max_opening_m + g.finger_thickness_m
                       : g.max_opening_m / 2 + g.opening_margin_m / 2 + g.finger_thickness_m;
  const double y = g.finger_width_m / 2;
  const double z = std::max(std::abs(d_max), std::abs(g.finger_depth_m + params.palm_depth_m +
                                                      params.approach_distance_m - d_min));
  return static_cast<float>(std::sqrt(x * x + y * y + z * z));
}

void HandEvaluator::EvaluateSample(std::uint32_t sample, const LocalSurfaceFrame& frame,
                                   std::vector<HandCandidate>* out, HandCounters* counters) {
  const std::size_t hands =
      static_cast<std::size_t>(params_.num_orientations) * params_.depths_m.size();
  counters->candidates += hands;
  const Eigen::Vector3f& s = object_points_[sample];
  const Eigen::Vector3f approach = -frame.normal;
  if (params_.plane_normal && approach.dot(*params_.plane_normal) > kMaxUpwardApproach) {
    counters->support += hands;
    return;
  }
  const Eigen::Vector3f& b = frame.binormal;
  const Eigen::Vector3f& a = frame.curvature_axis;
  local_.clear();
  auto add = [&](const Eigen::Vector3f& p, std::uint32_t index, bool is_object) {
    const Eigen::Vector3f d = p - s;
    local_.push_back({d.dot(b), d.dot(a), d.dot(approach), index, is_object});
  };
  object_tree_.ForEachInRadius(s, gather_radius_,
                               [&](std::uint32_t j, float) { add(object_points_[j], j, true); });
  if (obstacle_tree_ != nullptr) {
    obstacle_tree_->ForEachInRadius(
        s, gather_radius_, [&](std::uint32_t j, float) { add((*obstacle_points_)[j], j, false); });
  }
  const float half_width = hand_.finger_width_m / 2;
  for (int k = 0; k < params_.num_orientations; ++k) {
    const float theta = std::numbers::pi_v<float> * static_cast<float>(k) /
                        static_cast<float>(params_.num_orientations);
    const float c = std::cos(theta), sn = std::sin(theta);
    // (binormal, curvature axis, approach) is right-handed, so rotating by
    // theta about the approach gives x = c b + s a and y = z × x = c a - s b.
    Axes axes{c * b + sn * a, c * a - sn * b, approach};
    slab_.clear();
    for (const LocalPoint& p : local_) {
      const float y = c * p.v - sn * p.u;
      if (std::abs(y) > half_width) continue;
      slab_.push_back({c * p.u + sn * p.v, y, p.w, p.index, p.is_object});
    }
    for (float depth : params_.depths_m) EvaluateHand(s, axes, depth, out, counters);
  }
}

void HandEvaluator::EvaluateHand(const Eigen::Vector3f& sample, const Axes& axes, float depth,
                                 std::vector<HandCandidate>* out, HandCounters* counters) {
  const Hand& h = hand_;
  const float half_max = h.max_opening_m / 2;
  // Object points between the fully opened fingers.
  held_.clear();
  float x_min = std::numeric_limits<float>::max(), x_max = -x_min;
  float z_min = x_min, z_max = x_max, y_sum = 0;
  for (std::uint32_t i = 0; i < slab_.size(); ++i) {
    const SlabPoint& p = slab_[i];
    if (!p.is_object) continue;
    const float z = p.w - depth;
    if (z > 0 || z < -h.finger_depth_m || std::abs(p.x) > half_max) continue;
    held_.push_back(i);
    x_min = std::min(x_min, p.x);
    x_max = std::max(x_max, p.x);
    z_min = std::min(z_min, z);
    z_max = std::max(z_max, z);
    y_sum += p.y;
  }
  if (static_cast<int>(held_.size()) < params_.min_points) {
    ++counters->too_few;
    return;
  }
  const float narrow = x_max - x_min + h.opening_margin_m;
  if (narrow > h.max_opening_m || narrow < h.min_opening_m) {
    ++counters->too_wide;
    return;
  }
  const float x_centre = (x_min + x_max) / 2;
  const Eigen::Vector3f origin = sample + depth * axes.z + x_centre * axes.x;
  // The widest clear opening when asked for (what one view hides of the object's width needs
  // the room), else the narrowest.
  float opening = narrow;
  HandRejection rejection = HandRejection::kNone;
  if (params_.widest_clear_opening && h.max_opening_m > narrow &&
      CheckClear(origin, axes, depth, x_centre, h.max_opening_m, x_min, x_max) ==
          HandRejection::kNone) {
    opening = h.max_opening_m;
  } else {
    rejection = CheckClear(origin, axes, depth, x_centre, narrow, x_min, x_max);
  }
  if (rejection == HandRejection::kSupport) {
    ++counters->support;
    return;
  }
  if (rejection == HandRejection::kCollision) {
    ++counters->collision;
    return;
  }

  // The contacts' normal signs are not trusted (at a silhouette the sensor
  // side is ambiguous); being the extreme along x already says which side of
  // the surface the jaw is on. Most of a jaw's contact band must face it:
  // PCA normals at an edge are blends of the two faces, and a single one
  // would pass a jaw that really sits on the edge.
  struct Side {
    int total = 0, in_cone = 0;
    float alignment = 0;
  } low, high;
  for (std::uint32_t i : held_) {
    const SlabPoint& p = slab_[i];
    const bool is_low = p.x <= x_min + params_.contact_band_m;
    const bool is_high = p.x >= x_max - params_.contact_band_m;
    if (!is_low && !is_high) continue;
    const Eigen::Vector3f& n = object_normals_[p.index];
    if (!HasNormal(n)) continue;
    const float alignment = std::abs(n.dot(axes.x));
    for (Side* side : {is_low ? &low : nullptr, is_high ? &high : nullptr}) {
      if (side == nullptr) continue;
      ++side->total;
      side->in_cone += alignment >= params_.cos_friction_cone;
      side->alignment += alignment;
    }
  }
  auto holds = [](const Side& s) { return s.total > 0 && 2 * s.in_cone >= s.total; };
  if (!holds(low) || !holds(high)) {
    ++counters->not_antipodal;
    return;
  }
  const float antipodal = std::min(low.alignment / static_cast<float>(low.total),
                                   high.alignment / static_cast<float>(high.total));

  const float depth_held = std::clamp((z_max - z_min) / h.finger_depth_m, 0.0f, 1.0f);
  const float off_centre =
      std::abs(y_sum / static_cast<float>(held_.size())) / (h.finger_width_m / 2);
  const float centring = 1.0f - std::min(1.0f, off_centre);
  const float score = kWeightAntipodal * antipodal + kWeightDepth * depth_held +
                      kWeightCentre * centring + kWeightApproach * ApproachScore(origin, axes.z);
  HandCandidate candidate;
  candidate.R_FG.col(0) = axes.x;
  candidate.R_FG.col(1) = axes.y;
  candidate.R_FG.col(2) = axes.z;
  candidate.p_FG = origin;
  candidate.opening_m = opening;
  candidate.score = std::clamp(score, 0.0f, 1.0f);
  out->push_back(candidate);
}

HandEvaluator::HandRejection HandEvaluator::CheckClear(const Eigen::Vector3f& origin,
                                                       const Axes& axes, float depth,
                                                       float x_centre, float opening, float x_min,
                                                       float x_max) const {
  const Hand& h = hand_;
  if (params_.plane_normal) {
    const float finger_x = opening / 2 + h.finger_thickness_m / 2;
    const Eigen::Vector3f finger_half(h.finger_thickness_m / 2, h.finger_width_m / 2,
                                      h.finger_depth_m / 2);
    const Eigen::Vector3f palm_half(opening / 2 + h.finger_thickness_m, h.finger_width_m / 2,
                                    h.palm_depth_m / 2);
    if (!BoxAboveSupport(origin, axes, {-finger_x, 0, -h.finger_depth_m / 2}, finger_half) ||
        !BoxAboveSupport(origin, axes, {finger_x, 0, -h.finger_depth_m / 2}, finger_half) ||
        !BoxAboveSupport(origin, axes, {0, 0, -h.finger_depth_m - h.palm_depth_m / 2}, palm_half)) {
      return HandRejection::kSupport;
    }
  }
  // Fingers and palm clear of everything (swept back along the approach); nothing but held
  // object points between the fingers.
  const float outer = opening / 2 + h.finger_thickness_m;
  const float back = -h.finger_depth_m - h.palm_depth_m - h.approach_distance_m;
  int hits = 0;
  for (const SlabPoint& p : slab_) {
    const float z = p.w - depth;
    if (z > 0 || z < back) continue;
    if (std::abs(p.x - x_centre) > outer) continue;
    if (z >= -h.finger_depth_m && p.is_object && p.x >= x_min && p.x <= x_max) continue;
    if (++hits > params_.max_collision_points) return HandRejection::kCollision;
  }
  return HandRejection::kNone;
}

bool HandEvaluator::BoxAboveSupport(const Eigen::Vector3f& origin, const Axes& axes,
                                    const Eigen::Vector3f& centre_G,
                                    const Eigen::Vector3f& half_G) const {
  const Eigen::Vector3f& n = *params_.plane_normal;
  const Eigen::Vector3f centre =
      origin + centre_G.x() * axes.x + centre_G.y() * axes.y + centre_G.z() * axes.z;
  const float lowest = n.dot(centre) + params_.plane_offset_m -
                       half_G.x() * std::abs(n.dot(axes.x)) - half_G.y() * std::abs(n.dot(axes.y)) -
                       half_G.z() * std::abs(n.dot(axes.z));
  return lowest >= params_.clearance_m;
}

float HandEvaluator::ApproachScore(const Eigen::Vector3f& origin,
                                   const Eigen::Vector3f& approach) const {
  float best = 0;
  bool any = false;
  if (params_.down) {
    best = std::max(best, approach.dot(*params_.down));
    any = true;
  }
  if (params_.sensor_position) {
    const Eigen::Vector3f sight = origin - *params_.sensor_position;
    const float norm = sight.norm();
    if (norm > 1e-6f) best = std::max(best, approach.dot(sight) / norm);
    any = true;
  }
  return any ? std::clamp(best, 0.0f, 1.0f) : 0.5f;
}

}  // namespace graspd
