# modules: thin NAOqi-style modules binding the libraries to memory and threads, and what a robot's
# program is assembled from. splkit_modules is everything the robot runs; it does not link Bullet. The
# simulator (sim/, splkit_sim) and the splkit program (app/) build on it.
file(GLOB SPLKIT_MODULE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/assembly/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/behaviour/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/body/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/field/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/motion/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/perception/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/robot/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/teamcomm/*.cpp)
add_library(splkit_modules STATIC ${SPLKIT_MODULE_SOURCES})
target_link_libraries(splkit_modules
  PUBLIC splkit_framework splkit_field splkit_motion splkit_perception splkit_teamcomm splkit_behaviour)

if(SPLKIT_BUILD_SIM)
  add_subdirectory(sim)
  add_subdirectory(app)
endif()
