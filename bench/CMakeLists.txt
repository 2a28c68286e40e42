file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS _benches)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${TIDESURF_COMPONENT_LIBS} tidesurf_framework benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE TIDESURF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
endforeach()

# Measurement tools built as targets (not Google Benchmark programs): each folder's tool.
add_executable(failure_angle failure_angle/failure_angle.cpp)
target_link_libraries(failure_angle PRIVATE ${TIDESURF_COMPONENT_LIBS} tidesurf_framework)
vtk_module_autoinit(TARGETS failure_angle MODULES ${VTK_LIBRARIES})
