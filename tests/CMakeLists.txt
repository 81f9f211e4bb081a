# Tests, by label: unit (fast), paper (the paper's findings, Release-speed
# runs), fault (faults injected into runs), render (OSMesa), cli (the vfsim
# program). tools/test runs them all in Release, then all again under
# ASan + UBSan.
find_package(GTest REQUIRED)
include(GoogleTest)

# Where the checkout is (tests/source_tree.h): one file knows it, so that the
# others compile alike in every clone and hit the compiler cache.
add_library(vfsim_source_tree STATIC source_tree.cc)
target_include_directories(vfsim_source_tree PUBLIC ${PROJECT_SOURCE_DIR})
set_source_files_properties(source_tree.cc PROPERTIES COMPILE_DEFINITIONS VFSIM_SOURCE_TREE="${PROJECT_SOURCE_DIR}")
target_link_libraries(vfsim_source_tree PRIVATE vfsim_warnings)

# vfsim_gtest(NAME LABEL label [TIMEOUT s] LIBS libs... SOURCES files...)
function(vfsim_gtest name)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT" "LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} vfsim_source_tree GTest::gtest_main vfsim_warnings)
  set(props LABELS ${T_LABEL})
  if(T_TIMEOUT)
    list(APPEND props TIMEOUT ${T_TIMEOUT})
  endif()
  gtest_discover_tests(${name} PROPERTIES ${props} DISCOVERY_TIMEOUT 60)
endfunction()

# vfsim_cli_test(NAME SCRIPT LABEL TIMEOUT): tests/cli/SCRIPT BUILD/vfsim SOURCE_DIR
function(vfsim_cli_test name script label timeout)
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script} $<TARGET_FILE:vfsim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout})
endfunction()

vfsim_gtest(vfsim_controller_tests LABEL unit LIBS vfsim_controller SOURCES
  controller/admittance_controller_test.cc
  controller/admittance_laws_test.cc
  controller/compensation_supervisor_test.cc
  controller/deviation_error_test.cc
  controller/boundary_test.cc
  controller/number_format_test.cc
  controller/path_test.cc
  controller/surface_test.cc
  controller/virtual_fixture_test.cc
)
# Its own program: it replaces the global operator new to count allocations.
vfsim_gtest(vfsim_controller_alloc_test LABEL unit LIBS vfsim_controller SOURCES controller/no_allocation_test.cc)
vfsim_gtest(vfsim_sim_tests LABEL unit LIBS vfsim_sim SOURCES
  sim/closed_loop_test.cc
  sim/enum_names_test.cc
  sim/hand_agent_test.cc
  sim/kinematics_test.cc
  sim/mesh_region_test.cc
  sim/panda_test.cc
  sim/robot_model_test.cc
  sim/ring_monitor_test.cc
  sim/sensor_chain_test.cc
  sim/velocity_servo_test.cc
)
vfsim_gtest(vfsim_tools_tests LABEL unit LIBS vfsim_tools SOURCES tools/scenario_test.cc tools/law_test.cc tools/sweep_test.cc
  tools/fixture_test.cc tools/anatomy_test.cc tools/study_test.cc)
# One process for the whole suite: its runs are computed once and shared by
# every finding's test (discovered one by one, each would redo them all).
add_executable(vfsim_paper_tests paper/paper_regression_test.cc)
target_link_libraries(vfsim_paper_tests PRIVATE vfsim_tools vfsim_source_tree GTest::gtest_main vfsim_warnings)
add_test(NAME vfsim_paper_findings COMMAND vfsim_paper_tests --gtest_filter=-PaperGap.*)
set_tests_properties(vfsim_paper_findings PROPERTIES LABELS paper TIMEOUT 1200)
# The diagnoses of what the model lacks (their own runs): beside the findings under -j 2.
add_test(NAME vfsim_paper_gap COMMAND vfsim_paper_tests --gtest_filter=PaperGap.*)
set_tests_properties(vfsim_paper_gap PROPERTIES LABELS paper TIMEOUT 1200)
vfsim_gtest(vfsim_calibration_tests LABEL paper TIMEOUT 600 LIBS vfsim_tools SOURCES tools/calibration_test.cc)
vfsim_gtest(vfsim_posterior_tests LABEL paper TIMEOUT 600 LIBS vfsim_tools SOURCES paper/paper_posterior_test.cc)
vfsim_gtest(vfsim_fault_tests LABEL fault TIMEOUT 300 LIBS vfsim_tools SOURCES tools/fault_test.cc)
find_package(SDL2 REQUIRED)
vfsim_gtest(vfsim_live_tests LABEL unit LIBS vfsim_live SDL2::SDL2 SOURCES tools/stream_test.cc tools/gamepad_test.cc)
vfsim_gtest(vfsim_arm_tests LABEL fault TIMEOUT 300 LIBS vfsim_tools SOURCES tools/arm_test.cc tools/replay_test.cc
  tools/npy_test.cc)
