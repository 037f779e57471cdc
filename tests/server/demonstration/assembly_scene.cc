#include "tests/server/demonstration/assembly_scene.h"

#include <cmath>

#include "core/mesh/surface_sampler.h"
#include "core/mesh/triangle_mesh.h"
#include "tests/server/demonstration/demonstration_stream.h"

namespace graspd::testing {
namespace {

using server::testing::ProtoPose;

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  Eigen::Vector3d centre() const { return (lo + hi) / 2; }
};

Box BoundsOf(const TriangleMesh& mesh) {
  Box box;
  for (const Eigen::Vector3f& v : mesh.vertices) {
    box.lo = box.lo.cwiseMin(v.cast<double>());
    box.hi = box.hi.cwiseMax(v.cast<double>());
  }
  return box;
}

Pose Translation(const Eigen::Vector3d& t) {
  Pose X = Pose::Identity();
  X.translation() = t;
  return X;
}

// The highest surface point within 2 mm of span position y.
Eigen::Vector3d TopPointNear(const std::vector<Eigen::Vector3f>& surface, double y) {
  Eigen::Vector3d best(0, 0, -1e9);
  for (const Eigen::Vector3f& v : surface) {
    if (std::abs(v.y() - y) < 0.002 && v.z() > best.z()) best = v.cast<double>();
  }
  return best;
}

v1::DemonstrationPart PartSpec(const std::string& name, int marker, double side,
                               const std::string& stl, const Pose& X_MP) {
  v1::DemonstrationPart part;
  part.set_name(name);
  part.set_marker_id(static_cast<std::uint32_t>(marker));
  part.set_marker_side_m(side);
  part.mutable_mesh()->set_format(v1::MESH_FORMAT_STL);
  part.mutable_mesh()->set_data(stl);
  *part.mutable_part_in_marker() = ProtoPose(X_MP);
  return part;
}

}  // namespace

Result<AileronAssembly> MakeAileronAssembly(const std::string& aileron_left_stl,
                                            const std::string& aileron_right_stl, int frames) {
  Result<TriangleMesh> mesh_a = ReadMesh(aileron_left_stl, MeshFormat::kStl, "aileron_left");
  if (!mesh_a.ok()) return mesh_a.error();
  Result<TriangleMesh> mesh_b = ReadMesh(aileron_right_stl, MeshFormat::kStl, "aileron_right");
  if (!mesh_b.ok()) return mesh_b.error();
  AileronAssembly s;
  s.mesh_a_stl = aileron_left_stl;
  s.mesh_b_stl = aileron_right_stl;
  const Box a = BoundsOf(*mesh_a), b = BoundsOf(*mesh_b);
  const Eigen::Vector3d c_A = a.centre(), c_B = b.centre();

  // Camera 0.55 m from A's centre, looking down (-z of A) at 25 degrees off
  // the vertical (single-marker poses are ambiguous when viewed head-on).
  const Eigen::Matrix3d R_CA =
      Eigen::AngleAxisd(-25.0 * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix() *
      Eigen::Vector3d(1, -1, -1).asDiagonal();
  s.X_CA.linear() = R_CA;
  s.X_CA.translation() = Eigen::Vector3d(0, 0, 0.55) - R_CA * c_A;

  // B over A, its bottom 2 mm into A's top, sliding 6 cm along the span.
  const double dz = a.hi.z() - b.lo.z() - 0.002;
  for (int k = 0; k < frames; ++k) {
    const double slide = -0.03 + 0.06 * k / std::max(1, frames - 1);
    s.X_AB.push_back(
        Translation(Eigen::Vector3d(c_A.x() - c_B.x(), c_A.y() - c_B.y() + slide, dz)));
    s.t_s.push_back(k / 30.0);
  }
  s.X_MA_A = Translation(c_A + Eigen::Vector3d(0.09, 0, 0.012)).inverse();
  s.X_MB_B = Translation(c_B + Eigen::Vector3d(-0.09, 0, 0.012)).inverse();
  s.X_BG = Translation(c_B + Eigen::Vector3d(0, 0, 0.04)) *
           Pose(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()));
  // The glove marker sits 21 cm beside B's centre along -x of B, turned by 30 degrees.
  s.X_MG = Translation(Eigen::AngleAxisd(-M_PI / 6, Eigen::Vector3d::UnitZ()) *
                       Eigen::Vector3d(-0.21, 0, -0.028))
               .inverse();
  SurfaceSamplingOptions sampling;
  sampling.num_points = 20000;
  Result<SurfaceSamples> surface_b = SampleSurface(*mesh_b, sampling);
  if (!surface_b.ok()) return surface_b.error();
  for (double dy : {-0.02, 0.0, 0.02}) {
    const Eigen::Vector3d p_BF =
        TopPointNear(surface_b->points, c_B.y() + dy) + Eigen::Vector3d(0, 0, 0.002);
    s.p_BF.push_back(p_BF);
    s.p_GF.push_back(s.X_BG.inverse() * p_BF);
  }
  return s;
}

