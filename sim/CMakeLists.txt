# MuJoCo plumbing: the only library that includes mujoco.h.
add_library(vfsim_sim
  closed_loop.cc
  hand_input.cc
  target_motion.cc
  command_delay.cc
  filters.cc
  ring_monitor.cc
  hand_agent.cc
  kinematics.cc
  mesh_region.cc
  robot_model.cc
  sensor_chain.cc
  tissue.cc
  velocity_servo.cc
)
target_include_directories(vfsim_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vfsim>)
target_link_libraries(vfsim_sim PUBLIC vfsim_controller mujoco::mujoco PRIVATE fcl $<BUILD_INTERFACE:vfsim_warnings>)
set_target_properties(vfsim_sim PROPERTIES EXPORT_NAME sim)

add_subdirectory(render)
