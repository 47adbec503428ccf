# The splkit program: the front (main, scenario loading, the lockstep run) and, in folders of their own,
# the benchmarks (bench/), the plots (plot/) and the offline tools (tools/).
find_package(benchmark REQUIRED)
file(GLOB_RECURSE SPLKIT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SPLKIT_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(splkit_app STATIC ${SPLKIT_APP_SOURCES})
# OpenCV draws the scenario plots (plot/) and reads and writes images (tools/); its imported targets bring
# their include folders.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(splkit_app PUBLIC splkit_sim CLI11::CLI11 benchmark::benchmark ${OpenCV_LIBS})

add_executable(splkit main.cpp)
target_compile_definitions(splkit PRIVATE SPLKIT_VERSION="${PROJECT_VERSION}")
target_link_libraries(splkit PRIVATE splkit_app)
