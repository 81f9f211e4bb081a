# Benchmarks print figures; they are not tests.
find_package(benchmark REQUIRED)
add_executable(vfsim_controller_bench controller_bench.cc)
target_link_libraries(vfsim_controller_bench PRIVATE vfsim_controller benchmark::benchmark_main vfsim_warnings)

add_executable(vfsim_closed_loop_bench closed_loop_bench.cc)
target_link_libraries(vfsim_closed_loop_bench PRIVATE vfsim_tools vfsim_warnings)
