# vfsim_scenario: the scenario format and what reads it. The schema (each
# field declared once), the layered reader with file:line messages, the
# loader, the law registry and the provenance (SHA-256, the build's commit).
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The commit the program is built from, looked up at every build.
set(build_info ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc)
add_custom_target(vfsim_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${build_info} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${build_info}
  COMMENT "vfsim: the build's git commit")

add_library(vfsim_scenario
  ${build_info}
  file_kind.cc
  fit_file.cc
  law_plugins.cc
  paper_values.cc
  law_registry.cc
  scenario.cc
  scenario_reader.cc
  scenario_schema.cc
  schema.cc
  sha256.cc
  source_dir.cc
  text_file.cc
)
add_dependencies(vfsim_scenario vfsim_build_info)
target_include_directories(vfsim_scenario PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vfsim>)
# The source tree (scenarios/paper, results/, models/ while it exists), known
# to source_dir.cc alone (vfsim::SourceDir): a path in every file's -D flags
# would make each clone miss the compiler cache. The installed models are the
# fallback of an installed library.
set_source_files_properties(source_dir.cc PROPERTIES COMPILE_DEFINITIONS VFSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(vfsim_scenario PRIVATE VFSIM_VERSION="${PROJECT_VERSION}"
                           VFSIM_INSTALLED_MODELS="${CMAKE_INSTALL_FULL_DATADIR}/vfsim/models")
target_link_libraries(vfsim_scenario PUBLIC vfsim_sim yaml-cpp ${CMAKE_DL_LIBS}
                      PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:vfsim_warnings>)
set_target_properties(vfsim_scenario PROPERTIES EXPORT_NAME scenario)

# vfsim::plugin: what a law plugin builds against (tools/scenario/law_plugin.h):
# the headers and the version it is built for, no library: the code it calls
# is the host's (the vfsim program exports it; so does the Python module).
add_library(vfsim_plugin INTERFACE)
target_include_directories(vfsim_plugin INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vfsim>)
target_link_libraries(vfsim_plugin INTERFACE Eigen3::Eigen)
target_compile_definitions(vfsim_plugin INTERFACE VFSIM_PLUGIN_BUILT_FOR="${PROJECT_VERSION}")
set_target_properties(vfsim_plugin PROPERTIES EXPORT_NAME plugin)
