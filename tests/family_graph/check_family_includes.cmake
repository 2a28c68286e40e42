# ctest `family_includes`: every `#include "components/<family>/..."` in a family's sources
# names the family itself or one in its closure in the family graph (CMakeLists.txt,
# TIDESURF_FAMILY_DEPS_*), the families it links; the framework includes no family. Run as
#   cmake -DSOURCE_DIR=... "-DGRAPH=body=|gravity=body|dem=surface,body|..." -P check_family_includes.cmake
# ('|' between families: a ';' would split the argument in add_test) and fails listing each
# include outside the graph with its file and line, and each folder of components/ that the
# graph does not name.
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
