# core/demonstration tests: equalization and part-to-part contact against brute force.
foreach(name contact_map part_contact)
  graspd_test(${name}_test SOURCES ${name}_test.cc DEPS graspd_core_demonstration)
endforeach()
