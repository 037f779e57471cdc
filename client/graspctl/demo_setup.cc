#include "client/graspctl/demo_setup.h"

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/io/cloud_file.h"
#include "core/markers/camera_model.h"
#include "core/mesh/triangle_mesh.h"

namespace graspd::graspctl {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

Result<v1::Pose> PoseFrom(const json& j, const std::string& field) {
  v1::Pose pose;
  pose.mutable_orientation()->set_w(1.0);
  if (j.is_null()) return pose;
  const json p = j.value("position", json::array({0, 0, 0}));
  const json q = j.value("orientation", json::array({0, 0, 0, 1}));
  if (!p.is_array() || p.size() != 3) return InvalidArgument(field + ".position", "need [x, y, z]");
  if (!q.is_array() || q.size() != 4) {
    return InvalidArgument(field + ".orientation", "need [qx, qy, qz, qw]");
  }
  pose.mutable_position()->set_x(p[0].get<double>());
  pose.mutable_position()->set_y(p[1].get<double>());
  pose.mutable_position()->set_z(p[2].get<double>());
  pose.mutable_orientation()->set_x(q[0].get<double>());
  pose.mutable_orientation()->set_y(q[1].get<double>());
  pose.mutable_orientation()->set_z(q[2].get<double>());
  pose.mutable_orientation()->set_w(q[3].get<double>());
  return pose;
}

std::string ScaledObj(const TriangleMesh& mesh, double scale) {
  std::ostringstream obj;
  obj.precision(9);
  for (const Eigen::Vector3f& v : mesh.vertices) {
    obj << "v " << v.x() * scale << " " << v.y() * scale << " " << v.z() * scale << "\n";
  }
  for (const auto& t : mesh.triangles)
    obj << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return obj.str();
}

MaybeError LoadMesh(const std::string& path, double scale, v1::Mesh& out) {
  Result<MeshFormat> format = MeshFormatFromPath(path);
  if (!format.ok()) return format.error();
  Result<std::string> bytes = ReadFileToString(path);
  if (!bytes.ok()) return bytes.error();
  if (scale == 1.0) {
    out.set_format(*format == MeshFormat::kObj   ? v1::MESH_FORMAT_OBJ
                   : *format == MeshFormat::kPly ? v1::MESH_FORMAT_PLY
                                                 : v1::MESH_FORMAT_STL);
    out.set_data(std::move(bytes).value());
    return std::nullopt;
  }
  Result<TriangleMesh> mesh = ReadMesh(*bytes, *format, path);
  if (!mesh.ok()) return mesh.error();
  out.set_format(v1::MESH_FORMAT_OBJ);
  out.set_data(ScaledObj(*mesh, scale));
  return std::nullopt;
}

MaybeError FillCamera(const json& j, const fs::path& base, v1::CameraIntrinsics& k) {
  if (j.contains("camera_yaml")) {
    const std::string path = (base / j["camera_yaml"].get<std::string>()).string();
    Result<std::string> text = ReadFileToString(path);
    if (!text.ok()) return text.error();
    Result<CameraModel> camera = ReadOpenCvCameraYaml(*text);
    if (!camera.ok()) return camera.error();
    k.set_width_px(camera->width_px);
    k.set_height_px(camera->height_px);
    k.set_fx_px(camera->fx_px);
    k.set_fy_px(camera->fy_px);
    k.set_cx_px(camera->cx_px);
    k.set_cy_px(camera->cy_px);
    for (double d : camera->distortion) k.add_distortion(d);
  }
  if (!j.contains("camera")) return std::nullopt;
  const json& c = j["camera"];
  if (c.contains("width_px")) k.set_width_px(c["width_px"].get<std::uint32_t>());
  if (c.contains("height_px")) k.set_height_px(c["height_px"].get<std::uint32_t>());
  k.set_fx_px(c.value("fx_px", k.fx_px()));
  k.set_fy_px(c.value("fy_px", k.fy_px()));
  k.set_cx_px(c.value("cx_px", k.cx_px()));
  k.set_cy_px(c.value("cy_px", k.cy_px()));
  if (c.contains("distortion")) {
    k.clear_distortion();
    for (double d : c["distortion"]) k.add_distortion(d);
  }
  return std::nullopt;
}

MaybeError FillParts(const json& j, const fs::path& base,
                     const std::vector<std::pair<std::string, std::string>>& meshes,
                     v1::DemonstrationSetup& setup) {
  for (const json& p : j.value("parts", json::array())) {
    const std::string field = "parts[" + std::to_string(setup.parts_size()) + "]";
    v1::DemonstrationPart* part = setup.add_parts();
    part->set_name(p.value("name", ""));
    part->set_marker_id(p.value("marker_id", 0u));
    part->set_marker_side_m(p.value("marker_side_m", 0.0));
    Result<v1::Pose> pose = PoseFrom(p.value("part_in_marker", json()), field + ".part_in_marker");
    if (!pose.ok()) return pose.error();
    *part->mutable_part_in_marker() = *pose;
    std::string mesh = p.contains("mesh") ? (base / p["mesh"].get<std::string>()).string() : "";
    for (const auto& [name, file] : meshes) {
      if (name == part->name()) mesh = file;
    }
    if (mesh.empty()) return InvalidArgument(field + ".mesh", "no mesh (or --object-mesh) given");
    if (MaybeError e = LoadMesh(mesh, p.value("mesh_scale", 1.0), *part->mutable_mesh())) return e;
  }
  for (const auto& [name, file] : meshes) {
    bool listed = false;
    for (const v1::DemonstrationPart& part : setup.parts()) listed = listed || part.name() == name;
    if (listed) continue;
    v1::DemonstrationPart* part = setup.add_parts();
    part->set_name(name);
    part->mutable_part_in_marker()->mutable_orientation()->set_w(1.0);
    if (MaybeError e = LoadMesh(file, 1.0, *part->mutable_mesh())) return e;
  }
  return std::nullopt;
}

}  // namespace

