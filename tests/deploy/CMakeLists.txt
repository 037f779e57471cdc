# deploy/: the Kubernetes manifests checked against the code they run.
find_package(yaml-cpp REQUIRED)
graspd_test(k8s_manifests_test SOURCES k8s_manifests_test.cc
            DEPS graspd_server_config graspd_server_security graspd_graspctl yaml-cpp)
graspd_test(robot_control_manifests_test SOURCES robot_control_manifests_test.cc
            DEPS graspd_server_config graspd_server_security yaml-cpp)
