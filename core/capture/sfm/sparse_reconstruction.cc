#include "core/capture/sfm/sparse_reconstruction.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <utility>

#include <opencv2/core/utility.hpp>

#include "core/capture/sfm/feature_matching.h"
#include "core/capture/sfm/sfm_frame_pairs.h"
#include "core/capture/sfm/sfm_rigid_check.h"
#include "core/capture/sfm/sfm_side_points.h"
#include "core/capture/sfm/track_builder.h"
#include "core/capture/sfm/triangulation.h"

namespace graspd {
namespace {

std::string FrameField(std::size_t i, const char* member) {
  return "frames[" + std::to_string(i) + "]." + member;
}

std::string FrameName(const std::vector<CaptureFrame>& frames, std::size_t i) {
  return frames[i].name.empty() ? "#" + std::to_string(i) : frames[i].name;
}

// The error of a stop seen inside a parallel loop.
Error StoppedError(const StopToken& stop, const std::string& stage) {
  if (MaybeError error = stop.Check(stage)) return *error;
  return Error{ErrorCode::kCancelled, "", "stopped during stage '" + stage + "'"};
}

// Any image field set: such a frame must carry a whole image of the camera's size (Validate).
bool CarriesImage(const CaptureFrame& frame) {
  return frame.image.width_px > 0 || frame.image.height_px > 0 || !frame.image.rgb.empty();
}

MaybeError Validate(const std::vector<CaptureFrame>& frames, const CaptureCameraModel& camera,
                    const SparseReconstructionOptions& options) {
  const PinholeIntrinsics& in = camera.intrinsics;
  if (in.width_px == 0 || in.height_px == 0 || !(in.fx_px > 0) || !(in.fy_px > 0) ||
      !std::isfinite(in.fx_px) || !std::isfinite(in.fy_px) || !std::isfinite(in.cx_px) ||
      !std::isfinite(in.cy_px)) {
    return InvalidArgument("camera.intrinsics", "needs a positive size and focal length");
  }
  const std::size_t nd = camera.distortion.size();
  if (!(nd == 0 || nd == 4 || nd == 5 || nd == 8 || nd == 12 || nd == 14) ||
      std::any_of(camera.distortion.begin(), camera.distortion.end(),
                  [](double d) { return !std::isfinite(d); })) {
    return InvalidArgument("camera.distortion", "needs 0, 4, 5, 8, 12 or 14 finite coefficients");
  }
  if (options.max_features_per_frame <= 0 || options.max_features_per_frame > 100000 ||
      !(options.max_image_side_px >= 16) || options.neighbour_frames <= 0 ||
      !(options.ratio_test > 0 && options.ratio_test <= 1) || !(options.max_epipolar_px > 0) ||
      !(options.max_reprojection_px > 0) || !(options.min_triangulation_angle_deg >= 0) ||
      options.min_track_length < 2 || options.depth_stride_px <= 0) {
    return InvalidArgument("options", "a sparse-reconstruction option is out of range");
  }
  std::size_t with_image = 0, with_other = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const CaptureFrame& frame = frames[i];
    const std::string why = WhyNotRigid(frame.X_WC.matrix());
    if (!why.empty())
      return InvalidArgument(FrameField(i, "X_WC"), "not a rigid transform: " + why);
    if (CarriesImage(frame)) {
      if (frame.image.width_px != in.width_px || frame.image.height_px != in.height_px) {
        return InvalidArgument(FrameField(i, "image"), std::to_string(frame.image.width_px) + "x" +
                                                           std::to_string(frame.image.height_px) +
                                                           " differs from the camera's " +
                                                           std::to_string(in.width_px) + "x" +
                                                           std::to_string(in.height_px));
      }
      if (frame.image.rgb.size() != std::size_t{in.width_px} * in.height_px * 3) {
        return InvalidArgument(FrameField(i, "image"), "RGB8 buffer size does not match its size");
      }
      ++with_image;
    }
    if (frame.depth) {
      if (frame.depth->depth_m.size() !=
          std::size_t{frame.depth->width_px} * frame.depth->height_px) {
        return InvalidArgument(FrameField(i, "depth"), "buffer size does not match its size");
      }
      ++with_other;
    }
    if (!frame.features.empty()) ++with_other;
  }
  if (with_image < 2 && with_other == 0) {
    return InvalidArgument("frames",
                           "needs at least 2 frames with images, or depth or feature "
                           "points; got " +
                               std::to_string(frames.size()) + " frames");
  }
  return std::nullopt;
}

struct VerifiedPair {
  std::uint32_t a = 0, b = 0;  // indices into the image frames
  std::vector<KeypointMatch> matches;
};

// Matches one pair and keeps the matches whose two-view point passes the
// cheirality, reprojection and angle checks.
VerifiedPair MatchAndVerify(std::uint32_t a, std::uint32_t b,
                            const std::vector<FrameFeatures>& features,
                            const std::vector<PinholeView>& views, const Eigen::Matrix3d& K,
                            const std::vector<Pose>& X_WC,
                            const SparseReconstructionOptions& options,
                            const TriangulationOptions& tri) {
  VerifiedPair out{a, b, {}};
  const Eigen::Matrix3d F_BA = FundamentalFromPoses(K, X_WC[a], X_WC[b]);
  const std::vector<KeypointMatch> matches =
      MatchOrbFeatures(features[a], features[b], F_BA, options.ratio_test, options.max_epipolar_px);
  const PinholeView pair_views[2] = {views[a], views[b]};
  for (const KeypointMatch& m : matches) {
    const PixelObservation obs[2] = {{0, features[a].undistorted_px[m.a]},
                                     {1, features[b].undistorted_px[m.b]}};
    if (TriangulatePoint(pair_views, obs, tri).status == TriangulationStatus::kOk) {
      out.matches.push_back(m);
    }
  }
  return out;
}

Rgb MeanColor(const std::vector<CaptureFrame>& frames, const std::vector<std::size_t>& frame_of,
              const std::vector<FrameFeatures>& features, const std::vector<KeypointRef>& track,
              const std::vector<bool>& kept) {
  double r = 0, g = 0, b = 0;
  int n = 0;
  for (std::size_t i = 0; i < track.size(); ++i) {
    if (!kept[i]) continue;
    const ColorImage& image = frames[frame_of[track[i].frame]].image;
    const Eigen::Vector2f& px = features[track[i].frame].image_px[track[i].keypoint];
    const long x = std::clamp<long>(std::lround(px.x()), 0, long{image.width_px} - 1);
    const long y = std::clamp<long>(std::lround(px.y()), 0, long{image.height_px} - 1);
    const std::size_t k =
        (static_cast<std::size_t>(y) * image.width_px + static_cast<std::size_t>(x)) * 3;
    r += image.rgb[k];
    g += image.rgb[k + 1];
    b += image.rgb[k + 2];
    ++n;
  }
  if (n == 0) return Rgb{255, 255, 255};
  auto to8 = [n](double v) { return static_cast<std::uint8_t>(std::lround(v / n)); };
  return Rgb{to8(r), to8(g), to8(b)};
}

}  // namespace

