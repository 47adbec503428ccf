# NAO V6 head: Intel Atom E3845 (Silvermont, 4 cores, x86_64). The robot runs a 64-bit Linux, so the host's
# x86_64 compiler can target it; what changes is the instruction set (no AVX) and the tuning.
# A self-contained sysroot and deployment bundle come later; this file must keep working without one.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR x86_64)

set(SPLKIT_TARGET_FLAGS "-march=silvermont -mtune=silvermont")
set(CMAKE_CXX_FLAGS_INIT "${SPLKIT_TARGET_FLAGS}")
set(CMAKE_C_FLAGS_INIT "${SPLKIT_TARGET_FLAGS}")

# A sysroot for the robot's libraries can be given from outside: -DSPLKIT_NAO_SYSROOT=/path.
if(SPLKIT_NAO_SYSROOT)
  set(CMAKE_SYSROOT "${SPLKIT_NAO_SYSROOT}")
  set(CMAKE_FIND_ROOT_PATH "${SPLKIT_NAO_SYSROOT}")
  set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
  set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
  set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
  set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
endif()
