# The virtual-fixture control laws: pure Eigen, no MuJoCo, no I/O.
add_library(vfsim_controller
  admittance_controller.cc
  admittance_laws.cc
  boundary.cc
  compensation_supervisor.cc
  deviation_error.cc
  parameter_check.cc
  path.cc
  surface.cc
  virtual_fixture.cc
)
target_include_directories(vfsim_controller PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vfsim>)
target_link_libraries(vfsim_controller PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:vfsim_warnings>)
set_target_properties(vfsim_controller PROPERTIES EXPORT_NAME controller)
