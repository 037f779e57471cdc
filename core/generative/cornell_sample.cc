#include "core/generative/cornell_sample.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace graspd {
namespace {

namespace fs = std::filesystem;

bool ParseNumber(std::string_view text, double* out) {
  // from_chars does not parse "NaN" in every spelling Cornell uses; handle it here.
  if (text == "NaN" || text == "nan" || text == "NAN") {
    *out = std::nan("");
    return true;
  }
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *out);
  return ec == std::errc() && ptr == end;
}

}  // namespace

PinholeIntrinsics CornellNominalIntrinsics(std::uint32_t width_px, std::uint32_t height_px) {
  return PinholeIntrinsics{
      width_px, height_px, 525.0, 525.0, 0.5 * width_px - 0.5, 0.5 * height_px - 0.5};
}

Result<std::vector<GraspRectangle>> ParseCornellRectangles(const std::string& text,
                                                           const std::string& field) {
  std::vector<Eigen::Vector2d> vertices;
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    std::istringstream words(line);  // whitespace (incl. the CR of CRLF) separates
    std::string xs, ys, extra;
    if (!(words >> xs)) continue;  // blank line
    double x = 0, y = 0;
    if (!(words >> ys) || (words >> extra) || !ParseNumber(xs, &x) || !ParseNumber(ys, &y)) {
      return InvalidArgument(field, "line " + std::to_string(line_number) + " is not 'x y'");
    }
    vertices.emplace_back(x, y);
  }
  if (vertices.size() % 4 != 0) {
    return InvalidArgument(
        field, std::to_string(vertices.size()) + " vertices is not a whole number of rectangles");
  }
  std::vector<GraspRectangle> rects;
  for (std::size_t i = 0; i < vertices.size(); i += 4) {
    GraspRectangle r;
    bool finite = true;
    for (int k = 0; k < 4; ++k) {
      r.corners_px[k] = vertices[i + k];
      finite = finite && std::isfinite(r.corners_px[k].x()) && std::isfinite(r.corners_px[k].y());
    }
    if (finite) rects.push_back(r);
  }
  return rects;
}

Result<std::vector<std::string>> ListCornellSamples(const std::string& dir) {
  std::vector<std::string> ids;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::string suffix = "cpos.txt";
    if (name.size() <= suffix.size() ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    const std::string id = name.substr(0, name.size() - suffix.size());
    const fs::path base(dir);
    if (fs::exists(base / (id + "r.png")) && fs::exists(base / (id + "d.tiff"))) ids.push_back(id);
  }
  if (ec) return Error{ErrorCode::kNotFound, "cornell.dir", "cannot list '" + dir + "'"};
  if (ids.empty())
    return Error{ErrorCode::kNotFound, "cornell.dir", "no Cornell samples in '" + dir + "'"};
  std::sort(ids.begin(), ids.end());
  return ids;
}

Result<CornellSample> LoadCornellSample(const std::string& dir, const std::string& id) {
  const fs::path base(dir);
  const std::string colour_path = (base / (id + "r.png")).string();
  const std::string depth_path = (base / (id + "d.tiff")).string();
  const std::string pos_path = (base / (id + "cpos.txt")).string();
  CornellSample s;
  s.id = id;
  cv::Mat bgr, depth;
  try {
    bgr = cv::imread(colour_path, cv::IMREAD_COLOR);
    depth = cv::imread(depth_path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    return InvalidArgument(colour_path, std::string("cannot decode: ") + e.what());
  }
  if (bgr.empty()) return InvalidArgument(colour_path, "missing or not an image");
  if (depth.empty()) return InvalidArgument(depth_path, "missing or not an image");
  if (depth.type() != CV_32FC1) return InvalidArgument(depth_path, "not single-channel float32");
  if (depth.size() != bgr.size())
    return InvalidArgument(depth_path, "size differs from the colour");
  std::ifstream pos_file(pos_path, std::ios::binary);
  if (!pos_file) return InvalidArgument(pos_path, "cannot read");
  std::ostringstream text;
  text << pos_file.rdbuf();
  Result<std::vector<GraspRectangle>> rects = ParseCornellRectangles(text.str(), pos_path);
  if (!rects.ok()) return rects.error();
  s.positives = std::move(*rects);

  const auto w = static_cast<std::uint32_t>(depth.cols), h = static_cast<std::uint32_t>(depth.rows);
  s.images.intrinsics = CornellNominalIntrinsics(w, h);
  s.images.depth.width_px = w;
  s.images.depth.height_px = h;
  // assign() rather than resize(): GCC 12 warns falsely on resize's value-initialisation.
  const cv::Mat depth_c = depth.isContinuous() ? depth : depth.clone();
  s.images.depth.depth_m.assign(depth_c.ptr<float>(), depth_c.ptr<float>() + depth_c.total());
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  if (!rgb.isContinuous()) rgb = rgb.clone();
  ColorImage colour;
  colour.width_px = w;
  colour.height_px = h;
  colour.rgb.assign(rgb.ptr<std::uint8_t>(), rgb.ptr<std::uint8_t>() + rgb.total() * 3);
  s.images.color = std::move(colour);
  return s;
}

Eigen::Vector2d MeanOfVertices(const std::vector<GraspRectangle>& rects) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  if (rects.empty()) return sum;
  for (const GraspRectangle& r : rects) {
    for (const Eigen::Vector2d& c : r.corners_px) sum += c;
  }
  return sum / (4.0 * rects.size());
}

}  // namespace graspd
