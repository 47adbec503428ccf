# behaviour: state machines, roles and the hybrid task allocator. Plain library: Eigen and the team
# message types (teamcomm/TeamMessage.h, the allocator's wire vocabulary); no framework, no threads.
file(GLOB_RECURSE SPLKIT_BEHAVIOUR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(splkit_behaviour STATIC ${SPLKIT_BEHAVIOUR_SOURCES})
target_include_directories(splkit_behaviour PUBLIC ${SPLKIT_ROOT})
target_link_libraries(splkit_behaviour PUBLIC Eigen3::Eigen splkit_teamcomm)
