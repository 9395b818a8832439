# A program of your own that plans with itplan, built against an installed
# itplan (cmake --install build --prefix PREFIX):
#   cmake -S examples/embedding -B build-embedding -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-embedding && build-embedding/embedding
cmake_minimum_required(VERSION 3.20)
project(itplan_embedding LANGUAGES CXX)
# A build type of its own, so that CGAL (found through itplan) does not warn
# that none is set, and the program is optimised as itplan is.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
find_package(itplan 0.1 REQUIRED)
add_executable(embedding main.cpp)
# The core alone: no GDAL, cairo or NLopt needed (find_package(itplan COMPONENTS
# render maps run) adds pictures, map import and the pipeline with placement).
target_link_libraries(embedding PRIVATE itplan::itplan)
