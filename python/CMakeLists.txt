# The Python package `vfsim` (pybind11) for Debian's /usr/bin/python3:
# build/python/vfsim/ is importable from the build tree (PYTHONPATH=build/python),
# and `cmake --install` puts it in VFSIM_PYTHON_INSTALL_DIR under the prefix.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the package is built for (Debian's)")
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(package_dir ${PROJECT_BINARY_DIR}/python/vfsim)
pybind11_add_module(vfsim_python MODULE vfsim_module.cc)
target_link_libraries(vfsim_python PRIVATE vfsim_tools vfsim_warnings)
target_compile_definitions(vfsim_python PRIVATE VFSIM_VERSION="${PROJECT_VERSION}")
set_target_properties(vfsim_python PROPERTIES OUTPUT_NAME _vfsim LIBRARY_OUTPUT_DIRECTORY ${package_dir})
# The pure-Python part beside the extension, copied whenever it changes.
add_custom_command(OUTPUT ${package_dir}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/vfsim/__init__.py ${package_dir}/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vfsim/__init__.py)
add_custom_target(vfsim_python_files ALL DEPENDS ${package_dir}/__init__.py)
add_dependencies(vfsim_python vfsim_python_files)

# /usr/local/lib/python3.11/dist-packages for the default prefix: on Debian's sys.path.
set(VFSIM_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "where cmake --install puts the Python package, under the prefix")
install(TARGETS vfsim_python LIBRARY DESTINATION ${VFSIM_PYTHON_INSTALL_DIR}/vfsim)
install(FILES vfsim/__init__.py DESTINATION ${VFSIM_PYTHON_INSTALL_DIR}/vfsim)
