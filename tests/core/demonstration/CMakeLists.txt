# core/demonstration tests: equalization, part-to-part contact against brute
# force, the analyzer on hand-built scenes, and input validation.
foreach(name contact_map part_contact demonstration_analyzer demonstration_validation)
  graspd_test(${name}_test SOURCES ${name}_test.cc DEPS graspd_core_demonstration)
endforeach()
