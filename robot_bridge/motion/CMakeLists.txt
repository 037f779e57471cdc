# Motion for the bridge's arms: safety checks, trajectory planning and the pick
# sequence over the ArmController / GripperDriver interfaces (header-only
# contracts; the UR and gripper drivers implement them elsewhere).
graspd_library(graspd_bridge_motion
  SOURCES motion_limits.cc trajectory_planner.cc pick_plan.cc pick_sequence.cc
  PUBLIC_DEPS graspd_core_common graspd_core_arms graspd_core_grasp graspd_bridge_grippers)
