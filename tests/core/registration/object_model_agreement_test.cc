// Where ObjectModelConfig::min_agreement should lie (issue 25), measured over
// many pairs through the real ObjectModelBuilder: the agreement its
// ModelUpdate reports for views of the same content and for different content
// where the model is. Two scales:
//  - tabletop (the default config, pipeline B's use): 24 YCB layouts (each
//    object alone, 6 clusters of 3, the clusters rearranged) on a table,
//    rendered by the physics benchmark's depth camera (sim/render, its
//    structured-light noise on) from a camera orbiting each. Same content:
//    a layout's views in sequence into one builder, each displaced by a
//    random pose error the builder corrects (up to kNoiseDeg / kNoiseM).
//    Different content: a model of one layout's first view, then another
//    layout's objects standing in the same place, seen from the first
//    layout's second camera pose (with a pose error), slid onto the model by
//    the builder's search.
//  - room (the slambook2 test's config): ordered pairs of the 5 slambook2
//    ch. 5 views (same content), and the TUM, SUN and NYU frames of other
//    rooms at slambook poses onto that pose's view (different content).
// Besides the builder's agreement, each pair gets candidate measures that
// could separate what the agreement does not (Sample). Each class's
// distribution, threshold sweeps and extremes are printed; the findings are
// asserted with margins (ExpectTabletopFindings, ExpectRoomFindings). CTest
// runs a sample of the pairs (RenderedTabletop, RealRoomFrames); the whole
// measurement recorded in bench/RESULTS.md (pipeline B) is the DISABLED_
// tests: object_model_agreement_test --gtest_also_run_disabled_tests
// --gtest_filter='*AllPairs'.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/registration/icp_matcher.h"
#include "core/registration/object_model_builder.h"
#include "sim/objects/object_set.h"
#include "sim/render/depth_renderer.h"
#include "tests/core/registration/slambook_room.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::RoomConfig;
using testing::SlambookPoses;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// The separation the test asserts on each side of min_agreement.
constexpr double kRequiredMargin = 0.02;
// The proposal's threshold on the free-space consistency
// (FreeSpaceConsistency): the middle of the rooms' gap, far below the
// tabletop's same content.
constexpr double kFreeSpaceThreshold = 0.65;
// Different content merged that free space would not catch either: a pear
// where a strawberry was (two near-spheres within the 2 cm pairing).
constexpr int kAlikeMerged = 1;

// ---- distributions

struct Sample {
  std::string what;
  ModelUpdate update;
  // Candidate measures, computed here from the update's correction and the
  // model before it: the agreement seen from the model's side (of the model's
  // points near the view as the builder aligned it, the fraction on it) and
  // the two-sided agreement, the smaller of the two; and the free-space
  // consistency (FreeSpaceConsistency).
  double model_side = 0.0;
  double free_space = 0.0;
  double two_sided() const { return std::min(update.agreement, model_side); }
};

double ModelSideAgreement(const std::vector<Eigen::Vector3f>& model_before, const PointCloud& view,
                          const Pose& X_correction, double distance_m) {
  if (model_before.empty()) return 0.0;
  std::vector<Eigen::Vector3f> aligned;
  const Eigen::Isometry3f X = X_correction.cast<float>();
  for (const Eigen::Vector3f& p : view.points) {
    if (IsFinite(p)) aligned.push_back(X * p);
  }
  // The builder's own scoring with the roles swapped: the aligned view is the
  // target, (a subsample of at most 2000 of) the model's points the source.
  internal::IcpMatcher matcher(aligned, model_before, false);
  const internal::AlignmentScore score = matcher.Score(Pose::Identity(), distance_m);
  return score.nearby > 0 ? static_cast<double>(score.inliers) / static_cast<double>(score.nearby)
                          : 0.0;
}

struct Intrinsics {
  double fx_px, fy_px, cx_px, cy_px;
};

// The whole depth frame a view was cut from, as pipeline B's caller has it:
// depth in metres (CV_32F; NaN or <= 0: no return) and the camera pose the
// view was given to the builder with.
struct DepthFrame {
  cv::Mat depth_m;
  Intrinsics k;
  Pose X_WC = Pose::Identity();
};

