# Tests. Label 'unit': fast, run again under ASan+UBSan by tools/test.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(vfsim_controller_tests
  controller/admittance_controller_test.cc
  controller/admittance_laws_test.cc
  controller/compensation_supervisor_test.cc
  controller/deviation_error_test.cc
  controller/virtual_fixture_test.cc
)
target_link_libraries(vfsim_controller_tests PRIVATE vfsim_controller GTest::gtest_main vfsim_warnings)
gtest_discover_tests(vfsim_controller_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Its own program: it replaces the global operator new to count allocations.
add_executable(vfsim_controller_alloc_test controller/no_allocation_test.cc)
target_link_libraries(vfsim_controller_alloc_test PRIVATE vfsim_controller GTest::gtest_main vfsim_warnings)
gtest_discover_tests(vfsim_controller_alloc_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(vfsim_sim_tests
  sim/closed_loop_test.cc
  sim/hand_agent_test.cc
  sim/kinematics_test.cc
  sim/robot_model_test.cc
  sim/sensor_chain_test.cc
  sim/velocity_servo_test.cc
)
target_link_libraries(vfsim_sim_tests PRIVATE vfsim_sim GTest::gtest_main vfsim_warnings)
target_compile_definitions(vfsim_sim_tests PRIVATE VFSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
gtest_discover_tests(vfsim_sim_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(vfsim_tools_tests tools/scenario_test.cc)
target_link_libraries(vfsim_tools_tests PRIVATE vfsim_tools GTest::gtest_main vfsim_warnings)
gtest_discover_tests(vfsim_tools_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The paper's findings on its scenarios: Release-speed simulation, label 'paper'.
add_executable(vfsim_paper_tests paper/paper_regression_test.cc)
target_link_libraries(vfsim_paper_tests PRIVATE vfsim_tools GTest::gtest_main vfsim_warnings)
gtest_discover_tests(vfsim_paper_tests PROPERTIES LABELS paper TIMEOUT 600 DISCOVERY_TIMEOUT 60)

add_test(NAME vfsim_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:vfsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(vfsim_cli PROPERTIES LABELS cli TIMEOUT 300)

if(VFSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Offscreen rendering (OSMesa): label 'render'.
add_executable(vfsim_render_tests sim/render_test.cc)
target_link_libraries(vfsim_render_tests PRIVATE vfsim_render GTest::gtest_main vfsim_warnings)
target_include_directories(vfsim_render_tests PRIVATE ${LODEPNG_INCLUDE_DIR})
target_link_libraries(vfsim_render_tests PRIVATE ${LODEPNG_LIBRARY})
target_compile_definitions(vfsim_render_tests PRIVATE VFSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
gtest_discover_tests(vfsim_render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)
add_test(NAME vfsim_render_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_test.sh $<TARGET_FILE:vfsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(vfsim_render_cli PROPERTIES LABELS render TIMEOUT 300)

# Faults injected into runs: label 'fault'.
add_executable(vfsim_fault_tests tools/fault_test.cc)
target_link_libraries(vfsim_fault_tests PRIVATE vfsim_tools GTest::gtest_main vfsim_warnings)
gtest_discover_tests(vfsim_fault_tests PROPERTIES LABELS fault TIMEOUT 300 DISCOVERY_TIMEOUT 60)
add_test(NAME vfsim_bad_inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_test.sh $<TARGET_FILE:vfsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(vfsim_bad_inputs PROPERTIES LABELS cli TIMEOUT 600)
