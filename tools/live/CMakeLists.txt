# vfsim_live: `vfsim live`, a person as the hand (README, "Be the hand"): the
# stream device's protocol and socket, the paced loop and the window (GLFW;
# MuJoCo's renderer on the window's own GL, never OSMesa).
find_package(glfw3 3.3 REQUIRED)  # libglfw3-dev
add_library(vfsim_live stream.cc live.cc)
target_link_libraries(vfsim_live PUBLIC vfsim_experiment PRIVATE glfw $<BUILD_INTERFACE:vfsim_warnings>)
set_target_properties(vfsim_live PROPERTIES EXPORT_NAME live)
