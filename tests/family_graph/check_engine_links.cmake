# ctest `dem_engine_links`: the DEM engine library links neither the framework nor another
# family, VTK or yaml-cpp. LINKS is tidesurf_link_closure(tidesurf_dem_engine) at configure
# time ('|'-separated), what CMake puts on the link line of a program that links the engine:
#   cmake "-DLINKS=tidesurf_dem_engine|Eigen3::Eigen|..." -P check_engine_links.cmake
cmake_minimum_required(VERSION 3.25)

string(REPLACE "|" ";" LINKS "${LINKS}")
set(bad "")
foreach(l IN LISTS LINKS)
  if(l MATCHES "[Vv][Tt][Kk]" OR l MATCHES "[Yy][Aa][Mm][Ll]")
    list(APPEND bad "${l}: VTK or yaml-cpp")
  elseif(l MATCHES "^tidesurf_" AND NOT l MATCHES "^tidesurf_(dem_engine|warnings)$")
    list(APPEND bad "${l}: a tidesurf library (the framework or a family)")
  endif()
endforeach()
# The list is the engine's: a wrong or empty one would pass the check above by having nothing.
foreach(needed tidesurf_dem_engine Eigen3::Eigen OpenMP::OpenMP_CXX)
  if(NOT needed IN_LIST LINKS)
    list(APPEND bad "${needed} missing from the list: not the engine's link closure?")
  endif()
endforeach()
string(REPLACE ";" ", " text "${LINKS}")
if(bad)
  string(REPLACE ";" "\n" why "${bad}")
  message(FATAL_ERROR "tidesurf_dem_engine links what it must not (closure: ${text}):\n${why}")
endif()
message(STATUS "tidesurf_dem_engine links: ${text}")
