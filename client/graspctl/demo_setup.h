#pragma once
// The set-up JSON of `graspctl demo` → graspd.v1.DemonstrationSetup. Paths
// are relative to the JSON file's folder. Lengths in metres, poses as
// {"position": [x, y, z], "orientation": [qx, qy, qz, qw]} (X_AB: B in A).
//
// {
//   "frame_id": "camera",
//   "pose_source": "markers",            // or "mocap"
//   "camera": {"width_px": 640, "height_px": 480, "fx_px": 600, "fy_px": 600,
//              "cx_px": 319.5, "cy_px": 239.5, "distortion": [k1, k2, p1, p2, k3]},
//   "camera_yaml": "camera.yml",          // instead of "camera": OpenCV calibration file
//   "dictionary": "DICT_6X6_250",         // or {"custom_yaml": "dict.yml"}
//   "parts": [{"name": "wing", "marker_id": 3, "marker_side_m": 0.08,
//              "mesh": "wing.stl", "mesh_scale": 1.0,
//              "part_in_marker": {"position": [...], "orientation": [...]}}],
//   "glove": {"marker_id": 11, "marker_side_m": 0.08, "fingers": ["thumb", "index", "middle"],
//             "glove_in_marker": {...}},
//   "grasp_radius_m": 0.008, "contact_radius_m": 0.004,
//   "points_per_part": 10000,             // or "points_per_square_m": 1e6
//   "weight_by_distance": false, "sampling_seed": 0
// }
// --object-mesh NAME=FILE replaces (or, for a part not listed, adds) a part's
// mesh. A mesh_scale other than 1 is applied here and the mesh sent as OBJ.
// Errors: INVALID_ARGUMENT naming the JSON key (e.g. "parts[0].mesh") or path.

#include <string>
#include <utility>
#include <vector>

#include "core/common/result.h"
#include "graspd/v1/demonstration_service.pb.h"

namespace graspd::graspctl {

Result<v1::DemonstrationSetup> LoadDemoSetup(
    const std::string& path, const std::vector<std::pair<std::string, std::string>>& meshes);

}  // namespace graspd::graspctl