Result<v1::DemonstrationSetup> LoadDemoSetup(
    const std::string& path, const std::vector<std::pair<std::string, std::string>>& meshes) {
  Result<std::string> text = ReadFileToString(path);
  if (!text.ok()) return text.error();
  const fs::path base = fs::path(path).parent_path();
  v1::DemonstrationSetup setup;
  try {
    const json j = json::parse(*text);
    setup.set_frame_id(j.value("frame_id", "camera"));
    const std::string source = j.value("pose_source", "markers");
    if (source != "markers" && source != "mocap") {
      return InvalidArgument("pose_source", "must be \"markers\" or \"mocap\"");
    }
    setup.set_pose_source(source == "mocap" ? v1::POSE_SOURCE_MOCAP : v1::POSE_SOURCE_MARKERS);
    if (MaybeError e = FillCamera(j, base, *setup.mutable_camera())) return *e;
    if (j.contains("dictionary")) {
      const json& d = j["dictionary"];
      if (d.is_string()) {
        setup.mutable_dictionary()->set_name(d.get<std::string>());
      } else {
        Result<std::string> yaml =
            ReadFileToString((base / d.at("custom_yaml").get<std::string>()).string());
        if (!yaml.ok()) return yaml.error();
        setup.mutable_dictionary()->set_custom_yaml(*yaml);
      }
    }
    if (MaybeError e = FillParts(j, base, meshes, setup)) return *e;
    if (j.contains("glove")) {
      const json& g = j["glove"];
      v1::DemonstrationGlove* glove = setup.mutable_glove();
      glove->set_marker_id(g.value("marker_id", 0u));
      glove->set_marker_side_m(g.value("marker_side_m", 0.0));
      Result<v1::Pose> pose = PoseFrom(g.value("glove_in_marker", json()), "glove.glove_in_marker");
      if (!pose.ok()) return pose.error();
      *glove->mutable_glove_in_marker() = *pose;
      for (const json& f : g.value("fingers", json::array())) glove->add_finger_names(f);
    }
    setup.set_grasp_radius_m(j.value("grasp_radius_m", 0.01));
    setup.set_contact_radius_m(j.value("contact_radius_m", 0.005));
    if (j.contains("points_per_square_m")) {
      setup.set_points_per_square_m(j["points_per_square_m"].get<double>());
    } else if (j.contains("points_per_part")) {
      setup.set_points_per_part(j["points_per_part"].get<std::uint32_t>());
    }
    setup.set_weight_by_distance(j.value("weight_by_distance", false));
    setup.set_sampling_seed(j.value("sampling_seed", std::uint64_t{0}));
  } catch (const json::exception& e) {
    return InvalidArgument(path, std::string("bad set-up JSON: ") + e.what());
  }
  return setup;
}

}  // namespace graspd::graspctl
