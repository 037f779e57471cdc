graspd_test(bridge_cell_config_test SOURCES cell_config_test.cc DEPS graspd_bridge_cell)
target_compile_definitions(bridge_cell_config_test PRIVATE GRASPD_SOURCE_DIR="${GRASPD_ROOT}")
