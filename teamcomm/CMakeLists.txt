# teamcomm: message codecs, budget, GameController data and codec, UDP. Plain library: std and POSIX only.
file(GLOB SPLKIT_TEAMCOMM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(splkit_teamcomm STATIC ${SPLKIT_TEAMCOMM_SOURCES})
target_include_directories(splkit_teamcomm PUBLIC ${SPLKIT_ROOT})
