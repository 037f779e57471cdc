#pragma once
// A synthetic demonstration for tests: two aileron parts of the mini
// fixed-wing model (A = aileron_left, fixed; B = aileron_right, mirrored onto
// A's top, overlapping it by 2 mm and slid along A's span over the frames), a
// camera 0.55 m above looking down, one marker per part and one on a glove
// that holds B with three fingertips 2 mm above B's top surface. Everything
// is known exactly: poses, marker transforms, fingertips.

#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "graspd/v1/demonstration_service.pb.h"
#include "tests/server/demonstration/marker_scene.h"

namespace graspd::testing {

struct AileronAssembly {
  SyntheticCamera camera;
  std::string mesh_a_stl, mesh_b_stl;
  int marker_a = 3, marker_b = 7, marker_glove = 11;
  double marker_side_m = 0.08;
  Pose X_CA = Pose::Identity();       // part A in the camera
  std::vector<Pose> X_AB;             // part B in A, per frame
  Pose X_MA_A = Pose::Identity();     // X_MP of A: part A in its marker
  Pose X_MB_B = Pose::Identity();     // X_MP of B
  Pose X_BG = Pose::Identity();       // glove in B (the glove holds B rigidly)
  Pose X_MG = Pose::Identity();       // glove in the glove marker
  std::vector<Eigen::Vector3d> p_BF;  // fingertips in B
  std::vector<Eigen::Vector3d> p_GF;  // the same in G (what the glove measures)
  std::vector<double> t_s;            // frame times

  Pose X_CB(std::size_t k) const { return X_CA * X_AB[k]; }
  std::string RenderPng(std::size_t k) const;
  // Set-up for the marker source (parts "aileron_a", "aileron_b"; fingers
  // thumb, index, middle).
  v1::DemonstrationSetup Setup(double grasp_radius_m, double contact_radius_m,
                               std::uint32_t points_per_part) const;
  // setup, then per frame: the glove sample 5 ms before, the image; a final
  // glove sample after the last frame; finish.
  std::vector<v1::AnalyzeDemonstrationRequest> Requests(const v1::DemonstrationSetup& setup) const;
};

Result<AileronAssembly> MakeAileronAssembly(const std::string& aileron_left_stl,
                                            const std::string& aileron_right_stl, int frames);

}  // namespace graspd::testing
