# MuJoCo plumbing: the only library that includes mujoco.h.
add_library(vfsim_sim
  closed_loop.cc
  command_delay.cc
  hand_agent.cc
  kinematics.cc
  robot_model.cc
  sensor_chain.cc
  velocity_servo.cc
)
target_include_directories(vfsim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vfsim_sim PUBLIC vfsim_controller mujoco::mujoco PRIVATE vfsim_warnings)

add_subdirectory(render)
