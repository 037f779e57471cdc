# Structured (text / JSON lines) logging.
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)

graspd_library(graspd_server_logging
  SOURCES structured_logger.cc
  PUBLIC_DEPS graspd_server_config
  PRIVATE_DEPS spdlog::spdlog nlohmann_json::nlohmann_json)
