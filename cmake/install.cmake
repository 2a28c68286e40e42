# The shared libraries and `cmake --install`: what a downstream project (find_package(tidesurf))
# and the Python module link. Included from the top-level CMakeLists.txt after the targets.
#
#   libtidesurf.so      the framework and every component family (the same objects as the
#                       tidesurf binary); its component types register when it is loaded
#   libtidesurf_cli.so  the command line as tidesurf::cli::main (apps/cli.hpp)
#
# Installed: bin/tidesurf, lib/libtidesurf*.so, include/tidesurf/{framework,components,apps}/,
# share/tidesurf/{scenarios,data,scripts/plots}, lib/cmake/tidesurf/ (config, version, targets).
include(CMakePackageConfigHelpers)

# The DEM engine is a static library (CMakeLists.txt); its objects go in like the families'.
set(_tidesurf_objects $<TARGET_OBJECTS:tidesurf_framework> $<TARGET_OBJECTS:tidesurf_dem_engine>)
foreach(lib IN LISTS TIDESURF_COMPONENT_LIBS)
  list(APPEND _tidesurf_objects $<TARGET_OBJECTS:${lib}>)
endforeach()
add_library(tidesurf_shared SHARED ${_tidesurf_objects})
add_library(tidesurf::tidesurf ALIAS tidesurf_shared)
set_target_properties(tidesurf_shared PROPERTIES OUTPUT_NAME tidesurf EXPORT_NAME tidesurf
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# Headers are included as "framework/x.hpp", "components/<family>/x.hpp"; they need Eigen and
# nlohmann_json only (no header includes yaml-cpp, VTK, CGAL, SUNDIALS or ERFA), so those stay
# private and a downstream project does not have to find them.
target_include_directories(tidesurf_shared INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tidesurf>)
target_link_libraries(tidesurf_shared PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp OpenMP::OpenMP_CXX SUNDIALS::cvode CGAL::CGAL ${VTK_LIBRARIES} ZLIB::ZLIB
                              ${ERFA_LIBRARY})
target_compile_features(tidesurf_shared INTERFACE cxx_std_17)

add_library(tidesurf_cli SHARED $<TARGET_OBJECTS:tidesurf_cli_code>)
add_library(tidesurf::cli ALIAS tidesurf_cli)
set_target_properties(tidesurf_cli PROPERTIES EXPORT_NAME cli VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR} INSTALL_RPATH "$ORIGIN")
target_link_libraries(tidesurf_cli PUBLIC tidesurf_shared PRIVATE yaml-cpp)
if(MPI_CXX_FOUND)
  target_link_libraries(tidesurf_cli PRIVATE MPI::MPI_CXX)
endif()

install(TARGETS tidesurf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS tidesurf_shared tidesurf_cli EXPORT tidesurfTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tidesurf)
foreach(dir framework components apps)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tidesurf
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
# Scenarios name their data as ../data/..., so both go side by side; the figure scripts are
# found beside the installed binary or library (components/output/plot_script.cpp).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scenarios ${CMAKE_SOURCE_DIR}/data DESTINATION ${CMAKE_INSTALL_DATADIR}/tidesurf)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scripts/plots DESTINATION ${CMAKE_INSTALL_DATADIR}/tidesurf/scripts
        FILES_MATCHING PATTERN "*.py")

set(TIDESURF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tidesurf)
install(EXPORT tidesurfTargets NAMESPACE tidesurf:: DESTINATION ${TIDESURF_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/tidesurfConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/tidesurfConfig.cmake INSTALL_DESTINATION ${TIDESURF_CMAKE_DIR}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
# 0.x: a minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/tidesurfConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/tidesurfConfig.cmake ${CMAKE_BINARY_DIR}/tidesurfConfigVersion.cmake
        DESTINATION ${TIDESURF_CMAKE_DIR})
