#pragma once
// Shared BVH fixtures: a hand-made two-joint skeleton with known answers and
// the real files' paths.

#include <string>

#include "core/mocap/bvh.h"
#include "tests/support/test_data.h"

namespace graspd::testing {

// Root "a" at offset (1, 2, 3) with 6 channels (rotation order Z X Y), child
// "b" 2 units up y with 3 rotations and an End Site 1 unit along z. Frames:
// 0 rest; 1 root moved +10 in x and turned 90 deg about z, b turned 90 deg
// about x; 2 root turned 90 deg about z and 90 deg about x (order matters).
inline const char* kTwoJointBvh = R"(HIERARCHY
ROOT a
{
  OFFSET 1 2 3
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT b
  {
    OFFSET 0 2 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 0 1
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.5
0 0 0 0 0 0 0 0 0
10 0 0 90 0 0 0 90 0
0 0 0 90 90 0 0 0 0
)";

inline std::filesystem::path ManipNet(const std::string& name) {
  return DataPath("glove/manipnet/cup1/" + name);
}
inline std::filesystem::path LeapBvh(const std::string& name) {
  return DataPath("glove/leapmotion_jaanga/bvh/" + name);
}

}  // namespace graspd::testing
