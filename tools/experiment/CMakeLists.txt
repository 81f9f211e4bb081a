# vfsim_experiment: running scenarios. One run into a folder or in memory,
# its outputs (ticks.csv, summary.json), sweeps and their designs, shards,
# merge and resume, calibration (NLopt, private to this library) and plots.
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)

add_library(vfsim_experiment
  calibration.cc
  experiment.cc
  output_dir.cc
  sensitivity.cc
  run_output.cc
  run_plot.cc
  sweep.cc
)
target_compile_definitions(vfsim_experiment PRIVATE VFSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vfsim_experiment PUBLIC vfsim_scenario vfsim_render nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE NLopt::nlopt $<BUILD_INTERFACE:vfsim_warnings>)
set_target_properties(vfsim_experiment PROPERTIES EXPORT_NAME experiment)
