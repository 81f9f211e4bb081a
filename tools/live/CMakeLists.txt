# vfsim_live: `vfsim live`, a person as the hand (README, "Be the hand"): the
# paced loop and the window (GLFW; MuJoCo's renderer on the window's own GL,
# never OSMesa). vfsim_stream: the stream device's format and socket, alone
# (no GL) so that its parser can be fuzzed.
find_package(glfw3 3.3 REQUIRED)  # libglfw3-dev
find_package(Threads REQUIRED)
add_library(vfsim_stream stream.cc)
target_link_libraries(vfsim_stream PUBLIC vfsim_controller Threads::Threads PRIVATE $<BUILD_INTERFACE:vfsim_warnings>)
target_include_directories(vfsim_stream PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vfsim>)
set_target_properties(vfsim_stream PROPERTIES EXPORT_NAME stream)
find_package(SDL2 REQUIRED)       # libsdl2-dev: the gamepad device
find_library(SPNAV_LIBRARY spnav REQUIRED)  # libspnav-dev: the SpaceMouse device (through spacenavd)
add_library(vfsim_live live.cc gamepad.cc spacemouse.cc)
target_link_libraries(vfsim_live PUBLIC vfsim_experiment vfsim_stream PRIVATE glfw SDL2::SDL2 ${SPNAV_LIBRARY}
                      $<BUILD_INTERFACE:vfsim_warnings>)
set_target_properties(vfsim_live PROPERTIES EXPORT_NAME live)
