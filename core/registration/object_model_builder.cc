#include "core/registration/object_model_builder.h"

#include <cmath>
#include <cstdio>
#include <numeric>
#include <utility>
#include <vector>

#include "core/registration/icp_matcher.h"
#include "core/registration/voxel_model.h"
#include "core/segmentation/oriented_box_fitter.h"
#include "core/segmentation/voxel_downsampler.h"

namespace graspd {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

template <typename... Args>
std::string Format(const char* format, Args... args) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), format, args...);
  return buf;
}

// Of the view points near the model (within 3x the pairing distance), the
// fraction that lie on it (within the pairing distance). Surfaces that
// coincide score close to 1 whatever the resolution; unrelated surfaces
// that merely pass near each other score far lower.
double Agreement(const internal::AlignmentScore& score) {
  return score.nearby > 0 ? static_cast<double>(score.inliers) / static_cast<double>(score.nearby)
                          : 0.0;
}

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

// The finite points of the view on the model's grid.
std::vector<Eigen::Vector3f> DownsampledView(const PointCloud& view, double voxel_m) {
  SampledPoints finite;
  finite.reserve(view.size());
  for (std::size_t i = 0; i < view.size(); ++i) {
    if (IsFinite(view.points[i])) finite.push_back(view.points[i], static_cast<std::uint32_t>(i));
  }
  return VoxelDownsample(finite, static_cast<float>(voxel_m)).points.points;
}

Eigen::Vector3d Centroid(const std::vector<Eigen::Vector3f>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& p : points) sum += p.cast<double>();
  return sum / static_cast<double>(points.size());
}

std::vector<Eigen::Vector3f> Transformed(const std::vector<Eigen::Vector3f>& points,
                                         const Pose& X) {
  const Eigen::Isometry3f Xf = X.cast<float>();
  std::vector<Eigen::Vector3f> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = Xf * points[i];
  return out;
}

// ICP distances of the coarse search: search_m, search_m / 2, ... while above
// the fine distance, then the fine distance itself. The large first step pulls
// a displaced view in; the halving stops the parts of the view the model lacks
// from biasing the end result.
std::vector<double> SearchSchedule(double search_m, double fine_m) {
  std::vector<double> schedule;
  for (double d = search_m; d > fine_m * 1.01; d *= 0.5) schedule.push_back(d);
  schedule.push_back(fine_m);
  return schedule;
}

}  // namespace

const char* ViewStatusName(ViewStatus status) {
  switch (status) {
    case ViewStatus::kInitialized:
      return "initialized";
    case ViewStatus::kAccepted:
      return "accepted";
    case ViewStatus::kRejected:
      return "rejected";
    case ViewStatus::kRestarted:
      return "restarted";
  }
  return "unknown";
}

MaybeError ValidateObjectModelConfig(const ObjectModelConfig& c) {
  if (!Positive(c.voxel_size_m)) return InvalidArgument("voxel_size_m", "must be positive");
  if (!Positive(c.max_correspondence_m)) {
    return InvalidArgument("max_correspondence_m", "must be positive");
  }
  if (c.icp_iterations < 1) return InvalidArgument("icp_iterations", "must be at least 1");
  if (!Positive(c.max_rotation_deg) || c.max_rotation_deg > 180.0) {
    return InvalidArgument("max_rotation_deg", "must be in (0, 180]");
  }
  if (!Positive(c.max_translation_m)) {
    return InvalidArgument("max_translation_m", "must be positive");
  }
  if (!Positive(c.max_fitness_m)) return InvalidArgument("max_fitness_m", "must be positive");
  if (!(c.min_overlap > 0.0 && c.min_overlap <= 1.0)) {
    return InvalidArgument("min_overlap", "must be in (0, 1]");
  }
  if (!(c.restart_overlap >= 0.0 && c.restart_overlap <= c.min_overlap)) {
    return InvalidArgument("restart_overlap", "must be in [0, min_overlap]");
  }
  if (!(c.min_agreement >= 0.0 && c.min_agreement <= 1.0)) {
    return InvalidArgument("min_agreement", "must be in [0, 1]");
  }
  if (!(std::isfinite(c.search_distance_m) && c.search_distance_m >= 0.0)) {
    return InvalidArgument("search_distance_m", "must be finite and non-negative");
  }
  if (c.search_distance_m > 0.0 && c.search_distance_m < c.max_correspondence_m) {
    return InvalidArgument("search_distance_m", "must be 0 (off) or at least max_correspondence_m");
  }
  if (c.restart_after_rejections < 1) {
    return InvalidArgument("restart_after_rejections", "must be at least 1");
  }
  if (c.max_model_points < 10) return InvalidArgument("max_model_points", "must be at least 10");
  return std::nullopt;
}