vfsim_gtest(vfsim_render_tests LABEL render LIBS vfsim_render ${LODEPNG_LIBRARY} SOURCES sim/render_test.cc)
target_include_directories(vfsim_render_tests PRIVATE ${LODEPNG_INCLUDE_DIR})

vfsim_cli_test(vfsim_cli cli_test.sh cli 300)
vfsim_cli_test(vfsim_bad_inputs bad_input_test.sh cli 600)
vfsim_cli_test(vfsim_sweep_cli sweep_test.sh cli 300)
vfsim_cli_test(vfsim_render_cli render_test.sh render 300)
vfsim_cli_test(vfsim_anatomy_meshes anatomy_meshes_test.sh cli 120)
vfsim_cli_test(vfsim_live_cli live_test.sh render 300)
vfsim_cli_test(vfsim_study_live study_live_test.sh render 300)
vfsim_cli_test(vfsim_layout layout_test.sh unit 30)

# Law plugins built as a user builds one (vfsim_plugin only: headers, no
# library): the example's spring law, and one marked for another version.
add_library(vfsim_test_spring_plugin MODULE ${PROJECT_SOURCE_DIR}/examples/custom_law/plugin.cc
            ${PROJECT_SOURCE_DIR}/examples/custom_law/spring_to_path.cc)
add_library(vfsim_test_other_version_plugin MODULE plugins/other_version.cc)
# A decoy of this version's mark ahead of a real one for another; and two marks in the mark's section.
add_library(vfsim_test_decoy_plugin MODULE plugins/decoy_mark.cc)
add_library(vfsim_test_two_marks_plugin MODULE plugins/decoy_mark.cc)
target_compile_definitions(vfsim_test_two_marks_plugin PRIVATE DECOY_TWO_MARKS)
foreach(plugin vfsim_test_spring_plugin vfsim_test_other_version_plugin vfsim_test_decoy_plugin vfsim_test_two_marks_plugin)
  target_link_libraries(${plugin} PRIVATE vfsim_plugin)
endforeach()
add_test(NAME vfsim_plugins COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/plugin_test.sh $<TARGET_FILE:vfsim> ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE:vfsim_test_spring_plugin> $<TARGET_FILE:vfsim_test_other_version_plugin>
         $<TARGET_FILE:vfsim_test_decoy_plugin> $<TARGET_FILE:vfsim_test_two_marks_plugin>)
set_tests_properties(vfsim_plugins PROPERTIES LABELS cli TIMEOUT 300)
# The generated field table and JSON Schema against the committed ones, and
# the schema through Debian's python3-jsonschema (Debian's own Python, always).
add_test(NAME vfsim_schema COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/schema_test.py
         $<TARGET_FILE:vfsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(vfsim_schema PROPERTIES LABELS cli TIMEOUT 120)
# Every README's relative links resolve; the Quickstart's scripts and every
# `build/vfsim` line of a README parse (vfsim --dry-run).
add_test(NAME vfsim_readmes COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_test.py
         $<TARGET_FILE:vfsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(vfsim_readmes PROPERTIES LABELS cli TIMEOUT 120)

if(VFSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The Python package (python/), with Debian's /usr/bin/python3.
if(TARGET vfsim_python)
  add_test(NAME vfsim_python COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/python/tests -v)
  set_tests_properties(vfsim_python PROPERTIES LABELS cli TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VFSIM=$<TARGET_FILE:vfsim>;VFSIM_SOURCE=${PROJECT_SOURCE_DIR};VFSIM_TEST_PLUGIN=$<TARGET_FILE:vfsim_test_spring_plugin>")
endif()
add_test(NAME vfsim_study COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_test.py
         $<TARGET_FILE:vfsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(vfsim_study PROPERTIES LABELS cli TIMEOUT 600)