// Visibility: of the model's points in front of the camera (moved by the
// builder's correction along with the view) that project onto a pixel with a
// return, the fraction the camera does not see past: observed depth at least
// the point's depth - tol_m. A model point the camera sees beyond (the table
// or a wall behind where it was) is no longer there. 0 when no model point
// projects.
double FreeSpaceConsistency(const std::vector<Eigen::Vector3f>& model_W, const DepthFrame& frame,
                            const Pose& X_correction, double tol_m) {
  const Eigen::Isometry3f X_CW = (X_correction * frame.X_WC).inverse().cast<float>();
  std::size_t projected = 0, seen_past = 0;
  for (const Eigen::Vector3f& p_W : model_W) {
    const Eigen::Vector3f p_C = X_CW * p_W;
    if (!(p_C.z() > 0.05f)) continue;
    const long u = std::lround(frame.k.fx_px * p_C.x() / p_C.z() + frame.k.cx_px);
    const long v = std::lround(frame.k.fy_px * p_C.y() / p_C.z() + frame.k.cy_px);
    if (u < 0 || v < 0 || u >= frame.depth_m.cols || v >= frame.depth_m.rows) continue;
    const float observed = frame.depth_m.at<float>(static_cast<int>(v), static_cast<int>(u));
    if (!(observed > 0.0f)) continue;
    ++projected;
    if (observed > p_C.z() + tol_m) ++seen_past;
  }
  return projected > 0 ? 1.0 - static_cast<double>(seen_past) / static_cast<double>(projected)
                       : 0.0;
}

