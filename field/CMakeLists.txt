# field: the field model (dimensions, markings, landmarks, goals, ball). Pure library: Eigen only; shared
# by perception, behaviour and the simulator.
file(GLOB SPLKIT_FIELD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(splkit_field STATIC ${SPLKIT_FIELD_SOURCES})
target_include_directories(splkit_field PUBLIC ${SPLKIT_ROOT})
target_link_libraries(splkit_field PUBLIC Eigen3::Eigen)
