# vfsim: a simulation testbed for cooperative surgical robots guided by virtual
# fixtures (Castillo-Cruces & Wahrburg, Robotica 2009). Debian 12 packages only.
cmake_minimum_required(VERSION 3.18)
project(vfsim VERSION 0.4.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The libraries also go into the Python extension (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VFSIM_WERROR "Treat compiler warnings as errors" OFF)
option(VFSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VFSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Every target of ours gets the same warnings; -Werror where CI asks for it.
add_library(vfsim_warnings INTERFACE)
target_compile_options(vfsim_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${VFSIM_WERROR}>:-Werror>)

option(VFSIM_FUZZ "Build the libFuzzer targets (clang only): ASan + UBSan + fuzzer coverage everywhere" OFF)
if(VFSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VFSIM_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(VFSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(mujoco 2.2 REQUIRED)
find_package(fcl 0.7 REQUIRED)  # sim/mesh_region: distances to anatomy's meshes
include(GNUInstallDirs)

add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(tools/scenario)
add_subdirectory(tools/experiment)
add_subdirectory(tools/paper)
add_subdirectory(tools/live)
add_subdirectory(tools/vfsim)
option(VFSIM_PYTHON "Build the Python package (python/: pybind11, /usr/bin/python3)" ON)
if(VFSIM_PYTHON)
  add_subdirectory(python)
endif()

# cmake --install: the libraries, their headers (include/vfsim/...), the
# vfsim program, the models and a CMake package (find_package(vfsim)).
include(CMakePackageConfigHelpers)
# The package's components, each its own export set, so that a consumer
# finds only what it asks for (cmake/vfsimConfig.cmake.in): a law plugin
# needs Eigen alone, `live` alone pulls GLFW and SDL2.
set(VFSIM_EXPORT_SETS
  "Controller:vfsim_controller vfsim_plugin"
  "Stream:vfsim_stream"
  "Run:vfsim_sim vfsim_render vfsim_scenario vfsim_experiment"
  "Calibration:vfsim_calibration vfsim_paper vfsim_tools"
  "Live:vfsim_live"
  "Cli:vfsim_cli")
set(VFSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vfsim)
foreach(entry ${VFSIM_EXPORT_SETS})
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 set_name)
  list(GET parts 1 set_targets)
  separate_arguments(set_targets)
  install(TARGETS ${set_targets} EXPORT vfsim${set_name}Targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT vfsim${set_name}Targets NAMESPACE vfsim:: DESTINATION ${VFSIM_CMAKE_DIR})
endforeach()
install(TARGETS vfsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir controller sim sim/render tools/scenario tools/experiment tools/paper tools/live tools/vfsim)
  file(GLOB headers ${dir}/*.h)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vfsim/${dir})
endforeach()
set(VFSIM_INSTALL_MODELS ${CMAKE_INSTALL_DATADIR}/vfsim/models)
install(DIRECTORY models/ DESTINATION ${VFSIM_INSTALL_MODELS})
configure_package_config_file(cmake/vfsimConfig.cmake.in ${PROJECT_BINARY_DIR}/vfsimConfig.cmake
                              INSTALL_DESTINATION ${VFSIM_CMAKE_DIR} PATH_VARS VFSIM_INSTALL_MODELS)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vfsimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vfsimConfig.cmake ${PROJECT_BINARY_DIR}/vfsimConfigVersion.cmake
        DESTINATION ${VFSIM_CMAKE_DIR})

include(CTest)
if(VFSIM_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(BUILD_TESTING)
  add_subdirectory(tests)
endif()