// The builder's update for `view` (cut from `frame`) and the candidate
// measures against the model it had before.
Result<Sample> AddAndMeasure(ObjectModelBuilder& builder, const PointCloud& view,
                             const DepthFrame& frame, const ObjectModelConfig& config,
                             std::string what) {
  const std::vector<Eigen::Vector3f> model_before = builder.model().points;
  Result<ModelUpdate> u = builder.AddView(view);
  if (!u.ok()) return u.error();
  Sample sample{std::move(what), *u};
  sample.model_side =
      ModelSideAgreement(model_before, view, u->X_WV_correction, config.max_correspondence_m);
  sample.free_space = FreeSpaceConsistency(model_before, frame, u->X_WV_correction,
                                           0.5 * config.max_correspondence_m);
  return sample;
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double x = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(x);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (x - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

using Measure = double (*)(const Sample&);
double AgreementOf(const Sample& s) { return s.update.agreement; }
double TwoSidedOf(const Sample& s) { return s.two_sided(); }
double ModelSideOf(const Sample& s) { return s.model_side; }
double OverlapOf(const Sample& s) { return s.update.overlap; }
double FreeSpaceOf(const Sample& s) { return s.free_space; }
// Both: the agreement for a view larger than what it lands on, free space for
// one smaller than the model it is slid onto.
double BothOf(const Sample& s) { return std::min(s.update.agreement, s.free_space); }

std::string Quantiles(const std::vector<Sample>& samples, Measure measure) {
  std::vector<double> v;
  for (const Sample& s : samples) v.push_back(measure(s));
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << "min " << Quantile(v, 0.0) << ", 5% "
      << Quantile(v, 0.05) << ", 25% " << Quantile(v, 0.25) << ", median " << Quantile(v, 0.5)
      << ", 75% " << Quantile(v, 0.75) << ", 95% " << Quantile(v, 0.95) << ", max "
      << Quantile(v, 1.0);
  return out.str();
}

void PrintDistribution(const std::string& title, const std::vector<Sample>& samples) {
  std::cout << title << ": " << samples.size() << " pairs\n";
  if (samples.empty()) return;
  int counts[4] = {0, 0, 0, 0};
  for (const Sample& s : samples) ++counts[static_cast<int>(s.update.status)];
  std::cout << "  agreement  " << Quantiles(samples, AgreementOf) << "\n"
            << "  overlap    " << Quantiles(samples, OverlapOf) << "\n"
            << "  model side " << Quantiles(samples, ModelSideOf) << "\n"
            << "  two-sided  " << Quantiles(samples, TwoSidedOf) << "\n"
            << "  free space " << Quantiles(samples, FreeSpaceOf) << "\n"
            << "  both       " << Quantiles(samples, BothOf) << "\n"
            << "  verdicts: " << counts[1] << " accepted, " << counts[2] << " rejected, "
            << counts[3] << " restarted\n";
}

// For thresholds from 0.5 to 0.95: how many same-content pairs fall below
// and how many different-content pairs reach it, by `measure`.
void PrintSweep(const std::string& title, const std::vector<Sample>& same,
                const std::vector<Sample>& different, Measure measure) {
  std::cout << title << " threshold: same below / different at or above";
  for (int i = 10; i <= 19; ++i) {
    const double t = 0.05 * i;
    const auto below =
        std::count_if(same.begin(), same.end(), [&](const Sample& s) { return measure(s) < t; });
    const auto above = std::count_if(different.begin(), different.end(),
                                     [&](const Sample& s) { return measure(s) >= t; });
    std::cout << (i == 10 ? " " : ", ") << t << ": " << below << "/" << same.size() << " " << above
              << "/" << different.size();
  }
  std::cout << "\n";
}

// The lowest same-content and highest different-content pairs by `measure`,
// and the margins about `threshold`.
struct Extremes {
  double lowest_same = 1.0, highest_different = 0.0;
};
Extremes PrintExtremes(const std::string& title, std::vector<Sample> same,
                       std::vector<Sample> different, Measure measure, double threshold) {
  const auto by = [measure](const Sample& a, const Sample& b) { return measure(a) < measure(b); };
  std::sort(same.begin(), same.end(), by);
  std::sort(different.rbegin(), different.rend(), by);
  Extremes e;
  if (!same.empty()) e.lowest_same = measure(same.front());
  if (!different.empty()) e.highest_different = measure(different.front());
  std::cout << title << ": lowest same " << e.lowest_same << ", highest different "
            << e.highest_different << "; about " << threshold << ": margin "
            << e.lowest_same - threshold << " above, " << threshold - e.highest_different
            << " below\n";
  for (std::size_t i = 0; i < std::min<std::size_t>(4, same.size()); ++i) {
    std::cout << "  same, low:       " << same[i].what << ": " << measure(same[i]) << " (overlap "
              << same[i].update.overlap << ", " << ViewStatusName(same[i].update.status) << ")\n";
  }
  for (std::size_t i = 0; i < std::min<std::size_t>(4, different.size()); ++i) {
    std::cout << "  different, high: " << different[i].what << ": " << measure(different[i])
              << " (overlap " << different[i].update.overlap << ", "
              << ViewStatusName(different[i].update.status) << ") " << different[i].update.reason
              << "\n";
  }
  return e;
}

void Report(const std::string& scale, const std::vector<Sample>& same,
            const std::vector<Sample>& different, const ObjectModelConfig& config,
            bool print_different = true) {
  PrintDistribution(scale + " same content", same);
  if (print_different) PrintDistribution(scale + " different content", different);
  PrintSweep(scale + " agreement", same, different, AgreementOf);
  PrintSweep(scale + " two-sided", same, different, TwoSidedOf);
  PrintSweep(scale + " free space", same, different, FreeSpaceOf);
  PrintSweep(scale + " both", same, different, BothOf);
  PrintExtremes(scale + " agreement", same, different, AgreementOf, config.min_agreement);
  PrintExtremes(scale + " free space", same, different, FreeSpaceOf, kFreeSpaceThreshold);
  PrintExtremes(scale + " both", same, different, BothOf, kFreeSpaceThreshold);
  for (const Sample& v : same) {
    if (v.update.status == ViewStatus::kAccepted) continue;
    std::cout << "  same content not merged: " << v.what << ": " << ViewStatusName(v.update.status)
              << ", " << v.update.reason << "\n";
  }
  for (const Sample& d : different) {
    if (d.update.status != ViewStatus::kAccepted) continue;
    std::cout << "  different content merged: " << d.what << ": agreement " << d.update.agreement
              << ", overlap " << d.update.overlap << ", correction " << d.update.rotation_deg
              << " deg / " << d.update.translation_m << " m, free space " << d.free_space << "\n";
  }
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// ---- tabletop: rendered YCB layouts

constexpr int kClusters = 6;          // layouts of 3 objects (and as many rearranged)
constexpr int kViewsPerLayout = 5;    // camera positions along the orbit
constexpr double kStepDeg = 15.0;     // orbit step between consecutive views
constexpr double kNoiseDeg = 3.0;     // pose error of each view: rotation up to this
constexpr double kNoiseM = 0.02;      // and translation up to this
constexpr double kClusterR_m = 0.13;  // a cluster's objects on a circle of this radius

struct Placement {
  int object = 0;  // index into the object set
  double x_m = 0.0, y_m = 0.0, yaw_deg = 0.0;
};

struct Layout {
  std::string name;
  std::vector<Placement> objects;
  std::vector<Eigen::Isometry3d> cameras;  // X_WC along its orbit
};

Eigen::Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = n(rng);
  return v.normalized();
}

std::vector<Eigen::Isometry3d> Orbit(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> distance(0.55, 0.75), polar(25.0, 45.0), azimuth(0, 360);
  const double d = distance(rng), theta = polar(rng) * kDeg, phi0 = azimuth(rng);
  const double direction = std::bernoulli_distribution(0.5)(rng) ? 1.0 : -1.0;
  const Eigen::Vector3d target(0.0, 0.0, 0.05);
  std::vector<Eigen::Isometry3d> cameras;
  for (int k = 0; k < kViewsPerLayout; ++k) {
    const double phi = (phi0 + direction * kStepDeg * k) * kDeg;
    const Eigen::Vector3d eye =
        target + d * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                     std::sin(theta) * std::sin(phi), std::cos(theta));
    cameras.push_back(sim::LookAt(eye, target));
  }
  return cameras;
}

// Every object alone at the table's centre, then kClusters clusters of 3
// different objects, then each cluster rearranged (its objects moved one
// place round the circle, new yaws).
std::vector<Layout> Layouts(const std::vector<sim::ObjectModel>& objects, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> yaw(0.0, 360.0);
  std::vector<Layout> layouts;
  const int n = static_cast<int>(objects.size());
  for (int i = 0; i < n; ++i) {
    layouts.push_back({objects[i].name, {{i, 0.0, 0.0, yaw(rng)}}, Orbit(rng)});
  }
  std::vector<Layout> clusters;
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  for (int c = 0; c < kClusters; ++c) {
    std::shuffle(order.begin(), order.end(), rng);
    const double a0 = yaw(rng);
    Layout cluster{"cluster" + std::to_string(c), {}, Orbit(rng)};
    for (int j = 0; j < 3; ++j) {
      const double a = (a0 + 120.0 * j) * kDeg;
      cluster.objects.push_back(
          {order[j], kClusterR_m * std::cos(a), kClusterR_m * std::sin(a), yaw(rng)});
    }
    clusters.push_back(cluster);
  }
  for (const Layout& cluster : clusters) layouts.push_back(cluster);
  for (const Layout& cluster : clusters) {
    Layout moved{cluster.name + "-rearranged", cluster.objects, Orbit(rng)};
    for (int j = 0; j < 3; ++j) {
      moved.objects[j].object = cluster.objects[(j + 1) % 3].object;
      moved.objects[j].yaw_deg = yaw(rng);
    }
    layouts.push_back(moved);
  }
  return layouts;
}

// The renderer with a 1x1 m table (body 0) and every object (body i + 1), hidden.
class TabletopCamera {
 public:
  explicit TabletopCamera(const std::vector<sim::ObjectModel>& objects) : objects_(objects) {
    sim::RenderMesh table;
    table.mesh.vertices = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}};
    table.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    renderer_.AddBody(std::move(table));
    for (const sim::ObjectModel& object : objects) {
      renderer_.SetVisible(renderer_.AddBody(object.visual), false);
    }
  }

  // Shows `layout`'s objects upright (their files' +z up, base on the table).
  void Show(const Layout& layout) {
    for (std::size_t i = 0; i < objects_.size(); ++i) {
      renderer_.SetVisible(static_cast<int>(i) + 1, false);
    }
    for (const Placement& p : layout.objects) {
      const sim::ObjectModel& o = objects_[p.object];
      const Eigen::Vector3d centre = 0.5 * (o.bounds_min_O + o.bounds_max_O);
      const Eigen::Isometry3d X_WO =
          Eigen::Translation3d(p.x_m, p.y_m, 0.0) *
          Eigen::AngleAxisd(p.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::Translation3d(-centre.x(), -centre.y(), -o.bounds_min_O.z());
      renderer_.SetPose(p.object + 1, X_WO);
      renderer_.SetVisible(p.object + 1, true);
    }
  }

  // The objects' points (not the table's, nor within 1 cm of it: the
  // pipeline's support clearance) in W, as pipeline B's segmentation leaves
  // them, and the whole frame's depth.
  struct View {
    PointCloud points_W;
    DepthFrame frame;
  };
  View ObjectView(const Eigen::Isometry3d& X_WC, std::uint64_t seed) const {
    const auto start = std::chrono::steady_clock::now();
    const sim::RenderedFrame frame = renderer_.Render(camera_, X_WC, noise_, seed, 2);
    render_s_ += SecondsSince(start);
    View out;
    out.frame.depth_m = cv::Mat(frame.height_px, frame.width_px, CV_32F);
    out.frame.k = {camera_.fx_px, camera_.fy_px, camera_.cx_px, camera_.cy_px};
    out.frame.X_WC = X_WC;
    std::vector<Eigen::Vector3f> points_W;
    const Eigen::Isometry3f X = X_WC.cast<float>();
    for (int v = 0; v < frame.height_px; ++v) {
      for (int u = 0; u < frame.width_px; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * frame.width_px + u;
        const float z = frame.depth_m[i];
        out.frame.depth_m.at<float>(v, u) = z;
        if (frame.body_id[i] <= 0 || !std::isfinite(z)) continue;
        const Eigen::Vector3f p_C(static_cast<float>((u - camera_.cx_px) / camera_.fx_px) * z,
                                  static_cast<float>((v - camera_.cy_px) / camera_.fy_px) * z, z);
        const Eigen::Vector3f p_W = X * p_C;
        if (p_W.z() > 0.01f) points_W.push_back(p_W);
      }
    }
    out.points_W = PointCloud::Unorganized(std::move(points_W), "W");
    return out;
  }

  double render_s() const { return render_s_; }

 private:
  mutable double render_s_ = 0.0;
  const std::vector<sim::ObjectModel>& objects_;
  sim::DepthRenderer renderer_;
  sim::PinholeCamera camera_;    // 640x480, f = 540 px
  sim::SensorNoiseModel noise_;  // the benchmark's structured-light sensor
};

