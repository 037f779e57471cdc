#pragma once
// Real RGB-D frames and server configs for the pipeline B / C service tests:
// the TUM desk frame (bottles, chairs), the slambook2 sequence with its
// camera poses, and a config with the shared Yolo-Fastest XL detector.

#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/config/server_config.h"

namespace graspd::server::testing {

// TestConfig() with detector.* pointing at the shared Yolo-Fastest XL model.
ServerConfig DetectorConfig();
// The data files DetectorConfig needs (for GRASPD_REQUIRE_DATA).
std::vector<std::string> DetectorFiles();

// TUM_depth.png (16-bit PNG, 1/5000 m) + TUM_color.png, PrimeSense intrinsics;
// frame_id "camera".
v1::RgbdFrame TumFrame();

// slambook2_ch5 frame i (1..5): its depth (16-bit PGM, mm) as raw DEPTH_U16,
// colour PNG, intrinsics; and X_WC from pose.txt.
v1::RgbdFrame SlambookFrame(int i);
Pose SlambookPose(int i);

}  // namespace graspd::server::testing
