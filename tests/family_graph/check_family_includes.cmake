# ctest `family_includes`: every `#include "components/<family>/..."` in a family's sources
# names the family itself or one in its closure in the family graph (CMakeLists.txt,
# TIDESURF_FAMILY_DEPS_*), the families it links; the framework includes no family. Run as
#   cmake -DSOURCE_DIR=... "-DGRAPH=body=|gravity=body|dem=surface,body|..." -P check_family_includes.cmake
# ('|' between families: a ';' would split the argument in add_test) and fails listing each
# include outside the graph with its file and line, and each folder of components/ that the
# graph does not name.
# With -DENGINE_DIR=components/dem/engine "-DENGINE_HEADERS=framework/math.hpp|..." it also
# checks the DEM engine library (tidesurf_dem_engine): an engine file includes only the engine,
# those framework headers (which themselves include no quoted header), the C++ standard
# library, Eigen, OpenMP, zlib (the bed file's CRC-32), the SSE2 intrinsics and, for the
# temporary file name, POSIX <unistd.h>: anything else is reported with its file and line.
cmake_minimum_required(VERSION 3.25)  # script mode: the policies of the project's CMake

string(REPLACE "|" ";" GRAPH "${GRAPH}")
foreach(entry IN LISTS GRAPH)
  if(entry STREQUAL "")
    continue()
  endif()
  string(REPLACE "=" ";" parts "${entry}")
  list(GET parts 0 family)
  list(LENGTH parts n)
  set(deps_${family} "")
  if(n GREATER 1)
    list(GET parts 1 deps)
    string(REPLACE "," ";" deps_${family} "${deps}")
  endif()
  list(APPEND families ${family})
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/family_graph.cmake)  # tidesurf_family_closure()