// `view` displaced by a random pose error about its centroid: a rotation of
// up to kNoiseDeg about a random axis and a shift of up to kNoiseM (within
// the default max_rotation_deg / max_translation_m the builder corrects). The
// frame's camera pose takes the same error.
TabletopCamera::View WithPoseError(TabletopCamera::View view, std::mt19937_64& rng) {
  // One draw per statement: the order of a call's arguments is unspecified.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double angle_rad = kNoiseDeg * kDeg * unit(rng);
  const Eigen::Vector3d axis = RandomUnit(rng);
  const double shift_m = kNoiseM * unit(rng);
  const Eigen::Vector3d direction = RandomUnit(rng);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& p : view.points_W.points) c += p.cast<double>();
  c /= static_cast<double>(view.points_W.size());
  const Pose E = Eigen::Translation3d(c + shift_m * direction) *
                 Eigen::AngleAxisd(angle_rad, axis) * Eigen::Translation3d(-c);
  const Eigen::Isometry3f Ef = E.cast<float>();
  for (Eigen::Vector3f& p : view.points_W.points) p = Ef * p;
  view.frame.X_WC = E * view.frame.X_WC;
  return view;
}

// What one run covers: the first `views` views of every layout in sequence
// (same content) and, for each layout's model, `partners` other layouts
// where it stands (different content; 0 = every other layout).
struct TabletopRun {
  int views = kViewsPerLayout;
  int partners = 0;
};

