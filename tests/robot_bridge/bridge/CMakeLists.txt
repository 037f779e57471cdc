# The cell file.
add_subdirectory(cell)

# The whole cell over loopback: graspd, graspd-bridge and the simulators.
add_library(graspd_bridge_cell_fixture STATIC cell_fixture.cc)
target_link_libraries(graspd_bridge_cell_fixture PUBLIC graspd_bridge_app graspd_server_test_support
                      graspd_sim_ur_controller graspd_sim_grippers graspd_core_scene)
graspd_target_warnings(graspd_bridge_cell_fixture)
graspd_test(bridge_pick_e2e_test SOURCES pick_e2e_test.cc
            DEPS graspd_bridge_cell_fixture graspd_bridge_rtde)

# The robot demo as separate processes (graspd, simulators, graspd-bridge, graspctl).
if(TARGET graspd AND TARGET graspctl AND TARGET graspd-bridge)
  add_test(NAME e2e_robot_demo_test COMMAND bash ${GRASPD_ROOT}/scripts/robot_demo.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(e2e_robot_demo_test PROPERTIES TIMEOUT 180)
endif()

# BridgeSession's races (forced with its hooks) and the emergency stop's acknowledgement.
graspd_test(bridge_session_test SOURCES bridge_session_test.cc DEPS graspd_bridge_cell_fixture)

# TLS, mutual TLS and the bridge token towards graspd.
graspd_test(bridge_graspd_link_test SOURCES graspd_link_test.cc
            DEPS graspd_bridge_app graspd_test_certificates)
graspd_test(bridge_tls_test SOURCES bridge_tls_test.cc
            DEPS graspd_bridge_app graspd_server_test_support graspd_sim_ur_controller
                 graspd_sim_grippers graspd_test_certificates)

# A cell entry as a bridge arm: the safety envelope, the controller settings.
graspd_test(bridge_arm_test SOURCES bridge_arm_test.cc DEPS graspd_bridge_app)

# RunPickJob on bridge arms against the UR and gripper simulators: readying.
graspd_test(bridge_pick_job_runner_test SOURCES pick_job_runner_test.cc
            DEPS graspd_bridge_app graspd_sim_ur_controller graspd_sim_grippers)

# A PickJob from graspd checked before anything is planned.
graspd_test(bridge_pick_job_spec_test SOURCES pick_job_spec_test.cc DEPS graspd_bridge_app)
