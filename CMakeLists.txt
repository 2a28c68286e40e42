cmake_minimum_required(VERSION 3.25)
project(tidesurf VERSION 0.1.0 LANGUAGES CXX)

# Release unless asked otherwise: the physics is slow in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TIDESURF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TIDESURF_BUILD_BENCH "Build Google Benchmark programs in bench/" ON)
option(TIDESURF_FUZZ "Also build libFuzzer binaries of tests/fuzz (clang; configure with -fsanitize=fuzzer-no-link,address,undefined)" OFF)
# Code for this machine's instruction set (AVX2/AVX-512 where present): the DEM force loop runs
# about 1.15x faster than with the generic x86-64 baseline (docs/performance.md). Fused
# multiply-adds stay off (-ffp-contract=off; g++ would fuse by default once FMA is available):
# they change rounding, and the DEM's settling tests and the gravity fixtures are compared with
# the generic build's numbers. Turn the option off for a binary that must run on other CPUs.
option(TIDESURF_NATIVE "Compile for the build machine's CPU (-march=native)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode)
find_package(CGAL REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)   # JSON files written and read back
# ERFA (liberfa-dev): the IAU SOFA routines as astropy uses them, for leap seconds, TDB - TT and
# the calendar (framework/time_scales.cpp). Debian ships no CMake config for it.
find_path(ERFA_INCLUDE_DIR erfa.h REQUIRED)
find_library(ERFA_LIBRARY erfa REQUIRED)
find_package(MPI COMPONENTS CXX)   # optional: runs across machines

include(CheckCXXCompilerFlag)
# sqrt() without errno: nothing here reads errno after a math function, and with errno g++
# keeps every sqrt scalar (a check and a library call per element), which stops the DEM's
# contact loop from vectorising. Results are unchanged (IEEE sqrt either way).
add_compile_options(-fno-math-errno)
if(TIDESURF_NATIVE)
  check_cxx_compiler_flag(-march=native TIDESURF_HAS_MARCH_NATIVE)
  if(TIDESURF_HAS_MARCH_NATIVE)
    add_compile_options(-march=native -ffp-contract=off)
  endif()
endif()

add_library(tidesurf_warnings INTERFACE)
target_compile_options(tidesurf_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Git revision for the run manifest and result files, read at every build (not at configure
# time, which left it naming the commit of the last cmake run): cmake/revision.cmake.
set(TIDESURF_REVISION_HEADER ${CMAKE_BINARY_DIR}/generated/tidesurf_revision.hpp)
add_custom_target(tidesurf_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${TIDESURF_REVISION_HEADER}
          -P ${CMAKE_SOURCE_DIR}/cmake/revision.cmake
  BYPRODUCTS ${TIDESURF_REVISION_HEADER}
  COMMENT "git revision for the manifest" VERBATIM)

include(GNUInstallDirs)

# The framework's and the components' objects go into the tidesurf binary and, the same objects,
# into libtidesurf.so (the Python module, downstream projects: cmake/install.cmake), so they are
# position-independent. -fno-semantic-interposition keeps -fPIC from blocking the inlining of
# functions defined in the same file (what -fPIE, Debian's default, allows). Compared with the
# -fPIE binary (20-12, objdump): the DEM force loop, its step and the polyhedron kernel are the
# same instructions; 270 of 326 DEM and gravity functions are the same size, the others set-up
# and I/O code a few bytes longer (globals addressed through the GOT).
function(tidesurf_library_code target)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -fno-semantic-interposition)
endfunction()

# ---- framework: the engine (units, parameters, registry, bus, graph, runner) ----
file(GLOB TIDESURF_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/framework/*.cpp)
add_library(tidesurf_framework STATIC ${TIDESURF_FRAMEWORK_SOURCES})
target_include_directories(tidesurf_framework PUBLIC ${CMAKE_SOURCE_DIR})
tidesurf_library_code(tidesurf_framework)
# Only the runner (manifest, version string) sees the revision, so a new commit recompiles one file.
set_source_files_properties(${CMAKE_SOURCE_DIR}/framework/runner.cpp PROPERTIES
  COMPILE_DEFINITIONS "TIDESURF_VERSION=\"${PROJECT_VERSION}\""
  INCLUDE_DIRECTORIES ${CMAKE_BINARY_DIR}/generated
  OBJECT_DEPENDS ${TIDESURF_REVISION_HEADER})
add_dependencies(tidesurf_framework tidesurf_revision)
# The plotting scripts are found in the source tree by its absolute path (__FILE__ is relative
# under ccache's base_dir or -ffile-prefix-map).
set_source_files_properties(${CMAKE_SOURCE_DIR}/components/output/plot_script.cpp PROPERTIES COMPILE_DEFINITIONS
  "TIDESURF_SOURCE_ROOT=\"${CMAKE_SOURCE_DIR}\"")
target_include_directories(tidesurf_framework PRIVATE ${ERFA_INCLUDE_DIR})
target_link_libraries(tidesurf_framework PUBLIC Eigen3::Eigen yaml-cpp OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
                      PRIVATE tidesurf_warnings ${ERFA_LIBRARY})

# ---- components: one OBJECT library per family, so static registration survives linking ----
# The family graph: the families each one may include and links (PUBLIC, for their usage
# requirements). It has no cycle. The test `family_includes` (tests/family_graph/) fails when a
# family includes a header of a family outside its closure here.
# `channels` holds only descriptors of channels read across the graph (header-only, framework
# types): a family depends on it instead of on the family that produces what it reads.
set(TIDESURF_FAMILIES channels ephemeris body gravity spin surface dem output resurfacing)
set(TIDESURF_FAMILY_DEPS_channels "")
set(TIDESURF_FAMILY_DEPS_ephemeris channels)
set(TIDESURF_FAMILY_DEPS_body "")
set(TIDESURF_FAMILY_DEPS_gravity body channels)
set(TIDESURF_FAMILY_DEPS_spin body channels)
set(TIDESURF_FAMILY_DEPS_surface body channels)
# dem -> output: dem.patch writes its particle snapshots with output's VTP writer, which takes
# plain arrays (output includes no dem header), so that no dem file includes VTK.
set(TIDESURF_FAMILY_DEPS_dem output surface)
set(TIDESURF_FAMILY_DEPS_output body channels surface)
set(TIDESURF_FAMILY_DEPS_resurfacing body channels dem output surface)

include(cmake/family_graph.cmake)  # tidesurf_family_closure()

# ---- the DEM engine (components/dem/engine): particles, contacts, neighbour lists, the
# integrator, bed and checkpoint files, as a library of its own that a program can use without
# the framework: it links Eigen and OpenMP, and zlib PRIVATE (the bed file's CRC-32 is zlib's,
# the same as the tape format's, so files written before this split still load), and no
# tidesurf_framework, VTK or yaml-cpp. Its only framework headers are header-only and include
# nothing of the framework (TIDESURF_DEM_ENGINE_FRAMEWORK_HEADERS): math.hpp (the Eigen
# aliases) and temp_path.hpp (the private temporary name behind its atomic bed writes, taken
# out of output_file.cpp for it). Tests: family_includes (what its files include),
# dem_engine_links (its link closure), test_dem_engine_alone (a program linking it alone).
# STATIC, so that what links tidesurf_dem gets it transitively; libtidesurf.so takes its objects
# (cmake/install.cmake). Same flags as the families (PIC, -fno-semantic-interposition): the
# same code as when these files were compiled into tidesurf_dem.
set(TIDESURF_DEM_ENGINE_FRAMEWORK_HEADERS framework/math.hpp framework/temp_path.hpp)
file(GLOB TIDESURF_DEM_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/components/dem/engine/*.cpp)
add_library(tidesurf_dem_engine STATIC ${TIDESURF_DEM_ENGINE_SOURCES})
tidesurf_library_code(tidesurf_dem_engine)
target_include_directories(tidesurf_dem_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tidesurf_dem_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
                      PRIVATE ZLIB::ZLIB tidesurf_warnings)
# No floating-point traps in the engine: with -ftrapping-math (g++'s default) a select
# between values that might trap stays a branch on AVX2 (AVX-512 masks it), and the contact
# law's loop runs scalar: ~1.4x slower on the Zen 3 host (docs/performance.md, 12-21). Values
# are unchanged (no reassociation; the engine reads no FP exception flags): same state hash.
target_compile_options(tidesurf_dem_engine PRIVATE -fno-trapping-math)

set(TIDESURF_COMPONENT_LIBS "")
foreach(family IN LISTS TIDESURF_FAMILIES)
  # A family's sources include its subfolders (dem: engine/, patch/).
  file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/components/${family}/*.cpp)
  if(TARGET tidesurf_${family}_engine)  # dem: engine/ is its own library, linked below
    list(FILTER _src EXCLUDE REGEX "^${CMAKE_SOURCE_DIR}/components/${family}/engine/")
  endif()
  if(NOT _src)  # a header-only family (channels): nothing to compile or to link into the binary
    add_library(tidesurf_${family} INTERFACE)
    target_link_libraries(tidesurf_${family} INTERFACE tidesurf_framework)
    foreach(dep IN LISTS TIDESURF_FAMILY_DEPS_${family})
      target_link_libraries(tidesurf_${family} INTERFACE tidesurf_${dep})
    endforeach()
    continue()
  endif()
  add_library(tidesurf_${family} OBJECT ${_src})
  tidesurf_library_code(tidesurf_${family})
  target_link_libraries(tidesurf_${family} PUBLIC tidesurf_framework SUNDIALS::cvode
                        ZLIB::ZLIB PRIVATE tidesurf_warnings)
  # VTK only where a family writes VTK files (output; resurfacing's maps), PRIVATE: no VTK
  # header is in a family's headers, so the others compile without it (the link still gets it).
  if(family STREQUAL "output" OR family STREQUAL "resurfacing")
    target_link_libraries(tidesurf_${family} PRIVATE ${VTK_LIBRARIES})
  endif()
  foreach(dep IN LISTS TIDESURF_FAMILY_DEPS_${family})
    target_link_libraries(tidesurf_${family} PUBLIC tidesurf_${dep})
  endforeach()
  if(TARGET tidesurf_${family}_engine)
    target_link_libraries(tidesurf_${family} PUBLIC tidesurf_${family}_engine)
  endif()
  # CGAL only where it is used, and PRIVATE (no CGAL header is in a family's headers):
  # CGAL::CGAL adds -frounding-math to every source that links it, which stops optimisations
  # that assume round-to-nearest and made the DEM's force loop ~1.4x slower (measured 12-14:
  # 8.9 against 12.8 M particle-steps/s, same bits). dem reaches body through surface, so a
  # PUBLIC CGAL would bring the flag back. The rounding mode at run time is the default either way.
  if(family STREQUAL "body" OR family STREQUAL "surface")
    target_link_libraries(tidesurf_${family} PRIVATE CGAL::CGAL)
  endif()
  list(APPEND TIDESURF_COMPONENT_LIBS tidesurf_${family})
endforeach()
# Object files of OBJECT libraries reach only targets that link them directly (not through an
# INTERFACE library), so executables link ${TIDESURF_COMPONENT_LIBS} themselves.

# ---- the command line: its commands are a library (tidesurf::cli), so that a downstream
# project builds its own `tidesurf` with its own components (examples/downstream) ----
file(GLOB TIDESURF_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/*.cpp)
list(REMOVE_ITEM TIDESURF_APP_SOURCES ${CMAKE_SOURCE_DIR}/apps/main.cpp)
add_library(tidesurf_cli_code OBJECT ${TIDESURF_APP_SOURCES})
tidesurf_library_code(tidesurf_cli_code)
target_link_libraries(tidesurf_cli_code PUBLIC tidesurf_framework PRIVATE tidesurf_warnings)
if(MPI_CXX_FOUND)
  target_link_libraries(tidesurf_cli_code PUBLIC MPI::MPI_CXX)
  target_compile_definitions(tidesurf_cli_code PRIVATE TIDESURF_HAVE_MPI=1)
endif()
add_executable(tidesurf ${CMAKE_SOURCE_DIR}/apps/main.cpp)
target_link_libraries(tidesurf PRIVATE tidesurf_cli_code ${TIDESURF_COMPONENT_LIBS} tidesurf_framework tidesurf_warnings)
vtk_module_autoinit(TARGETS tidesurf MODULES ${VTK_LIBRARIES})

# libtidesurf.so, libtidesurf_cli.so, the Python module and `cmake --install` (find_package).
include(cmake/install.cmake)
if(EXISTS ${CMAKE_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()

add_subdirectory(examples)

if(TIDESURF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TIDESURF_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