// The layout pairs (model s, content t) a run measures: t = s + 1, s + 6,
// s + 11, ... (mod the layout count), so a sample mixes singles and clusters.
std::vector<std::pair<std::size_t, std::size_t>> PartnerPairs(std::size_t layouts, int partners) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t s = 0; s < layouts; ++s) {
    const std::size_t n = partners == 0 ? layouts - 1 : static_cast<std::size_t>(partners);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t offset = partners == 0 ? 1 + k : 1 + (5 * k) % (layouts - 1);
      pairs.emplace_back(s, (s + offset) % layouts);
    }
  }
  // Grouped by content layout: the renderer shows each layout once.
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const auto& a, const auto& b) { return a.second < b.second; });
  return pairs;
}

void MeasureTabletop(const TabletopRun& run, std::vector<Sample>& same,
                     std::vector<Sample>& different) {
  const auto ycb = testing::DataPath("meshes/ycb");
  GRASPD_REQUIRE_DATA(ycb / "YcbTomatoSoupCan" / "model.urdf");
  const auto start = std::chrono::steady_clock::now();
  Result<std::vector<sim::ObjectModel>> objects = sim::LoadObjectSet(ycb.string());
  ASSERT_TRUE(objects.ok()) << objects.error().ToString();
  ASSERT_GE(objects->size(), 4u);
  std::mt19937_64 rng(25);
  const std::vector<Layout> layouts = Layouts(*objects, rng);
  TabletopCamera camera(*objects);
  const ObjectModelConfig config;  // the defaults under test
  std::uint64_t seed = 1;

  // Same content: each layout's views in sequence into one builder.
  std::vector<PointCloud> first_views;
  for (const Layout& layout : layouts) {
    camera.Show(layout);
    ObjectModelBuilder builder(config);
    for (int k = 0; k < run.views; ++k) {
      TabletopCamera::View view = camera.ObjectView(layout.cameras[k], seed++);
      ASSERT_GT(view.points_W.size(), 500u) << layout.name << " view " << k;
      if (k == 0) {
        first_views.push_back(view.points_W);
        ASSERT_TRUE(builder.AddView(view.points_W).ok());
        continue;
      }
      view = WithPoseError(std::move(view), rng);
      Result<Sample> sample = AddAndMeasure(builder, view.points_W, view.frame, config,
                                            layout.name + " view " + std::to_string(k));
      ASSERT_TRUE(sample.ok()) << sample.error().ToString();
      same.push_back(*std::move(sample));
    }
  }
  const double same_s = SecondsSince(start);

  // Different content: layout t where layout s's model is, from s's second camera pose.
  std::size_t shown = layouts.size();
  for (const auto& [s, t] : PartnerPairs(layouts.size(), run.partners)) {
    if (shown != t) camera.Show(layouts[t]);
    shown = t;
    ObjectModelBuilder builder(config);
    ASSERT_TRUE(builder.AddView(first_views[s]).ok());
    const TabletopCamera::View view =
        WithPoseError(camera.ObjectView(layouts[s].cameras[1], seed++), rng);
    Result<Sample> sample = AddAndMeasure(builder, view.points_W, view.frame, config,
                                          layouts[t].name + " onto " + layouts[s].name);
    ASSERT_TRUE(sample.ok()) << sample.error().ToString();
    different.push_back(*std::move(sample));
  }
  std::cout << layouts.size() << " layouts; same content " << same_s << " s, different content "
            << SecondsSince(start) - same_s << " s, of which rendering " << camera.render_s()
            << " s\n";
  Report("tabletop", same, different, config);
}