struct ObjectModelBuilder::State {
  ObjectModelConfig config;
  internal::VoxelModel voxels;
  PointCloud model;
  std::size_t views_in_model = 0;
  int consecutive_rejections = 0;
};

ObjectModelBuilder::ObjectModelBuilder(ObjectModelConfig config)
    : state_(std::make_unique<State>()) {
  state_->config = config;
  Reset();
}
ObjectModelBuilder::~ObjectModelBuilder() = default;
ObjectModelBuilder::ObjectModelBuilder(ObjectModelBuilder&&) noexcept = default;
ObjectModelBuilder& ObjectModelBuilder::operator=(ObjectModelBuilder&&) noexcept = default;

const PointCloud& ObjectModelBuilder::model() const { return state_->model; }

void ObjectModelBuilder::Reset() {
  State& s = *state_;
  // An invalid voxel size is reported by AddView; the grid needs some size.
  s.voxels.Reset(Positive(s.config.voxel_size_m) ? s.config.voxel_size_m : 1.0);
  s.model = PointCloud::Unorganized({}, "W");
  s.views_in_model = 0;
  s.consecutive_rejections = 0;
}

Result<ModelUpdate> ObjectModelBuilder::AddView(const PointCloud& view_W,
                                                const std::string& field) {
  State& s = *state_;
  const ObjectModelConfig& c = s.config;
  if (MaybeError error = ValidateObjectModelConfig(c)) {
    error->field = "config." + error->field;
    return *std::move(error);
  }
  if (!view_W.IsConsistent()) {
    return InvalidArgument(field, "inconsistent cloud (width * height or colour/normal counts)");
  }
  const std::size_t finite = view_W.CountFinite();
  if (finite < 10) {
    return InvalidArgument(
        field, "has " + std::to_string(finite) + " finite points; at least 10 are needed");
  }

  ModelUpdate update;
  const std::vector<Eigen::Vector3f> view = DownsampledView(view_W, s.voxels.voxel_m());
  update.view_points = view.size();

  const auto restart = [&](std::string reason) {
    s.voxels.Reset(c.voxel_size_m);
    const std::vector<Eigen::Vector3f> fresh = DownsampledView(view_W, c.voxel_size_m);
    update.view_points = fresh.size();
    s.voxels.Add(fresh);
    s.voxels.CoarsenTo(c.max_model_points);
    s.views_in_model = 1;
    s.consecutive_rejections = 0;
    update.reason = std::move(reason);
  };

  if (s.voxels.empty()) {
    restart("");
    update.status = ViewStatus::kInitialized;
  } else {
    internal::IcpMatcher matcher(s.voxels.points(), view, c.use_gicp);
    const auto matches = [&c](const internal::AlignmentScore& score) {
      return score.overlap >= c.min_overlap && score.fitness_m <= c.max_fitness_m &&
             Agreement(score) >= c.min_agreement;
    };
    const Eigen::Vector3d centroid = Centroid(view);
    Pose X = matcher.Refine(Pose::Identity(), c.max_correspondence_m, c.icp_iterations);
    internal::AlignmentScore score = matcher.Score(X, c.max_correspondence_m);
    bool searched = false;
    if (!matches(score) && c.search_distance_m > 0.0) {
      // Does the view match the model somewhere within the search distance?
      searched = true;
      Pose X_search = Pose::Identity();
      for (const double d : SearchSchedule(c.search_distance_m, c.max_correspondence_m)) {
        X_search = matcher.Refine(X_search, d, c.icp_iterations);
      }
      const internal::AlignmentScore search_score = matcher.Score(X_search, c.max_correspondence_m);
      // A search that carried the view farther than it was meant to reach
      // slid into an unrelated alignment (walls and floors fit many ways).
      const bool within_reach = (X_search * centroid - centroid).norm() <= c.search_distance_m;
      if (within_reach && (matches(search_score) || search_score.overlap > score.overlap)) {
        X = X_search;
        score = search_score;
      }
    }
    update.X_WV_correction = X;
    update.fitness_m = score.fitness_m;
    update.overlap = score.overlap;
    update.agreement = Agreement(score);
    update.rotation_deg = Eigen::AngleAxisd(X.linear()).angle() * kRadToDeg;
    update.translation_m = (X * centroid - centroid).norm();

    std::string rejection;
    if (matches(score)) {
      if (update.rotation_deg > c.max_rotation_deg) {
        rejection = Format("corrupted pose: correction %.1f deg above max_rotation_deg %.1f",
                           update.rotation_deg, c.max_rotation_deg);
      } else if (update.translation_m > c.max_translation_m) {
        rejection = Format("corrupted pose: correction %.3f m above max_translation_m %.3f",
                           update.translation_m, c.max_translation_m);
      }
    } else if (score.overlap < c.restart_overlap || update.agreement < c.min_agreement) {
      std::string why =
          score.overlap < c.restart_overlap
              ? Format("scene change: overlap %.3f below restart_overlap %.3f", score.overlap,
                       c.restart_overlap)
              : Format(
                    "scene change: agreement %.3f below min_agreement %.3f (different content "
                    "where the model is)",
                    update.agreement, c.min_agreement);
      if (searched) why += Format(" after a search up to %.3f m", c.search_distance_m);
      restart(std::move(why));
      update.status = ViewStatus::kRestarted;
    } else if (score.overlap < c.min_overlap) {
      rejection = Format("overlap %.3f below min_overlap %.3f", score.overlap, c.min_overlap);
    } else {
      rejection =
          Format("fitness %.4f m above max_fitness_m %.4f", score.fitness_m, c.max_fitness_m);
    }

    if (update.status == ViewStatus::kRestarted) {
      // a scene change: nothing to merge
    } else if (!rejection.empty()) {
      ++s.consecutive_rejections;
      if (s.consecutive_rejections >= c.restart_after_rejections) {
        const int rejections = s.consecutive_rejections;
        restart(std::to_string(rejections) +
                " consecutive rejections reached restart_after_rejections (this one: " + rejection +
                ")");
        update.status = ViewStatus::kRestarted;
      } else {
        update.status = ViewStatus::kRejected;
        update.reason = std::move(rejection);
      }
    } else {
      s.voxels.Add(Transformed(view, X));
      s.voxels.CoarsenTo(c.max_model_points);
      ++s.views_in_model;
      s.consecutive_rejections = 0;
      update.status = ViewStatus::kAccepted;
    }
  }

  if (update.status != ViewStatus::kRejected) {
    s.model = PointCloud::Unorganized(s.voxels.points(), "W");
  }
  update.model_points = s.model.size();
  update.views_in_model = s.views_in_model;
  if (!s.model.empty()) {
    std::vector<std::uint32_t> all(s.model.size());
    std::iota(all.begin(), all.end(), 0u);
    const BoxFit fit = FitPcaBox(s.model.points, all);
    update.collision_box_W = fit.box;
    update.centroid_W = fit.centroid;
  }
  return update;
}

}  // namespace graspd
