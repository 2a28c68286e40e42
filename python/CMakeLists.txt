# `import tidesurf`: a pybind11 module (_core, on libtidesurf.so) under a small Python package
# that reads run folders into numpy arrays. Built when Debian's pybind11-dev, python3-dev and
# python3-numpy are present (scripts/setup installs them); skipped with a note otherwise.
# Debian's interpreter, whose numpy and matplotlib scripts/setup installs: a python3 earlier on
# PATH (pyenv, a virtualenv) may have neither. -DPython_EXECUTABLE=... picks another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "tidesurf: no pybind11 (apt-get install pybind11-dev python3-dev): the Python module is not built")
  return()
endif()

# The package is assembled in build/python/tidesurf (PYTHONPATH=build/python).
set(TIDESURF_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "where `import tidesurf` is found in the build tree")
set(TIDESURF_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for (tests run it)")
pybind11_add_module(tidesurf_python MODULE module.cpp)
target_link_libraries(tidesurf_python PRIVATE tidesurf_cli tidesurf_shared tidesurf_warnings)
set_target_properties(tidesurf_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${TIDESURF_PYTHON_DIR}/tidesurf)

file(GLOB _py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tidesurf/*.py)
set(_copied "")
foreach(f IN LISTS _py)
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${TIDESURF_PYTHON_DIR}/tidesurf/${n}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${TIDESURF_PYTHON_DIR}/tidesurf/${n}
                     DEPENDS ${f})
  list(APPEND _copied ${TIDESURF_PYTHON_DIR}/tidesurf/${n})
endforeach()
add_custom_target(tidesurf_python_files ALL DEPENDS ${_copied})
add_dependencies(tidesurf_python tidesurf_python_files)

# Installed beside the libraries: PREFIX/lib/python3/dist-packages/tidesurf (add PREFIX/lib/python3/
# dist-packages to PYTHONPATH unless PREFIX is /usr); the module finds libtidesurf.so by RPATH.
set(TIDESURF_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE PATH
    "where `cmake --install` puts the Python package, relative to the prefix")
file(RELATIVE_PATH _to_lib ${CMAKE_INSTALL_PREFIX}/${TIDESURF_PYTHON_INSTALL_DIR}/tidesurf
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(tidesurf_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_to_lib}")
install(TARGETS tidesurf_python LIBRARY DESTINATION ${TIDESURF_PYTHON_INSTALL_DIR}/tidesurf)
install(FILES ${_py} DESTINATION ${TIDESURF_PYTHON_INSTALL_DIR}/tidesurf)
