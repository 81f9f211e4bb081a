# An out-of-tree project against the installed vfsim package:
#   cmake --install <vfsim build> --prefix PREFIX
#   cmake -S examples/custom_law -B build-example -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-example && build-example/spring_law examples/custom_law/spring.yaml
#   PREFIX/bin/vfsim run --plugin build-example/libspring_to_path_plugin.so examples/custom_law/spring.yaml
# The plugin alone, with Eigen and the package only: add -DSPRING_PLUGIN_ONLY=ON.
cmake_minimum_required(VERSION 3.18)
project(vfsim_custom_law LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# -DSPRING_PLUGIN_ONLY=ON: the plugin alone, which needs vfsim's `plugin`
# component and Eigen, nothing else (no MuJoCo, yaml-cpp or GL).
option(SPRING_PLUGIN_ONLY "build only the law plugin (vfsim's plugin component: Eigen alone)" OFF)
if(SPRING_PLUGIN_ONLY)
  find_package(vfsim 0.4 REQUIRED COMPONENTS plugin)
  add_library(spring_to_path_plugin MODULE plugin.cc spring_to_path.cc)
  target_link_libraries(spring_to_path_plugin PRIVATE vfsim::plugin)
  return()
endif()

find_package(vfsim 0.4 REQUIRED)

# The law alone needs only the controller interface and the fixtures.
add_library(spring_to_path spring_to_path.cc)
target_link_libraries(spring_to_path PUBLIC vfsim::controller)

# The program: registers the law, loads a scenario that picks it, runs it
# through vfsim's closed loop and reads the ticks in memory: the scenario
# layer and the runs, neither the calibration (NLopt) nor the paper's code.
add_executable(spring_law main.cc)
target_link_libraries(spring_law PRIVATE spring_to_path vfsim::scenario vfsim::experiment)

# The same law as a plugin for every vfsim command (run, sweep, render,
# calibrate, Python): a module built against vfsim::plugin alone, the headers;
# the code it calls is the program's.
add_library(spring_to_path_plugin MODULE plugin.cc spring_to_path.cc)
target_link_libraries(spring_to_path_plugin PRIVATE vfsim::plugin)