Result<SparseReconstruction> ReconstructSparse(const std::vector<CaptureFrame>& frames,
                                               const CaptureCameraModel& camera,
                                               const SparseReconstructionOptions& options,
                                               const StopToken& stop) {
  if (MaybeError error = Validate(frames, camera, options)) return *error;
  SparseReconstruction out;

  // Image frames only; frame_of maps their index back to `frames`.
  std::vector<std::size_t> frame_of;
  std::vector<Pose> X_WC;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (CarriesImage(frames[i])) {
      frame_of.push_back(i);
      X_WC.push_back(frames[i].X_WC);
    }
  }
  const std::size_t n = frame_of.size();
  const Eigen::Matrix3d K = CameraMatrix(camera.intrinsics);
  std::vector<PinholeView> views(n);
  for (std::size_t i = 0; i < n; ++i) views[i] = PinholeView{K, X_WC[i].inverse()};
  TriangulationOptions tri;
  tri.max_reprojection_px = options.max_reprojection_px;
  tri.min_angle_deg = options.min_triangulation_angle_deg;

  // Features, one frame per task.
  if (MaybeError error = stop.Check("sfm_features")) return *error;
  StageClock clock(out.timings);
  std::vector<FrameFeatures> features(n);
  std::atomic<bool> stopped{false};
  cv::parallel_for_(cv::Range(0, static_cast<int>(n)), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      if (stopped.load() || stop.Check("sfm_features")) {
        stopped = true;
        return;
      }
      const auto f = static_cast<std::size_t>(i);
      features[f] = ExtractOrbFeatures(frames[frame_of[f]].image, camera,
                                       options.max_features_per_frame, options.max_image_side_px);
    }
  });
  if (stopped) return StoppedError(stop, "sfm_features");
  clock.Lap("sfm_features");

  // Matching between nearby frames, verified by two-view triangulation.
  if (MaybeError error = stop.Check("sfm_matching")) return *error;
  clock.Restart();
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs = SelectFramePairs(
      X_WC, FramePairOptions{options.neighbour_frames, options.max_view_angle_deg});
  std::vector<VerifiedPair> verified(pairs.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(pairs.size())), [&](const cv::Range& range) {
    for (int p = range.start; p < range.end; ++p) {
      if (stopped.load() || stop.Check("sfm_matching")) {
        stopped = true;
        return;
      }
      const auto [a, b] = pairs[static_cast<std::size_t>(p)];
      verified[static_cast<std::size_t>(p)] =
          MatchAndVerify(a, b, features, views, K, X_WC, options, tri);
    }
  });
  if (stopped) return StoppedError(stop, "sfm_matching");
  clock.Lap("sfm_matching");
  if (MaybeError error = stop.Check("sfm_tracks")) return *error;

  // Tracks: the union of the verified matches.
  clock.Restart();
  std::vector<std::size_t> keypoint_counts(n);
  for (std::size_t i = 0; i < n; ++i) keypoint_counts[i] = features[i].size();
  TrackBuilder builder(keypoint_counts);
  std::vector<bool> overlaps(n, false);
  for (const VerifiedPair& pair : verified) {
    for (const KeypointMatch& m : pair.matches) builder.AddMatch({pair.a, m.a}, {pair.b, m.b});
    if (!pair.matches.empty()) overlaps[pair.a] = overlaps[pair.b] = true;
  }
  const std::vector<std::vector<KeypointRef>> tracks =
      builder.Tracks(static_cast<std::size_t>(options.min_track_length));
  clock.Lap("sfm_tracks");
  for (std::size_t i = 0; i < n; ++i) {
    if (!overlaps[i])
      out.warnings.push_back("frame " + FrameName(frames, frame_of[i]) +
                             ": no overlap with any frame");
  }
  if (MaybeError error = stop.Check("sfm_triangulation")) return *error;

  // Each track re-triangulated from all its observations.
  clock.Restart();
  std::vector<TriangulatedPoint> points(tracks.size());
  std::vector<std::vector<bool>> kept(tracks.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(tracks.size())), [&](const cv::Range& range) {
    std::vector<PixelObservation> obs;
    for (int t = range.start; t < range.end; ++t) {
      const auto ti = static_cast<std::size_t>(t);
      obs.clear();
      for (const KeypointRef& ref : tracks[ti]) {
        obs.push_back({ref.frame, features[ref.frame].undistorted_px[ref.keypoint]});
      }
      points[ti] = TriangulateRobust(views, obs, tri,
                                     static_cast<std::size_t>(options.min_track_length), &kept[ti]);
    }
  });
  std::vector<bool> used(frames.size(), false);
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    if (points[t].status != TriangulationStatus::kOk) continue;
    std::uint32_t length = 0;
    for (std::size_t i = 0; i < tracks[t].size(); ++i) {
      if (!kept[t][i]) continue;
      ++length;
      used[frame_of[tracks[t][i].frame]] = true;
    }
    out.points_W.points.push_back(points[t].p_W.cast<float>());
    out.points_W.colors.push_back(MeanColor(frames, frame_of, features, tracks[t], kept[t]));
    out.track_length.push_back(length);
    out.reprojection_error_px.push_back(static_cast<float>(points[t].mean_reprojection_px));
  }
  out.triangulated_points = out.points_W.size();
  clock.Lap("sfm_triangulation");

  // Depth and feature points need no matching.
  if (MaybeError error = stop.Check("sfm_depth")) return *error;
  clock.Restart();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::size_t added = AppendDepthPoints(frames[i], camera, options.depth_stride_px, &out);
    out.depth_points += added;
    if (added > 0) used[i] = true;
  }
  out.feature_points = AppendFeaturePoints(frames, camera, &out);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!frames[i].features.empty()) used[i] = true;
  }
  if (out.depth_points + out.feature_points > 0) {
    clock.Lap("sfm_depth_and_feature_points");
  }
  out.frames_used = static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
  out.points_W.width = static_cast<std::uint32_t>(out.points_W.size());
  out.points_W.height = 1;
  return out;
}

}  // namespace graspd