// What the tabletop measurement shows, asserted: same content from a moving
// camera agrees above min_agreement, and passes the free-space threshold,
// with a margin; different content is not separated by the agreement (so
// nothing about its agreement is asserted), and of the pairs the builder
// merged, free space would have caught all but kAlikeMerged.
void ExpectTabletopFindings(const std::vector<Sample>& same, const std::vector<Sample>& different,
                            const ObjectModelConfig& config) {
  ASSERT_FALSE(same.empty());
  ASSERT_FALSE(different.empty());
  for (const Sample& s : same) {
    EXPECT_GE(s.update.agreement, config.min_agreement + kRequiredMargin)
        << s.what << ": same content, overlap " << s.update.overlap << ", "
        << ViewStatusName(s.update.status) << " " << s.update.reason;
    EXPECT_GE(s.free_space, kFreeSpaceThreshold + kRequiredMargin) << s.what << ": same content";
  }
  int merged_and_free = 0;
  for (const Sample& d : different) {
    if (d.update.status == ViewStatus::kAccepted && d.free_space >= kFreeSpaceThreshold) {
      ++merged_and_free;
      std::cout << "  merged, and free space would pass it: " << d.what << "\n";
    }
  }
  EXPECT_LE(merged_and_free, kAlikeMerged);
}

// The sample CTest runs (about 10 s): 2 views after the first of every layout,
// one other layout onto each.
TEST(ObjectModelAgreementTest, RenderedTabletop) {
  std::vector<Sample> same, different;
  MeasureTabletop({3, 1}, same, different);
  if (IsSkipped() || HasFatalFailure()) return;
  ExpectTabletopFindings(same, different, ObjectModelConfig{});
}

// The whole measurement (bench/RESULTS.md): every view of every layout, every
// ordered pair of layouts. Minutes; run it with --gtest_also_run_disabled_tests.
TEST(ObjectModelAgreementTest, DISABLED_RenderedTabletopAllPairs) {
  std::vector<Sample> same, different;
  MeasureTabletop({}, same, different);
  if (IsSkipped() || HasFatalFailure()) return;
  ExpectTabletopFindings(same, different, ObjectModelConfig{});
}

// ---- room scale: real frames

