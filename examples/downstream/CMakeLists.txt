# A project outside the tidesurf sources that adds its own gravity component and builds its own
# `tidesurf` around it, against an installed tidesurf (cmake --install):
#
#   cmake -S examples/downstream -B build/downstream -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build/downstream
#   build/downstream/tidesurf-sphere run examples/downstream/sphere.yaml
#
# tests/ecosystem/install_package.sh does this against a fresh install in ctest.
cmake_minimum_required(VERSION 3.25)
project(tidesurf_sphere LANGUAGES CXX)

find_package(tidesurf 0.1 REQUIRED)

# tidesurf-sphere is the tidesurf command line (every command, every component) plus
# gravity.uniform_sphere, which registers itself when the program starts.
add_executable(tidesurf-sphere main.cpp uniform_sphere_gravity.cpp)
target_link_libraries(tidesurf-sphere PRIVATE tidesurf::cli tidesurf::tidesurf)
