file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS _benches)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${TIDESURF_COMPONENT_LIBS} tidesurf_framework benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE TIDESURF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
endforeach()

# Measurement tools built as targets (not Google Benchmark programs), so the scripts that run
# them build these targets (`cmake --build build/release --target NAME`) instead of keeping
# their own source lists: a tool is built with the project's flags and a half-edited family
# outside the tool's closure cannot break it.
foreach(tool failure_angle/failure_angle failure_angle/bed_profile validation/patch_validation validation/active_energy shortcuts/shortcut_error
             dem_vs_lammps/dem_tools dem_vs_lammps/friction_angle friction/angle_of_repose friction/build_bed
             validation/settle_probe)
  get_filename_component(name ${tool} NAME)
  add_executable(${name} ${tool}.cpp)
  target_link_libraries(${name} PRIVATE ${TIDESURF_COMPONENT_LIBS} tidesurf_framework)
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
endforeach()