// Depth in metres (CV_32F; 0 or non-finite = none) as a world-frame cloud:
// every 2nd pixel closer than 3 m, back-projected with `k`, moved by X_WC (as
// the slambook2 test builds its views).
PointCloud MetricDepthView(const DepthFrame& frame) {
  const cv::Mat& depth_m = frame.depth_m;
  const Intrinsics& k = frame.k;
  const Pose& X_WC = frame.X_WC;
  std::vector<Eigen::Vector3f> points_W;
  const Eigen::Isometry3f X = X_WC.cast<float>();
  for (int v = 0; v < depth_m.rows; v += 2) {
    for (int u = 0; u < depth_m.cols; u += 2) {
      const float z = depth_m.at<float>(v, u);
      if (!(z > 0.0f && z < 3.0f)) continue;
      const Eigen::Vector3f p_C(static_cast<float>((u - k.cx_px) / k.fx_px) * z,
                                static_cast<float>((v - k.cy_px) / k.fy_px) * z, z);
      points_W.push_back(X * p_C);
    }
  }
  return PointCloud::Unorganized(std::move(points_W), "W");
}

cv::Mat ScaledDepth(const cv::Mat& raw, double scale_m) {
  cv::Mat depth_m;
  raw.convertTo(depth_m, CV_32F, scale_m);
  return depth_m;
}

// SUN RGB-D: bit-rotated millimetres (data README).
cv::Mat SunDepth(const cv::Mat& raw) {
  cv::Mat depth_m(raw.size(), CV_32F);
  for (int v = 0; v < raw.rows; ++v) {
    for (int u = 0; u < raw.cols; ++u) {
      const std::uint16_t d = raw.at<std::uint16_t>(v, u);
      const auto mm = static_cast<std::uint16_t>((d >> 3) | (d << 13));
      depth_m.at<float>(v, u) = 0.001f * static_cast<float>(mm);
    }
  }
  return depth_m;
}

// NYU v2 raw: Kinect disparity, depth = 351.3 / (1092.5 - d) m (data README).
cv::Mat NyuDepth(const cv::Mat& raw) {
  cv::Mat depth_m(raw.size(), CV_32F);
  for (int v = 0; v < raw.rows; ++v) {
    for (int u = 0; u < raw.cols; ++u) {
      const double d = raw.at<std::uint16_t>(v, u);
      depth_m.at<float>(v, u) = d < 1090.0 ? static_cast<float>(351.3 / (1092.5 - d)) : 0.0f;
    }
  }
  return depth_m;
}

std::string Line(const std::string& what, const ModelUpdate& u) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << "  " << what << ": agreement " << u.agreement
      << ", overlap " << u.overlap << ", fitness " << u.fitness_m << " m, "
      << ViewStatusName(u.status);
  return out.str();
}

// What one run covers: slambook view pairs (consecutive ones both ways, or
// every ordered pair) and the other rooms' frames at `other_poses` of the
// slambook poses (1, 3, 5 or all five).
struct RoomRun {
  bool all_pairs = true;
  int other_poses = 5;
};