set(bad "")
set(checked 0)
file(GLOB dirs LIST_DIRECTORIES true ${SOURCE_DIR}/components/*)
foreach(dir IN LISTS dirs)
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND NOT name IN_LIST families)
    list(APPEND bad "components/${name}/: a family the graph does not name (add TIDESURF_FAMILY_DEPS_${name})")
  endif()
endforeach()
foreach(family IN LISTS families)
  tidesurf_family_closure(allowed deps_ ${family})
  file(GLOB_RECURSE files ${SOURCE_DIR}/components/${family}/*.hpp ${SOURCE_DIR}/components/${family}/*.cpp)
  foreach(file IN LISTS files)
    # Only the include lines: a whole file read as a CMake list merges lines at an unbalanced
    # '[' in a comment, and an include after it would be missed.
    file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"components/")
    foreach(line IN LISTS lines)
      if(line MATCHES "\"components/([a-z_]+)/")
        math(EXPR checked "${checked} + 1")
        set(target ${CMAKE_MATCH_1})
        if(NOT target IN_LIST allowed)
          file(RELATIVE_PATH rel ${SOURCE_DIR} ${file})
          string(REPLACE ";" ", " allowed_text "${allowed}")
          string(STRIP "${line}" line)
          list(APPEND bad "${rel}: '${line}': family '${family}' includes '${target}', outside its graph (${allowed_text})")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

# The framework is below every family: it includes none of them.
file(GLOB files ${SOURCE_DIR}/framework/*.hpp ${SOURCE_DIR}/framework/*.cpp)
foreach(file IN LISTS files)
  file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"components/")
  foreach(line IN LISTS lines)
    file(RELATIVE_PATH rel ${SOURCE_DIR} ${file})
    string(STRIP "${line}" line)
    list(APPEND bad "${rel}: '${line}': the framework includes a family")
  endforeach()
endforeach()

# The DEM engine: a library that needs nothing of the framework, VTK or yaml-cpp.
set(engine_checked 0)
if(ENGINE_DIR)
  string(REPLACE "|" ", " engine_headers_text "${ENGINE_HEADERS}")
  string(REPLACE "|" ";" ENGINE_HEADERS "${ENGINE_HEADERS}")
  # The C++17 standard library's headers (and the C library's <c...> forms).
  set(std_headers algorithm any array atomic bitset cassert cctype cerrno cfenv cfloat charconv
      chrono cinttypes climits clocale cmath codecvt complex condition_variable csetjmp csignal
      cstdarg cstddef cstdint cstdio cstdlib cstring ctime cuchar cwchar cwctype deque exception
      execution filesystem forward_list fstream functional future initializer_list iomanip ios
      iosfwd iostream istream iterator limits list locale map memory memory_resource mutex new
      numeric optional ostream queue random ratio regex scoped_allocator set shared_mutex
      sstream stack stdexcept streambuf string string_view system_error thread tuple
      type_traits typeindex typeinfo unordered_map unordered_set utility valarray variant vector)
  set(other_allowed omp.h zlib.h emmintrin.h unistd.h)
  file(GLOB_RECURSE engine_files ${SOURCE_DIR}/${ENGINE_DIR}/*.hpp ${SOURCE_DIR}/${ENGINE_DIR}/*.cpp)
  set(checked_files ${engine_files})
  foreach(h IN LISTS ENGINE_HEADERS)
    list(APPEND checked_files ${SOURCE_DIR}/${h})
  endforeach()
  foreach(file IN LISTS checked_files)
    file(RELATIVE_PATH rel ${SOURCE_DIR} ${file})
    set(is_engine_file FALSE)
    if(rel MATCHES "^${ENGINE_DIR}/")
      set(is_engine_file TRUE)
    endif()
    file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include")
    foreach(line IN LISTS lines)
      math(EXPR engine_checked "${engine_checked} + 1")
      string(STRIP "${line}" line)
      set(ok FALSE)
      if(line MATCHES "^#[ \t]*include[ \t]*\"([^\"]+)\"")
        set(inc ${CMAKE_MATCH_1})
        # Quoted: the engine's own headers; from an engine file also the allowed framework ones.
        if(is_engine_file AND (inc MATCHES "^${ENGINE_DIR}/[^/]+\\.hpp$" OR inc IN_LIST ENGINE_HEADERS))
          set(ok TRUE)
        endif()
      elseif(line MATCHES "^#[ \t]*include[ \t]*<([^>]+)>")
        set(inc ${CMAKE_MATCH_1})
        if(inc IN_LIST std_headers OR inc IN_LIST other_allowed OR inc MATCHES "^Eigen/[A-Za-z]+$")
          set(ok TRUE)
        endif()
      endif()
      if(NOT ok)
        if(is_engine_file)
          list(APPEND bad "${rel}: '${line}': the DEM engine (${ENGINE_DIR}, tidesurf_dem_engine) may include only itself, ${engine_headers_text}, the standard library, Eigen, OpenMP, zlib, <emmintrin.h> and <unistd.h>")
        else()
          list(APPEND bad "${rel}: '${line}': a framework header the DEM engine includes may include only the standard library, Eigen and the system headers above (it would bring more into tidesurf_dem_engine)")
        endif()
      endif()
    endforeach()
  endforeach()
  list(LENGTH engine_files n_engine_files)
  if(n_engine_files EQUAL 0)
    list(APPEND bad "${ENGINE_DIR}: no file found (wrong ENGINE_DIR?)")
  endif()
endif()

if(bad)
  string(REPLACE ";" "\n" text "${bad}")
  message(FATAL_ERROR "includes outside the family graph (declare the dependency in CMakeLists.txt "
                      "TIDESURF_FAMILY_DEPS_<family> if it is meant, without making a cycle):\n${text}")
endif()
if(checked EQUAL 0)
  message(FATAL_ERROR "no cross-family include found under ${SOURCE_DIR}/components: wrong SOURCE_DIR?")
endif()
list(LENGTH families n_families)
message(STATUS "${checked} component includes of ${n_families} families checked against the graph: all inside it")
if(ENGINE_DIR)
  message(STATUS "${engine_checked} includes of the DEM engine (${n_engine_files} files in ${ENGINE_DIR}) and of ${engine_headers_text}: all allowed")
endif()
