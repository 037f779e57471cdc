#include "sim/objects/visual_obj.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/objects/file_bytes.h"

namespace graspd::sim {
namespace {

struct Material {
  std::optional<Eigen::Vector3f> kd;
  std::string map_kd;
};

// The first material of an .mtl (the YCB visual meshes use one).
Material ReadMtl(const std::string& path) {
  Material m;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (key == "Kd" && !m.kd) {
      float r = 0, g = 0, b = 0;
      if (s >> r >> g >> b && std::isfinite(r) && std::isfinite(g) && std::isfinite(b)) {
        m.kd = Eigen::Vector3f(r, g, b).cwiseMax(0.f).cwiseMin(1.f);
      }
    } else if (key == "map_Kd" && m.map_kd.empty()) {
      std::getline(s >> std::ws, m.map_kd);
    }
  }
  return m;
}

std::shared_ptr<const Texture> ReadTexture(const std::string& path) {
  // The upstream .mtl files name a texture_map.png that only some folders carry.
  if (!std::filesystem::exists(path)) return nullptr;
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) return nullptr;
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  auto texture = std::make_shared<Texture>();
  texture->width_px = rgb.cols;
  texture->height_px = rgb.rows;
  texture->rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  return texture;
}

// Per-corner uv in the order core/mesh's OBJ reader emits triangles (fan triangulation of each
// face, dropping none for the YCB meshes; a face whose triangle count differs aborts the uv).
bool ReadCornerUv(std::string_view text, const TriangleMesh& mesh,
                  std::vector<Eigen::Vector2f>& out) {
  std::vector<Eigen::Vector2f> vt;
  std::vector<int> face_v, face_t;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    if (line.rfind("vt ", 0) == 0) {
      std::istringstream s{std::string(line.substr(3))};
      float u = 0, v = 0;
      if (!(s >> u >> v)) return false;
      vt.emplace_back(u, v);
    } else if (line.rfind("f ", 0) == 0) {
      face_v.clear();
      face_t.clear();
      std::istringstream s{std::string(line.substr(2))};
      std::string corner;
      while (s >> corner) {
        const std::size_t slash = corner.find('/');
        if (slash == std::string::npos) return false;
        int v = 0, t = 0;
        const char* b = corner.data();
        if (std::from_chars(b, b + slash, v).ec != std::errc{}) return false;
        const std::size_t slash2 = corner.find('/', slash + 1);
        const std::size_t t_end = slash2 == std::string::npos ? corner.size() : slash2;
        if (std::from_chars(b + slash + 1, b + t_end, t).ec != std::errc{}) return false;
        face_v.push_back(v);
        face_t.push_back(t);
      }
      for (std::size_t k = 1; k + 1 < face_t.size(); ++k) {
        if (face_v[0] == face_v[k] || face_v[k] == face_v[k + 1] || face_v[0] == face_v[k + 1])
          continue;
        for (int idx : {face_t[0], face_t[k], face_t[k + 1]}) {
          const int i = idx > 0 ? idx - 1 : static_cast<int>(vt.size()) + idx;
          if (i < 0 || i >= static_cast<int>(vt.size())) return false;
          out.push_back(vt[static_cast<std::size_t>(i)]);
        }
      }
    }
  }
  return out.size() == mesh.triangles.size() * 3;
}

}  // namespace

Result<RenderMesh> LoadVisualObj(const std::string& obj_path, const Eigen::Vector3f& fallback_rgb) {
  const auto bytes = ReadFileBytes(obj_path);
  if (!bytes) return InvalidArgument(obj_path, "cannot read the visual mesh");
  auto mesh = ReadMesh(*bytes, MeshFormat::kObj, obj_path);
  if (!mesh) return mesh.error();
  RenderMesh out;
  out.mesh = std::move(mesh).value();
  out.flat_rgb = fallback_rgb;
  const std::filesystem::path folder = std::filesystem::path(obj_path).parent_path();
  const std::size_t mtllib = bytes->find("mtllib ");
  if (mtllib != std::string::npos) {
    std::size_t eol = bytes->find_first_of("\r\n", mtllib);
    if (eol == std::string::npos) eol = bytes->size();
    const std::string mtl_name = bytes->substr(mtllib + 7, eol - mtllib - 7);
    const Material material = ReadMtl((folder / mtl_name).string());
    if (material.kd) out.flat_rgb = *material.kd;
    if (!material.map_kd.empty()) {
      out.texture = ReadTexture((folder / material.map_kd).string());
      if (out.texture && !ReadCornerUv(*bytes, out.mesh, out.corner_uv)) {
        out.texture = nullptr;  // uv that do not line up with the triangles: flat colour
        out.corner_uv.clear();
      }
    }
  }
  return out;
}

}  // namespace graspd::sim
