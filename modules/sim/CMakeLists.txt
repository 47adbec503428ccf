# The simulator: the Bullet world, simulated robots and cameras, the referee, and every module that reads
# the ground truth. The only library that links Bullet; nothing the robot runs depends on it.
file(GLOB SPLKIT_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(SPLKIT_SIM_RENDER_SOURCES CameraRenderer.cpp ImagingEffects.cpp ImagingRandomiser.cpp RenderLooks.cpp)
foreach(source ${SPLKIT_SIM_RENDER_SOURCES})
  list(REMOVE_ITEM SPLKIT_SIM_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${source})
endforeach()
# The camera renderer needs no physics (it draws the field, the ball and robots from their poses), so it
# is a library of its own: vision's tests render their scenes with it without linking Bullet.
add_library(splkit_sim_render STATIC ${SPLKIT_SIM_RENDER_SOURCES})
target_link_libraries(splkit_sim_render PUBLIC splkit_field splkit_perception)
add_library(splkit_sim STATIC ${SPLKIT_SIM_SOURCES})
# Bullet in double precision (Debian ships both builds): the field spans metres, contacts millimetres.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
target_link_libraries(splkit_sim PUBLIC splkit_modules splkit_nao splkit_sim_render PkgConfig::BULLET)
# The renderer's span loops compute both sides of a choice and select one; without this GCC keeps them
# as branches (a comparison could raise a floating-point flag nobody reads) and does not vectorise them.
set_source_files_properties(CameraRenderer.cpp ImagingEffects.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
