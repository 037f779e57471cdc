#include "client/graspctl/demo_outputs.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/cloud/point_cloud.h"
#include "core/io/cloud_file.h"

namespace graspd::graspctl {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::vector<Eigen::Vector3f> ModelPoints(const v1::PackedPointCloud& cloud) {
  std::vector<Eigen::Vector3f> points(static_cast<std::size_t>(cloud.width()) * cloud.height());
  if (cloud.point_step_bytes() < 12 ||
      cloud.data().size() < points.size() * cloud.point_step_bytes()) {
    return {};
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    float xyz[3];
    std::memcpy(xyz, cloud.data().data() + i * cloud.point_step_bytes(), sizeof(xyz));
    points[i] = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]);
  }
  return points;
}

std::uint8_t At(const std::string& equalized, std::size_t i) {
  return i < equalized.size() ? static_cast<std::uint8_t>(equalized[i]) : 0;
}

MaybeError WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream file(path, std::ios::binary);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!file) return InvalidArgument(path, "cannot write");
  return std::nullopt;
}

MaybeError WriteMapPly(const std::string& path, const std::vector<Eigen::Vector3f>& points,
                       const std::string& equalized, const std::string& frame) {
  PointCloud cloud = PointCloud::Unorganized(points, frame);
  cloud.colors.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) cloud.colors[i] = Rgb{At(equalized, i), 0, 0};
  return WriteBytes(path, WritePly(cloud, PlyEncoding::kBinaryLittleEndian));
}

void DrawPanel(cv::Mat panel, const std::vector<Eigen::Vector3f>& points,
               const std::string& equalized, const std::string& title) {
  panel.setTo(cv::Scalar(255, 255, 255));
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
  for (const Eigen::Vector3f& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // View along the thinnest axis; the other two span the panel.
  const Eigen::Vector3f extent = hi - lo;
  std::array<int, 3> axes = {0, 1, 2};
  std::sort(axes.begin(), axes.end(), [&](int a, int b) { return extent[a] > extent[b]; });
  const float scale = 0.9f * static_cast<float>(panel.cols) / std::max(extent[axes[0]], 1e-6f);
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return points[a][axes[2]] < points[b][axes[2]]; });
  for (std::size_t i : order) {
    const float u = (points[i][axes[0]] - lo[axes[0]]) * scale + 0.05f * panel.cols;
    const float v = (hi[axes[1]] - points[i][axes[1]]) * scale + 0.05f * panel.rows;
    const std::uint8_t e = At(equalized, i);
    const cv::Scalar colour =
        e > 0 ? cv::Scalar(0, 0, 80 + e * 175.0 / 255) : cv::Scalar(190, 190, 190);
    cv::circle(panel, cv::Point(static_cast<int>(u), static_cast<int>(v)), 2, colour, cv::FILLED);
  }
  cv::putText(panel, title, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0));
}

json PoseJson(double t, const v1::Pose& pose) {
  const v1::Vector3& p = pose.position();
  const v1::Quaternion& q = pose.orientation();
  return {{"t_s", t},
          {"position", {p.x(), p.y(), p.z()}},
          {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
}

}  // namespace

Result<std::string> WriteDemoOutputs(const v1::DemonstrationResult& result,
                                     const std::string& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir)) return InvalidArgument(out_dir, "cannot create the folder");
  json summary = {{"frames_processed", result.frames_processed()},
                  {"frame_id", result.frame_id()},
                  {"out_dir", out_dir},
                  {"parts", json::array()}};
  json trajectories = {
      {"frame_id", result.frame_id()}, {"parts", json::object()}, {"fingertips", json::object()}};
  for (const v1::PartMaps& part : result.parts()) {
    const std::vector<Eigen::Vector3f> points = ModelPoints(part.model_points());
    const std::string base = (fs::path(out_dir) / part.part_name()).string();
    const std::string grasp_ply = base + "_grasp.ply", contact_ply = base + "_contact.ply";
    const std::string png = base + "_maps.png";
    if (MaybeError e = WriteMapPly(grasp_ply, points, part.grasp_equalized(), part.part_name()))
      return *e;
    if (MaybeError e =
            WriteMapPly(contact_ply, points, part.contact_equalized(), part.part_name())) {
      return *e;
    }
    cv::Mat image(400, 800, CV_8UC3);
    DrawPanel(image(cv::Rect(0, 0, 400, 400)), points, part.grasp_equalized(),
              part.part_name() + ": grasp");
    DrawPanel(image(cv::Rect(400, 0, 400, 400)), points, part.contact_equalized(),
              part.part_name() + ": contact");
    if (!cv::imwrite(png, image)) return InvalidArgument(png, "cannot write");
    auto touched = [](const auto& counts) {
      return std::count_if(counts.begin(), counts.end(), [](float v) { return v > 0; });
    };
    auto max_of = [](const auto& counts) {
      return counts.empty() ? 0.0f : *std::max_element(counts.begin(), counts.end());
    };
    json fingers = json::array();
    for (const v1::FingerGraspSummary& f : part.finger_summaries()) {
      fingers.push_back({{"finger", f.finger_name()},
                         {"points_touched", f.points_touched()},
                         {"area_m2", f.area_m2()}});
    }
    summary["parts"].push_back(
        {{"name", part.part_name()},
         {"model_points", points.size()},
         {"frames_seen", part.frames_seen()},
         {"frames_missed", part.frames_missed()},
         {"grasp_points", touched(part.grasp_counts())},
         {"contact_points", touched(part.contact_counts())},
         {"grasp_count_max", max_of(part.grasp_counts())},
         {"contact_count_max", max_of(part.contact_counts())},
         {"fingers", fingers},
         {"files", {{"grasp_ply", grasp_ply}, {"contact_ply", contact_ply}, {"png", png}}}});
    json track = json::array();
    for (const v1::TimedPose& pose : part.trajectory())
      track.push_back(PoseJson(pose.timestamp_s(), pose.pose()));
    trajectories["parts"][part.part_name()] = track;
  }
  for (const v1::FingertipTrajectory& finger : result.fingertips()) {
    json track = json::array();
    for (const v1::TimedPosition& p : finger.positions()) {
      const v1::Vector3& v = p.position_m();
      track.push_back({{"t_s", p.timestamp_s()}, {"position", {v.x(), v.y(), v.z()}}});
    }
    trajectories["fingertips"][finger.finger_name()] = track;
  }
  const std::string trajectories_path = (fs::path(out_dir) / "trajectories.json").string();
  if (MaybeError e = WriteBytes(trajectories_path, trajectories.dump(1) + "\n")) return *e;
  summary["trajectories"] = trajectories_path;
  return summary.dump();
}

std::string DemoSummaryText(const std::string& summary_json) {
  const json s = json::parse(summary_json);
  std::string text = "frames processed: " + std::to_string(s["frames_processed"].get<int>()) + "\n";
  for (const json& part : s["parts"]) {
    text += part["name"].get<std::string>() + ": " +
            std::to_string(part["grasp_points"].get<int>()) + " grasp points, " +
            std::to_string(part["contact_points"].get<int>()) + " contact points of " +
            std::to_string(part["model_points"].get<int>()) + "; seen in " +
            std::to_string(part["frames_seen"].get<int>()) + " frames\n";
  }
  text += "wrote " + s["out_dir"].get<std::string>() + "\n";
  return text;
}

}  // namespace graspd::graspctl