std::string AileronAssembly::RenderPng(std::size_t k) const {
  const Pose X_CB_k = X_CB(k);
  return RenderMarkersPng(camera, {{marker_a, marker_side_m, X_CA * X_MA_A.inverse()},
                                   {marker_b, marker_side_m, X_CB_k * X_MB_B.inverse()},
                                   {marker_glove, marker_side_m, X_CB_k * X_BG * X_MG.inverse()}});
}

v1::DemonstrationSetup AileronAssembly::Setup(double grasp_radius_m, double contact_radius_m,
                                              std::uint32_t points_per_part) const {
  v1::DemonstrationSetup setup;
  setup.set_frame_id("camera");
  v1::CameraIntrinsics* k = setup.mutable_camera();
  k->set_width_px(static_cast<std::uint32_t>(camera.width_px));
  k->set_height_px(static_cast<std::uint32_t>(camera.height_px));
  k->set_fx_px(camera.fx_px);
  k->set_fy_px(camera.fy_px);
  k->set_cx_px(camera.cx_px);
  k->set_cy_px(camera.cy_px);
  setup.mutable_dictionary()->set_name("DICT_6X6_250");
  *setup.add_parts() = PartSpec("aileron_a", marker_a, marker_side_m, mesh_a_stl, X_MA_A);
  *setup.add_parts() = PartSpec("aileron_b", marker_b, marker_side_m, mesh_b_stl, X_MB_B);
  v1::DemonstrationGlove* glove = setup.mutable_glove();
  glove->set_marker_id(static_cast<std::uint32_t>(marker_glove));
  glove->set_marker_side_m(marker_side_m);
  *glove->mutable_glove_in_marker() = ProtoPose(X_MG);
  for (const char* finger : {"thumb", "index", "middle"}) glove->add_finger_names(finger);
  setup.set_grasp_radius_m(grasp_radius_m);
  setup.set_contact_radius_m(contact_radius_m);
  setup.set_points_per_part(points_per_part);
  setup.set_pose_source(v1::POSE_SOURCE_MARKERS);
  setup.set_sampling_seed(5);
  return setup;
}

std::vector<v1::AnalyzeDemonstrationRequest> AileronAssembly::Requests(
    const v1::DemonstrationSetup& setup) const {
  using server::testing::FrameRequest;
  using server::testing::GloveRequest;
  std::vector<v1::AnalyzeDemonstrationRequest> requests = {server::testing::SetupRequest(setup)};
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    requests.push_back(GloveRequest(t_s[k] - 0.005, p_GF));
    requests.push_back(FrameRequest(t_s[k], RenderPng(k)));
  }
  requests.push_back(GloveRequest(t_s.back() + 0.005, p_GF));
  requests.push_back(server::testing::FinishRequest());
  return requests;
}

}  // namespace graspd::testing
