# vfsim_experiment: running scenarios. One run into a folder or in memory,
# its outputs (ticks.csv, summary.json), sweeps and their designs, shards,
# merge and resume, and plots.
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)

add_library(vfsim_experiment
  experiment.cc
  output_dir.cc
  run_metrics.cc
  summary.cc
  tick_log.cc
  input_log.cc
  tick_columns.cc
  run_plot.cc
  sweep.cc
  sweep_design.cc
  sweep_folder.cc
  study.cc
)
target_compile_definitions(vfsim_experiment PRIVATE VFSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vfsim_experiment PUBLIC vfsim_scenario vfsim_render nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE $<BUILD_INTERFACE:vfsim_warnings>)
set_target_properties(vfsim_experiment PROPERTIES EXPORT_NAME experiment)

# vfsim_calibration: vfsim calibrate, fits and sensitivities over runs. Its
# own target so that NLopt is needed only by what fits (a law written out of
# tree links vfsim_experiment without it).
add_library(vfsim_calibration
  calibration.cc
  calibration_file.cc
  file_formats.cc
  sensitivity.cc
)
target_compile_definitions(vfsim_calibration PRIVATE VFSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vfsim_calibration PUBLIC vfsim_experiment PRIVATE NLopt::nlopt $<BUILD_INTERFACE:vfsim_warnings>)
set_target_properties(vfsim_calibration PROPERTIES EXPORT_NAME calibration)
