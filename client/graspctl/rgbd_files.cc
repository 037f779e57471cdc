#include "client/graspctl/rgbd_files.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/io/cloud_file.h"

namespace graspd::graspctl {
namespace {

namespace v1 = graspd::v1;

bool HasExtension(const std::string& path, std::initializer_list<const char*> extensions) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* e : extensions) {
    if (ext == e) return true;
  }
  return false;
}

cv::Mat Decode(const std::string& bytes) {
  try {
    return cv::imdecode(
        cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())),
        cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    return {};
  }
}

void SetRaw(const cv::Mat& m, v1::Image& out) {
  out.set_width_px(static_cast<std::uint32_t>(m.cols));
  out.set_height_px(static_cast<std::uint32_t>(m.rows));
  const cv::Mat contiguous = m.isContinuous() ? m : m.clone();
  out.set_data(reinterpret_cast<const char*>(contiguous.data),
               contiguous.total() * contiguous.elemSize());
}

Result<v1::Image> LoadDepth(const std::string& path, double depth_scale_m) {
  Result<std::string> bytes = ReadFileToString(path);
  if (!bytes.ok()) return bytes.error();
  v1::Image out;
  out.set_depth_scale_m(depth_scale_m);
  const cv::Mat m = Decode(*bytes);
  if (m.empty() || m.channels() != 1) {
    return InvalidArgument(path, "not a single-channel depth image OpenCV can read");
  }
  if (m.type() == CV_16UC1 && HasExtension(path, {"png"})) {
    out.set_encoding(v1::IMAGE_ENCODING_PNG);
    out.set_data(std::move(bytes).value());
  } else if (m.type() == CV_16UC1) {
    out.set_encoding(v1::IMAGE_ENCODING_DEPTH_U16);
    SetRaw(m, out);
  } else if (m.type() == CV_32FC1) {
    out.set_encoding(v1::IMAGE_ENCODING_DEPTH_F32);
    SetRaw(m, out);
  } else {
    return InvalidArgument(path, "depth must be 16-bit or 32-bit float");
  }
  return out;
}

Result<v1::Image> LoadColor(const std::string& path) {
  Result<std::string> bytes = ReadFileToString(path);
  if (!bytes.ok()) return bytes.error();
  v1::Image out;
  if (HasExtension(path, {"png", "jpg", "jpeg"})) {
    out.set_encoding(HasExtension(path, {"png"}) ? v1::IMAGE_ENCODING_PNG
                                                 : v1::IMAGE_ENCODING_JPEG);
    out.set_data(std::move(bytes).value());
    return out;
  }
  cv::Mat bgr;
  try {
    bgr = cv::imdecode(cv::Mat(1, static_cast<int>(bytes->size()), CV_8UC1, bytes->data()),
                       cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
  }
  if (bgr.empty()) return InvalidArgument(path, "not a colour image OpenCV can read");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  out.set_encoding(v1::IMAGE_ENCODING_RGB8);
  SetRaw(rgb, out);
  return out;
}

}  // namespace

Result<PinholeIntrinsics> ReadIntrinsicsJson(const std::string& path) {
  Result<std::string> text = ReadFileToString(path);
  if (!text.ok()) return text.error();
  try {
    const nlohmann::json j = nlohmann::json::parse(*text);
    PinholeIntrinsics k;
    k.width_px = j.at("width").get<std::uint32_t>();
    k.height_px = j.at("height").get<std::uint32_t>();
    if (j.contains("intrinsic_matrix")) {  // Open3D: column-major 3x3
      const std::vector<double> m = j.at("intrinsic_matrix").get<std::vector<double>>();
      if (m.size() != 9) return InvalidArgument(path, "intrinsic_matrix must have 9 numbers");
      k.fx_px = m[0];
      k.fy_px = m[4];
      k.cx_px = m[6];
      k.cy_px = m[7];
    } else {
      k.fx_px = j.at("fx").get<double>();
      k.fy_px = j.at("fy").get<double>();
      k.cx_px = j.at("cx").get<double>();
      k.cy_px = j.at("cy").get<double>();
    }
    return k;
  } catch (const nlohmann::json::exception& e) {
    return InvalidArgument(path, std::string("intrinsics JSON: ") + e.what());
  }
}

Result<v1::RgbdFrame> LoadRgbdFrame(const std::string& depth_path, const std::string& color_path,
                                    const std::string& intrinsics_path, double depth_scale_m) {
  v1::RgbdFrame frame;
  Result<PinholeIntrinsics> k = ReadIntrinsicsJson(intrinsics_path);
  if (!k.ok()) return k.error();
  v1::CameraIntrinsics& intrinsics = *frame.mutable_intrinsics();
  intrinsics.set_width_px(k->width_px);
  intrinsics.set_height_px(k->height_px);
  intrinsics.set_fx_px(k->fx_px);
  intrinsics.set_fy_px(k->fy_px);
  intrinsics.set_cx_px(k->cx_px);
  intrinsics.set_cy_px(k->cy_px);
  Result<v1::Image> depth = LoadDepth(depth_path, depth_scale_m);
  if (!depth.ok()) return depth.error();
  *frame.mutable_depth() = std::move(depth).value();
  frame.mutable_depth()->set_frame_id("camera");
  if (!color_path.empty()) {
    Result<v1::Image> color = LoadColor(color_path);
    if (!color.ok()) return color.error();
    *frame.mutable_color() = std::move(color).value();
  }
  return frame;
}

}  // namespace graspd::graspctl
