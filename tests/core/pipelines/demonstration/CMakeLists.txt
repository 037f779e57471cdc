# Pipeline E: the analyzer on hand-built scenes, input validation, glove interpolation.
foreach(name demonstration_analyzer demonstration_validation demonstration_session glove_track)
  graspd_test(${name}_test SOURCES ${name}_test.cc DEPS graspd_core_pipeline_demonstration)
endforeach()
