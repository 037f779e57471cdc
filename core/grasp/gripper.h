#pragma once
// A parallel-jaw gripper as the caller describes it. Units: metres, newtons.

#include <string>

#include "core/common/result.h"

namespace graspd {

struct Gripper {
  std::string name = "parallel_jaw";  // defaults: an OnRobot RG2
  double max_opening_m = 0.110;       // widest stroke between the fingertips
  double min_opening_m = 0.0;         // narrowest stroke
  double finger_depth_m = 0.04;       // finger length along the approach
  double finger_width_m = 0.02;       // finger extent along the grasp y axis
  double finger_thickness_m = 0.01;   // finger extent along the closing axis
  double opening_margin_m = 0.01;     // added to the object's extent across the jaws
  double max_force_n = 40.0;          // closing force limit passed to the controller
};

// INVALID_ARGUMENT naming `field_prefix`.<member> for a non-finite, non-positive
// or inconsistent value; std::nullopt when the gripper is usable.
MaybeError ValidateGripper(const Gripper& g, const std::string& field_prefix);

}  // namespace graspd
