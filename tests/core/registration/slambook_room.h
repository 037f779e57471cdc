#pragma once
// The slambook2 ch. 5 room frames (5 views with camera-to-world poses, ../shared/data/rgbd/
// slambook2_ch5) and the room-scale ObjectModelConfig the registration tests run them with.

#include <fstream>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/geometry.h"
#include "core/registration/object_model_builder.h"
#include "tests/support/test_data.h"

namespace graspd::testing {

// X_WC of each frame, in the order of pose.txt (tx ty tz qx qy qz qw per line); empty if unread.
inline std::vector<Pose> SlambookPoses() {
  std::ifstream in(DataPath("rgbd/slambook2_ch5/pose.txt"));
  std::vector<Pose> poses;
  double tx, ty, tz, qx, qy, qz, qw;
  while (in >> tx >> ty >> tz >> qx >> qy >> qz >> qw) {
    Pose X_WC = Pose::Identity();
    X_WC.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    X_WC.translation() = Eigen::Vector3d(tx, ty, tz);
    poses.push_back(X_WC);
  }
  return poses;
}

// Room scale: 1 cm voxels keep a view to about 20k points (ICP uses 2000 of them); the agreement
// threshold left at its default.
inline ObjectModelConfig RoomConfig() {
  ObjectModelConfig c;
  c.voxel_size_m = 0.01;
  c.max_correspondence_m = 0.03;
  c.max_fitness_m = 0.015;
  c.max_rotation_deg = 10.0;
  c.max_translation_m = 0.1;
  c.min_overlap = 0.2;
  c.restart_overlap = 0.05;
  c.search_distance_m = 0.6;
  c.icp_iterations = 20;
  return c;
}

}  // namespace graspd::testing
