cmake_minimum_required(VERSION 3.20)
project(itplan VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Multi-robot planning with hand-offs by Interaction Templates")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ITPLAN_BUILD_TESTS "Build the test suite" ON)
option(ITPLAN_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(ITPLAN_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(ITPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(ITPLAN_BUILD_FUZZ)
  # Every module instrumented for coverage and sanitizers; only the fuzz
  # targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ITPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Header-only parts: Boost.Graph (graph/BoostGraph.hpp, GraphML writing), Boost.Container.
find_package(Boost 1.74 REQUIRED)
find_package(CGAL REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fcl QUIET)

# GCC 12 reports -Wrestrict falsely inside std::string concatenation (GCC bug 105329)
# and -Wmaybe-uninitialized inside Boost.Graph's edge iterators (boost::optional).
set(ITPLAN_WARNINGS -Wall -Wextra -Wpedantic -Wshadow $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-maybe-uninitialized>)
include(cmake/ItplanModule.cmake)

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(graph)
add_subdirectory(templates)
add_subdirectory(scenario)
add_subdirectory(search)
add_subdirectory(schedule)
add_subdirectory(baseline)
add_subdirectory(execution)
add_subdirectory(planner)
add_subdirectory(placement)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(maps)
add_subdirectory(export)
add_subdirectory(run)
add_subdirectory(service)
add_subdirectory(cli)
add_subdirectory(python)

# itplan::itplan is every module at once in this build; an installed
# itplan's config defines it as the core and the components found.
add_library(itplan_all INTERFACE)
target_link_libraries(itplan_all INTERFACE
  itplan_core itplan_geometry itplan_graph itplan_templates itplan_scenario itplan_search itplan_schedule itplan_baseline itplan_execution
  itplan_planner itplan_placement itplan_io itplan_render itplan_maps itplan_export itplan_run itplan_run_export
  itplan_service)
add_library(itplan::itplan ALIAS itplan_all)

if(ITPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ITPLAN_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(ITPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(CMakePackageConfigHelpers)
set(ITPLAN_CMAKE_DIR lib/cmake/itplan)
install(EXPORT itplanTargets NAMESPACE itplan:: DESTINATION ${ITPLAN_CMAKE_DIR})
foreach(component IN LISTS ITPLAN_COMPONENTS)
  install(EXPORT itplan-${component}-targets NAMESPACE itplan:: DESTINATION ${ITPLAN_CMAKE_DIR})
endforeach()
configure_package_config_file(cmake/itplanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/itplanConfig.cmake INSTALL_DESTINATION ${ITPLAN_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/itplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/itplanConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/itplanConfigVersion.cmake
        DESTINATION ${ITPLAN_CMAKE_DIR})
