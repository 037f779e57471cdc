# core/common: address classification and secret-file permissions.
graspd_test(local_address_test SOURCES local_address_test.cc DEPS graspd_core_common)
graspd_test(secret_file_test SOURCES secret_file_test.cc DEPS graspd_core_common)
