# Google Benchmark micro-benchmarks (make bench). Figures the issues name come from `splkit bench`.
find_package(benchmark REQUIRED)
add_executable(splkit_microbench MemoryBench.cpp)
target_link_libraries(splkit_microbench PRIVATE splkit_framework benchmark::benchmark)
