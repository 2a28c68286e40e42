# tidesurf_family_closure(OUT PREFIX FAMILY...): the families given and every family they depend
# on, where the variable ${PREFIX}<family> lists a family's direct dependencies. Used by the
# build (CMakeLists.txt, tests/CMakeLists.txt) and by the include check
# (tests/family_graph/check_family_includes.cmake), so both read the graph the same way.
function(tidesurf_family_closure out prefix)
  set(result "")
  set(todo ${ARGN})
  while(todo)
    list(POP_FRONT todo f)
    if(NOT f IN_LIST result)
      list(APPEND result ${f})
      list(APPEND todo ${${prefix}${f}})
    endif()
  endwhile()
  set(${out} ${result} PARENT_SCOPE)
endfunction()
