# limits.* (sessions, per-client calls, idle sessions, streams) on a real graspd.
graspd_test(service_limits_test SOURCES service_limits_test.cc DEPS graspd_server_test_support)
graspd_test(decode_limits_service_test SOURCES decode_limits_service_test.cc
            DEPS graspd_server_test_support)
graspd_test(byte_budget_test SOURCES byte_budget_test.cc DEPS graspd_server_limits)
graspd_test(memory_budgets_service_test SOURCES memory_budgets_service_test.cc
            DEPS graspd_server_test_support)
