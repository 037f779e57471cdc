include(GraspdTesting)

add_library(graspd_test_support STATIC support/test_data.cc)
target_include_directories(graspd_test_support PUBLIC ${GRASPD_ROOT})
target_compile_definitions(graspd_test_support PUBLIC GRASPD_SOURCE_DIR="${GRASPD_ROOT}")
target_link_libraries(graspd_test_support PUBLIC GTest::gtest)
graspd_target_warnings(graspd_test_support)

add_subdirectory(core)
add_subdirectory(server)
add_subdirectory(client)
