# The framework: memory, modules, broker, controller, clocks, configuration, logging, body interface.
# Knows nothing of soccer, NAOs or OpenCV.
file(GLOB SPLKIT_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(splkit_framework STATIC ${SPLKIT_FRAMEWORK_SOURCES})
target_include_directories(splkit_framework PUBLIC ${SPLKIT_ROOT})
target_link_libraries(splkit_framework
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp spdlog::spdlog fmt::fmt Threads::Threads)