void MeasureRoom(const RoomRun& run, std::vector<Sample>& same, std::vector<Sample>& different) {
  const auto slambook = testing::DataPath("rgbd/slambook2_ch5");
  const auto open3d = testing::DataPath("rgbd/open3d");
  for (int i = 1; i <= 5; ++i) {
    GRASPD_REQUIRE_DATA(slambook / "depth" / (std::to_string(i) + ".pgm"));
  }
  GRASPD_REQUIRE_DATA(slambook / "pose.txt");
  GRASPD_REQUIRE_DATA(open3d / "TUM_depth.png");
  GRASPD_REQUIRE_DATA(open3d / "SUN_depth.png");
  GRASPD_REQUIRE_DATA(open3d / "NYU_depth.pgm");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Pose> poses = SlambookPoses();
  ASSERT_EQ(poses.size(), 5u);
  const Intrinsics slambook_k{518.0, 519.0, 325.5, 253.5};
  std::vector<DepthFrame> frames;
  std::vector<PointCloud> views;
  for (int i = 0; i < 5; ++i) {
    const cv::Mat raw = cv::imread((slambook / "depth" / (std::to_string(i + 1) + ".pgm")).string(),
                                   cv::IMREAD_UNCHANGED);
    ASSERT_EQ(raw.type(), CV_16UC1);
    frames.push_back({ScaledDepth(raw, 0.001), slambook_k, poses[i]});
    views.push_back(MetricDepthView(frames.back()));
    ASSERT_GT(views.back().size(), 1000u);
  }
  struct Other {
    std::string name;
    cv::Mat depth_m;
    Intrinsics k;
  };
  const auto read = [&](const char* file) {
    return cv::imread((open3d / file).string(), cv::IMREAD_UNCHANGED);
  };
  const Intrinsics primesense{525.0, 525.0, 319.5, 239.5};
  const std::vector<Other> others = {
      {"TUM office", ScaledDepth(read("TUM_depth.png"), 1.0 / 5000.0), primesense},
      {"SUN corridor", SunDepth(read("SUN_depth.png")), primesense},
      {"NYU room", NyuDepth(read("NYU_depth.pgm")), Intrinsics{518.86, 519.47, 325.58, 253.74}}};

  const ObjectModelConfig config = RoomConfig();
  const auto add = [&](std::vector<Sample>& into, const PointCloud& model, const DepthFrame& frame,
                       std::string what) {
    ObjectModelBuilder builder(config);
    ASSERT_TRUE(builder.AddView(model).ok());
    const PointCloud view = MetricDepthView(frame);
    ASSERT_GT(view.size(), 1000u) << what;
    Result<Sample> sample = AddAndMeasure(builder, view, frame, config, std::move(what));
    ASSERT_TRUE(sample.ok()) << sample.error().ToString();
    std::cout << Line(sample->what, sample->update) << std::setprecision(3) << ", model side "
              << sample->model_side << ", free space " << sample->free_space << "\n";
    into.push_back(*std::move(sample));
  };
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      if (i == j || (!run.all_pairs && std::abs(i - j) != 1)) continue;
      add(same, views[i], frames[j],
          "slambook view " + std::to_string(j + 1) + " onto view " + std::to_string(i + 1));
    }
  }
  const double same_s = SecondsSince(start);
  const int pose_step = run.other_poses >= 5 ? 1 : 4 / std::max(1, run.other_poses - 1);
  for (const Other& other : others) {
    ASSERT_EQ(other.depth_m.type(), CV_32F) << other.name;
    for (int i = 0; i < 5; i += pose_step) {
      add(different, views[i], {other.depth_m, other.k, poses[i]},
          other.name + " onto slambook view " + std::to_string(i + 1));
    }
  }
  std::cout << "same content " << same_s << " s, different content " << SecondsSince(start) - same_s
            << " s\n";
  Report("room", same, different, config);
  std::vector<Sample> overlapping;
  for (const Sample& sample : same) {
    if (sample.update.overlap >= config.min_overlap) overlapping.push_back(sample);
  }
  Report("room (same content overlapping >= min_overlap)", overlapping, different, config, false);
}

// What the room measurement shows, asserted: views that share at least
// min_overlap of their points agree above min_agreement and pass the
// free-space threshold; other rooms stay below min_agreement wherever the
// agreement decides (their best fit within the correction limits) and below
// the free-space threshold everywhere, and none is merged; all with a margin.
void ExpectRoomFindings(const std::vector<Sample>& same, const std::vector<Sample>& different,
                        const ObjectModelConfig& config) {
  ASSERT_FALSE(same.empty());
  ASSERT_FALSE(different.empty());
  int overlapping = 0;
  for (const Sample& s : same) {
    if (s.update.overlap < config.min_overlap) continue;
    ++overlapping;
    EXPECT_GE(s.update.agreement, config.min_agreement + kRequiredMargin) << s.what;
    EXPECT_GE(s.free_space, kFreeSpaceThreshold + kRequiredMargin) << s.what;
  }
  EXPECT_GE(overlapping, 4);
  for (const Sample& d : different) {
    EXPECT_NE(d.update.status, ViewStatus::kAccepted) << d.what;
    EXPECT_LE(d.free_space, kFreeSpaceThreshold - kRequiredMargin) << d.what;
    const bool correction_decides = d.update.rotation_deg > config.max_rotation_deg ||
                                    d.update.translation_m > config.max_translation_m;
    if (correction_decides) continue;
    EXPECT_LE(d.update.agreement, config.min_agreement - kRequiredMargin)
        << d.what << ": overlap " << d.update.overlap << ", " << d.update.reason;
  }
}

// The sample CTest runs (about 8 s): consecutive slambook views both ways,
// the other rooms at slambook poses 1, 3 and 5.
TEST(ObjectModelAgreementTest, RealRoomFrames) {
  std::vector<Sample> same, different;
  MeasureRoom({false, 3}, same, different);
  if (IsSkipped() || HasFatalFailure()) return;
  ExpectRoomFindings(same, different, RoomConfig());
}

TEST(ObjectModelAgreementTest, DISABLED_RealRoomFramesAllPairs) {
  std::vector<Sample> same, different;
  MeasureRoom({}, same, different);
  if (IsSkipped() || HasFatalFailure()) return;
  ExpectRoomFindings(same, different, RoomConfig());
}

}  // namespace
}  // namespace graspd
