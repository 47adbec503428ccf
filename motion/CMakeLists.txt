# motion: kinematics, walk, kick, planning. Pure library: Eigen only, no framework.
file(GLOB_RECURSE SPLKIT_MOTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(splkit_motion STATIC ${SPLKIT_MOTION_SOURCES})
target_include_directories(splkit_motion PUBLIC ${SPLKIT_ROOT})
target_link_libraries(splkit_motion PUBLIC Eigen3::Eigen)
