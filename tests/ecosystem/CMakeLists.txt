# Checks of what sits around the C++ core, driven by shell and Python: the cluster scripts
# (examples/cluster/), the Python module, the installed CMake package, the ParaView views'
# data access. Each skips (exit 77) with a message when its tool is missing.
add_test(NAME cluster_scripts
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_scripts.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:tidesurf>
                 ${CMAKE_CURRENT_BINARY_DIR}/cluster_work)
set_tests_properties(cluster_scripts PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 ENVIRONMENT "TIDESURF_QUIET=1")
# The ParaView views (examples/paraview/tidesurf_views.py) read with VTK's own Python reader,
# Debian's python3 (a pyenv python3 on PATH lacks python3-vtk9).
find_program(TIDESURF_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(TIDESURF_DEBIAN_PYTHON)
  add_test(NAME paraview_views
           COMMAND ${TIDESURF_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paraview_views.py ${CMAKE_SOURCE_DIR}
                   $<TARGET_FILE:tidesurf> ${CMAKE_CURRENT_BINARY_DIR}/paraview_work)
  set_tests_properties(paraview_views PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT "TIDESURF_QUIET=1")
endif()

# `import tidesurf` (python/): runs the trajectory scenario and checks the perigee, describe
# and field against the binary. Skips when the module was not built (no pybind11).
if(TARGET tidesurf_python)
  add_test(NAME python_module
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${TIDESURF_PYTHON_DIR} TIDESURF_QUIET=1
                   ${TIDESURF_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_module.py ${CMAKE_SOURCE_DIR} $<TARGET_FILE:tidesurf>
                   ${CMAKE_CURRENT_BINARY_DIR}/python_work)
  add_test(NAME python_slope_change_example
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${TIDESURF_PYTHON_DIR} TIDESURF_QUIET=1
                   ${TIDESURF_PYTHON_EXECUTABLE} ${CMAKE_SOURCE_DIR}/examples/python/slope_change.py --quick
                   --out ${CMAKE_CURRENT_BINARY_DIR}/python_example)
else()
  add_test(NAME python_module COMMAND ${CMAKE_COMMAND} -E echo "SKIP: the Python module was not built (no pybind11-dev)")
  set_tests_properties(python_module PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:")
endif()
set_tests_properties(python_module PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# cmake --install into a temporary prefix, then examples/downstream (a new gravity component
# from outside the sources) built against it with find_package(tidesurf) and run.
add_test(NAME install_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_package.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install_work "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(install_package PROPERTIES TIMEOUT 600
                     ENVIRONMENT "TIDESURF_QUIET=1;TIDESURF_TEST_PYTHON=${TIDESURF_PYTHON_EXECUTABLE}")
