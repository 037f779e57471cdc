# core/mocap tests: the real Leap Motion and ManipNet files, hand-made BVH.
foreach(t bvh_reader_test bvh_kinematics_test bvh_fingertips_test)
  graspd_test(${t} SOURCES ${t}.cc DEPS graspd_core_mocap)
endforeach()
