# Benchmarks print figures; they are not tests.
find_package(benchmark REQUIRED)
add_executable(vfsim_controller_bench controller_bench.cc)
target_link_libraries(vfsim_controller_bench PRIVATE vfsim_controller benchmark::benchmark_main vfsim_warnings)
