# Benchmarks print figures; they are not tests.
find_package(benchmark REQUIRED)
add_executable(vfsim_controller_bench controller_bench.cc)
target_link_libraries(vfsim_controller_bench PRIVATE vfsim_controller benchmark::benchmark_main vfsim_warnings)

add_executable(vfsim_closed_loop_bench closed_loop_bench.cc)
target_link_libraries(vfsim_closed_loop_bench PRIVATE vfsim_tools vfsim_source_tree vfsim_warnings)

# Rendering against MuJoCo's own sample recorder, built here from the Debian
# package's copy with -DMJ_OSMESA, exactly as the sample's Makefile does.
set(VFSIM_MUJOCO_SAMPLES /usr/share/doc/libmujoco-samples/examples)
if(EXISTS ${VFSIM_MUJOCO_SAMPLES}/record.cc)
  find_library(OSMESA_LIBRARY OSMesa REQUIRED)
  add_executable(mujoco_sample_record ${VFSIM_MUJOCO_SAMPLES}/record.cc)
  target_compile_definitions(mujoco_sample_record PRIVATE MJ_OSMESA)
  target_include_directories(mujoco_sample_record PRIVATE ${VFSIM_MUJOCO_SAMPLES})
  target_link_libraries(mujoco_sample_record PRIVATE mujoco::mujoco ${OSMESA_LIBRARY})
  add_executable(vfsim_render_bench render_bench.cc)
  # It runs the recorder from its own folder: a build path in its -D flags would miss the compiler cache.
  set_target_properties(mujoco_sample_record PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(vfsim_render_bench PRIVATE vfsim_tools vfsim_source_tree vfsim_warnings)
  add_dependencies(vfsim_render_bench mujoco_sample_record)
else()
  message(STATUS "libmujoco-samples not installed: no vfsim_render_bench")
endif()

# A mesh boundary's query against a tick of the drill-guide run.
add_executable(vfsim_mesh_bench mesh_bench.cc)
target_link_libraries(vfsim_mesh_bench PRIVATE vfsim_tools vfsim_source_tree vfsim_warnings)
