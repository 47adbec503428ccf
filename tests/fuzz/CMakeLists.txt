# libFuzzer targets (clang only): bad input must be an error, never a crash. `make fuzz` runs each for a
# bounded time from the seed corpus in corpus/<target>/.
foreach(target IN ITEMS ConfigFuzz MethodCallFuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE splkit_app splkit_modules)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The plain libraries' targets link only their library.
foreach(target IN ITEMS GameControllerFuzz TeamMessageFuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE splkit_teamcomm)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
