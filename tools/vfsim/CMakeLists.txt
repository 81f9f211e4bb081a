# The vfsim program: the command line over the libraries of tools/scenario,
# tools/experiment and tools/paper.
find_package(CLI11 REQUIRED)

# vfsim::tools: every library of the program, for code written against the
# package before the libraries were split (an alias of them all).
add_library(vfsim_tools INTERFACE)
target_link_libraries(vfsim_tools INTERFACE vfsim_scenario vfsim_experiment vfsim_calibration vfsim_paper)
set_target_properties(vfsim_tools PROPERTIES EXPORT_NAME tools)

# vfsim::cli: the command line as vfsim::Main(argc, argv), for programs that
# register their own laws and keep every command.
add_library(vfsim_cli cli.cc)
target_link_libraries(vfsim_cli PUBLIC vfsim_tools PRIVATE vfsim_live CLI11::CLI11 $<BUILD_INTERFACE:vfsim_warnings>)
target_compile_definitions(vfsim_cli PRIVATE VFSIM_VERSION="${PROJECT_VERSION}")
set_target_properties(vfsim_cli PROPERTIES EXPORT_NAME cli)

add_executable(vfsim vfsim_main.cc)
target_link_libraries(vfsim PRIVATE vfsim_cli vfsim_warnings)
# build/vfsim, where the README and the scripts say it is.
set_target_properties(vfsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Law plugins (tools/scenario/law_plugin.h) call vfsim's code in the program.
set_target_properties(vfsim PROPERTIES ENABLE_EXPORTS ON)
