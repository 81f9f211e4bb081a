# libFuzzer targets; built only with -DVFSIM_FUZZ=ON and clang (tools/test).
add_executable(vfsim_scenario_fuzz scenario_fuzz.cc)
target_link_libraries(vfsim_scenario_fuzz PRIVATE vfsim_tools vfsim_warnings)
target_link_options(vfsim_scenario_fuzz PRIVATE -fsanitize=fuzzer)
add_executable(vfsim_stream_fuzz stream_fuzz.cc)
target_link_libraries(vfsim_stream_fuzz PRIVATE vfsim_stream vfsim_warnings)
target_link_options(vfsim_stream_fuzz PRIVATE -fsanitize=fuzzer)
