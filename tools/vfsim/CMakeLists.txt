# The vfsim program: scenarios, running and sweeping them, the paper's report.
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

find_package(NLopt REQUIRED)

# The commit the program is built from, looked up at every build.
set(build_info ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc)
add_custom_target(vfsim_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${build_info} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${build_info}
  COMMENT "vfsim: the build's git commit")

add_library(vfsim_tools
  ${build_info}
  calibration.cc
  experiment.cc
  law_registry.cc
  paper_findings.cc
  paper_figures.cc
  paper_report.cc
  run_output.cc
  run_plot.cc
  scenario.cc
  scenario_reader.cc
  scenario_schema.cc
  schema.cc
  sha256.cc
  sweep.cc
)
add_dependencies(vfsim_tools vfsim_build_info)
target_include_directories(vfsim_tools PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vfsim>)
# The source tree (scenarios/paper, results/, models/ while it exists) for the
# library and, in the build tree only, for the tests; the installed models as
# the fallback of an installed library.
target_compile_definitions(vfsim_tools PUBLIC $<BUILD_INTERFACE:VFSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}">
                           PRIVATE VFSIM_VERSION="${PROJECT_VERSION}"
                           VFSIM_INSTALLED_MODELS="${CMAKE_INSTALL_FULL_DATADIR}/vfsim/models")
target_link_libraries(vfsim_tools PUBLIC vfsim_sim vfsim_render yaml-cpp nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE NLopt::nlopt $<BUILD_INTERFACE:vfsim_warnings>)
set_target_properties(vfsim_tools PROPERTIES EXPORT_NAME tools)

add_executable(vfsim vfsim_main.cc)
target_link_libraries(vfsim PRIVATE vfsim_tools CLI11::CLI11 vfsim_warnings)
target_compile_definitions(vfsim PRIVATE VFSIM_VERSION="${PROJECT_VERSION}")
# build/vfsim, where the README and the scripts say it is.
set_target_properties(vfsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
