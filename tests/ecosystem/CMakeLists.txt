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
