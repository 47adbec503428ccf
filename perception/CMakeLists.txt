# perception: vision, localisation, world model. Pure library: Eigen and OpenCV (core, imgproc), no
# framework, no threads.
file(GLOB_RECURSE SPLKIT_PERCEPTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(splkit_perception STATIC ${SPLKIT_PERCEPTION_SOURCES})
target_include_directories(splkit_perception PUBLIC ${SPLKIT_ROOT})
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
target_link_libraries(splkit_perception PUBLIC Eigen3::Eigen splkit_field ${OpenCV_LIBS})
