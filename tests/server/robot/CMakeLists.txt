graspd_test(robot_service_test SOURCES robot_service_test.cc
            DEPS graspd_server_test_support graspd_core_scene)
graspd_test(robot_job_send_race_test SOURCES job_send_race_test.cc
            DEPS graspd_server_test_support graspd_core_scene)
graspd_test(robot_emergency_stop_test SOURCES emergency_stop_test.cc
            DEPS graspd_server_test_support graspd_core_scene)
graspd_test(robot_attach_announce_test SOURCES attach_announce_test.cc
            DEPS graspd_server_test_support graspd_core_scene)
