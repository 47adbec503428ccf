# modules: thin NAOqi-style modules binding the libraries to memory and threads, the bodies, and the
# splkit program (app/), the only place that knows every module.
file(GLOB SPLKIT_MODULE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/robot/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/body/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/motion/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/perception/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/behaviour/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/teamcomm/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
add_library(splkit_modules STATIC ${SPLKIT_MODULE_SOURCES})
# Bullet in double precision (Debian ships both builds): the field spans metres, contacts millimetres.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
target_link_libraries(splkit_modules PUBLIC splkit_framework splkit_motion splkit_perception splkit_teamcomm splkit_behaviour PkgConfig::BULLET)
# The renderer's span loops compute both sides of a choice and select one; without this GCC keeps them
# as branches (a comparison could raise a floating-point flag nobody reads) and does not vectorise them.
set_source_files_properties(sim/CameraRenderer.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)

find_package(benchmark REQUIRED)
file(GLOB SPLKIT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
list(REMOVE_ITEM SPLKIT_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
add_library(splkit_app STATIC ${SPLKIT_APP_SOURCES})
# OpenCV draws the scenario plots (app/Plot); its imported targets bring their include folders.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(splkit_app PUBLIC splkit_modules CLI11::CLI11 benchmark::benchmark ${OpenCV_LIBS})

add_executable(splkit app/main.cpp)
target_compile_definitions(splkit PRIVATE SPLKIT_VERSION="${PROJECT_VERSION}")
target_link_libraries(splkit PRIVATE splkit_app)
