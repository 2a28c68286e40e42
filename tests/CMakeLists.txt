find_package(GTest REQUIRED)
include(GoogleTest)

# Tests find their fixtures and the built binary through these.
set(TIDESURF_TEST_DEFS TIDESURF_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
    TIDESURF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# A unit-test folder named after a family links that family's closure in the family graph
# (CMakeLists.txt), so its tests build without the families it does not depend on; a folder
# whose tests run scenarios through the registry (they include framework/runner.hpp or
# scenario.hpp) and integration link every family; framework links none.
file(GLOB _dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/* ${CMAKE_CURRENT_SOURCE_DIR}/integration)
foreach(dir IN LISTS _dirs)
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(name ${dir} NAME)
  file(GLOB _src CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT _src)
    continue()
  endif()
  add_executable(test_${name} ${_src})
  set(_runs_scenarios FALSE)
  foreach(f IN LISTS _src)
    file(STRINGS ${f} _hit REGEX "#include \"framework/(runner|scenario)\\.hpp\"")
    if(_hit)
      set(_runs_scenarios TRUE)
    endif()
  endforeach()
  if(name STREQUAL "framework")
    set(_links tidesurf_framework)  # its tests bring their own toy components
  elseif(name IN_LIST TIDESURF_FAMILIES AND NOT _runs_scenarios)
    tidesurf_family_closure(_families TIDESURF_FAMILY_DEPS_ ${name})
    set(_links tidesurf_framework)
    foreach(f IN LISTS _families)
      list(APPEND _links tidesurf_${f})
    endforeach()
  else()
    set(_links ${TIDESURF_COMPONENT_LIBS} tidesurf_framework)
    add_dependencies(test_${name} tidesurf)
    target_compile_definitions(test_${name} PRIVATE TIDESURF_BINARY="$<TARGET_FILE:tidesurf>")
  endif()
  target_link_libraries(test_${name} PRIVATE ${_links} SUNDIALS::cvode CGAL::CGAL ${VTK_LIBRARIES}
                        GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE ${TIDESURF_TEST_DEFS})
  vtk_module_autoinit(TARGETS test_${name} MODULES ${VTK_LIBRARIES})
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 120 PROPERTIES ENVIRONMENT "TIDESURF_QUIET=1")
endforeach()

# The family graph holds: no family includes a header of one it does not link.
set(_graph "")
foreach(f IN LISTS TIDESURF_FAMILIES)
  string(REPLACE ";" "," _deps "${TIDESURF_FAMILY_DEPS_${f}}")
  string(APPEND _graph "${f}=${_deps}|")
endforeach()
# And the DEM engine (CMakeLists.txt, tidesurf_dem_engine) includes only itself, its header-only
# framework headers, the standard library, Eigen, OpenMP and zlib.
string(REPLACE ";" "|" _engine_headers "${TIDESURF_DEM_ENGINE_FRAMEWORK_HEADERS}")
add_test(NAME family_includes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} "-DGRAPH=${_graph}"
                 -DENGINE_DIR=components/dem/engine "-DENGINE_HEADERS=${_engine_headers}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/family_graph/check_family_includes.cmake)

# The DEM engine links neither the framework, VTK nor yaml-cpp: its link closure, and a program
# that links the engine alone (an engine that needed a framework or VTK symbol would not link).
tidesurf_link_closure(_engine_links tidesurf_dem_engine)
string(REPLACE ";" "|" _engine_links "${_engine_links}")
add_test(NAME dem_engine_links
         COMMAND ${CMAKE_COMMAND} "-DLINKS=${_engine_links}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/family_graph/check_engine_links.cmake)
add_executable(test_dem_engine_alone ${CMAKE_CURRENT_SOURCE_DIR}/dem_engine/test_engine_alone.cpp)
target_link_libraries(test_dem_engine_alone PRIVATE tidesurf_dem_engine GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_dem_engine_alone DISCOVERY_TIMEOUT 120)

# The contact law's loop compiled to vector code on an AVX2 machine (tests/build_checks: it ran
# scalar unnoticed on 12-21); skipped without AVX2 or -march=native.
add_test(NAME contact_law_vectorised
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_checks/check_contact_law_vectorised.sh
                 $<TARGET_FILE:tidesurf_dem_engine> ${TIDESURF_NATIVE})
set_tests_properties(contact_law_vectorised PROPERTIES SKIP_RETURN_CODE 77)

# Checks of examples/, the Python module and the installed package (shell and Python drivers).
add_subdirectory(ecosystem)

# The validation table's summary script (bench/validation/summarize.py) on a synthetic results
# file whose verdicts are known (the docs' near-failure table is written by it).
find_program(TIDESURF_PYTHON3 python3)
if(TIDESURF_PYTHON3)
  add_test(NAME validation_summary
           COMMAND ${TIDESURF_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bench/test_validation_summary.py)
  # The seed's statements beside a study run (scripts/plots/seed_statements.py, which writes
  # docs/results-apophis.md's point-by-point table), on a synthetic run whose verdicts are known.
  add_test(NAME seed_statements
           COMMAND ${TIDESURF_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bench/test_seed_statements.py)
  # The table's figures copied into docs/ with their provenance (scripts/plots/publish_table_figures.sh).
  add_test(NAME publish_table_figures
           COMMAND ${TIDESURF_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bench/test_publish_table_figures.py)
  # The table store's walls per slope class and its movers beside their drive (bench/table_*.py).
  add_test(NAME table_tools
           COMMAND ${TIDESURF_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bench/test_table_tools.py)
endif()

# Fuzz harnesses (tests/fuzz): one ordinary program replays each committed corpus as a ctest
# test on every build; with -DTIDESURF_FUZZ=ON and clang each harness is also a libFuzzer
# binary (bench/fuzz.md has the long-run command).
set(_fuzz_harnesses scenario mesh table tape bed)
set(_fuzz_links ${TIDESURF_COMPONENT_LIBS} tidesurf_framework SUNDIALS::cvode CGAL::CGAL ${VTK_LIBRARIES})
set(_fuzz_sources)
foreach(h IN LISTS _fuzz_harnesses)
  list(APPEND _fuzz_sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${h}.cpp)
endforeach()
add_executable(fuzz_replay ${_fuzz_sources} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay_main.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/make_seeds.cpp)
target_compile_definitions(fuzz_replay PRIVATE TIDESURF_FUZZ_REPLAY)
target_link_libraries(fuzz_replay PRIVATE ${_fuzz_links})
vtk_module_autoinit(TARGETS fuzz_replay MODULES ${VTK_LIBRARIES})
foreach(h IN LISTS _fuzz_harnesses)
  add_test(NAME FuzzReplay.${h} COMMAND fuzz_replay ${h} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${h})
  set_tests_properties(FuzzReplay.${h} PROPERTIES ENVIRONMENT "TIDESURF_QUIET=1")
  if(TIDESURF_FUZZ)
    add_executable(fuzz_${h} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${h}.cpp)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${h} PRIVATE ${_fuzz_links})
    vtk_module_autoinit(TARGETS fuzz_${h} MODULES ${VTK_LIBRARIES})
  endif()
endforeach()
