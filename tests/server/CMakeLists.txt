# Server unit tests and service tests against a real graspd on loopback.
find_package(nlohmann_json REQUIRED)

find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
add_library(graspd_server_test_support STATIC test_server.cc rgbd_fixtures.cc)
target_include_directories(graspd_server_test_support SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(graspd_server_test_support PUBLIC graspd_server_lib graspd_core_io
                      graspd_test_support PRIVATE opencv_core opencv_imgcodecs)
graspd_target_warnings(graspd_server_test_support)

graspd_test(server_config_test SOURCES server_config_test.cc DEPS graspd_server_config)
graspd_test(config_validation_test SOURCES config_validation_test.cc DEPS graspd_server_config)
graspd_test(planning_worker_pool_test SOURCES planning_worker_pool_test.cc DEPS graspd_server_pool)
graspd_test(scene_store_test SOURCES scene_store_test.cc DEPS graspd_server_scene_store)
graspd_test(structured_logger_test SOURCES structured_logger_test.cc
            DEPS graspd_server_logging nlohmann_json::nlohmann_json)
graspd_test(plan_grasps_service_test SOURCES plan_grasps_service_test.cc
            DEPS graspd_server_test_support)
graspd_test(plan_grasps_limits_test SOURCES plan_grasps_limits_test.cc
            DEPS graspd_server_test_support)
graspd_test(upload_scene_service_test SOURCES upload_scene_service_test.cc
            DEPS graspd_server_test_support)
graspd_test(scene_ownership_service_test SOURCES scene_ownership_service_test.cc
            DEPS graspd_server_test_support graspd_test_certificates)
graspd_test(pipeline_b_service_test SOURCES pipeline_b_service_test.cc
            DEPS graspd_server_test_support)
graspd_test(track_grasp_service_test SOURCES track_grasp_service_test.cc
            DEPS graspd_server_test_support opencv_core opencv_imgcodecs opencv_imgproc)
target_include_directories(track_grasp_service_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
graspd_test(object_model_service_test SOURCES object_model_service_test.cc
            DEPS graspd_server_test_support)
graspd_test(health_service_test SOURCES health_service_test.cc DEPS graspd_server_test_support)
graspd_test(graspd_binary_test SOURCES graspd_binary_test.cc
            DEPS graspd_server_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(graspd_binary_test PRIVATE GRASPD_BINARY="$<TARGET_FILE:graspd>")
add_dependencies(graspd_binary_test graspd)
graspd_test(graspd_config_binary_test SOURCES graspd_config_binary_test.cc
            DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(graspd_config_binary_test PRIVATE GRASPD_BINARY="$<TARGET_FILE:graspd>")
add_dependencies(graspd_config_binary_test graspd)
graspd_test(capture_service_test SOURCES capture_service_test.cc
            DEPS graspd_server_test_support graspd_test_phone_capture graspd_core_capture_files)
# PlanGrasps with PLANNER_MULTI_VIEW on the fox capture fused by structure from motion.
graspd_test(multi_view_plan_service_test SOURCES multi_view_plan_service_test.cc
            DEPS graspd_server_test_support graspd_test_phone_capture graspd_core_capture_sfm
                 graspd_core_capture graspd_proto_convert)
add_subdirectory(demonstration)
add_subdirectory(robot)
add_subdirectory(metrics)
add_subdirectory(limits)
add_subdirectory(security)
graspd_test(idle_memory_trimmer_test SOURCES idle_memory_trimmer_test.cc
            DEPS graspd_server_idle_trim)

# Misbehaving clients: disconnects, cancels, slow readers, oversize messages, deadline storms,
# overload. Each ends by checking the server is healthy and has freed what the client held.
add_library(graspd_fault_checks STATIC fault_checks.cc)
target_link_libraries(graspd_fault_checks PUBLIC graspd_server_test_support PRIVATE GTest::gtest)
graspd_target_warnings(graspd_fault_checks)
foreach(fault disconnect cancel slow_reader oversize deadline_storm overload)
  graspd_test(fault_${fault}_test SOURCES fault_${fault}_test.cc DEPS graspd_fault_checks)
endforeach()

# Resident memory back within 10 % of its level before a load (real graspd + graspctl bench).
if(TARGET graspd AND TARGET graspctl)
  add_test(NAME memory_after_load_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/memory_after_load_test.sh
                   $<TARGET_FILE:graspd> $<TARGET_FILE:graspctl>)
  set_tests_properties(memory_after_load_test PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()
