# Benchmarks: not tests. Each prints its cases as ratios against a baseline
# run in the same process.

# itplan_benchmark(NAME SOURCE [THIRD_PARTY_SHADOWS] LIBRARIES lib...): one
# benchmark program; THIRD_PARTY_SHADOWS for headers (FCL, CGAL, OMPL) that
# -Wshadow flags.
function(itplan_benchmark name source)
  cmake_parse_arguments(arg "THIRD_PARTY_SHADOWS" "" "LIBRARIES" ${ARGN})
  add_executable(${name} ${source})
  # --help prints the source's opening comment: what it measures and its usage.
  file(READ ${source} content)
  string(REGEX MATCH "^(//[^\n]*\n)+" head "${content}")
  string(REGEX REPLACE "(^|\n)// ?" "\\1" help "${head}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
  # Written only when it changes, so that a configure recompiles nothing.
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/help/${name}/BenchHelp.hpp @ONLY CONTENT
       "// Generated from ${source}'s opening comment.\n#pragma once\ninline constexpr const char* kBenchHelp = R\"itplan(${help})itplan\";\n")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/help/${name} ${CMAKE_CURRENT_SOURCE_DIR})
  if(ITPLAN_BUILD_TESTS)
    add_test(NAME bench.help.${name} COMMAND ${name} --help)
    set_tests_properties(bench.help.${name} PROPERTIES TIMEOUT 10 PASS_REGULAR_EXPRESSION "[A-Za-z]")
  endif()
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES})
  target_compile_options(${name} PRIVATE ${ITPLAN_WARNINGS})
  # The generated worlds the tests share (tests/support/*World*.hpp).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  if(arg_THIRD_PARTY_SHADOWS)
    target_compile_options(${name} PRIVATE -Wno-shadow)
  endif()
endfunction()

if(fcl_FOUND)
  itplan_benchmark(itplan_bench_validity validity_vs_fcl.cpp THIRD_PARTY_SHADOWS LIBRARIES itplan::geometry fcl)
else()
  message(STATUS "FCL not found: itplan_bench_validity is not built")
endif()

itplan_benchmark(itplan_bench_stages stages.cpp LIBRARIES itplan::itplan)
# nanoflann (header-only, Debian libnanoflann-dev) as a peer of our kd-tree.
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp)
if(NANOFLANN_INCLUDE_DIR)
  itplan_benchmark(itplan_bench_knn nearest_neighbors.cpp THIRD_PARTY_SHADOWS LIBRARIES itplan::graph CGAL::CGAL)
  target_include_directories(itplan_bench_knn SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
else()
  message(STATUS "nanoflann not found: itplan_bench_knn is not built")
endif()
itplan_benchmark(itplan_bench_schedule schedule.cpp LIBRARIES itplan::itplan)
itplan_benchmark(itplan_bench_scale scale.cpp LIBRARIES itplan::itplan)
itplan_benchmark(itplan_bench_placement placement.cpp LIBRARIES itplan::itplan)
itplan_benchmark(itplan_bench_smoothing smoothing.cpp LIBRARIES itplan::itplan)
itplan_benchmark(itplan_bench_map_scaling map_scaling.cpp LIBRARIES itplan::itplan)
itplan_benchmark(itplan_bench_validity_limit validity_limit.cpp LIBRARIES itplan::geometry)
itplan_benchmark(itplan_bench_search search.cpp LIBRARIES itplan::itplan)
itplan_benchmark(itplan_bench_online online.cpp LIBRARIES itplan::itplan)
itplan_benchmark(itplan_bench_day day.cpp LIBRARIES itplan::itplan)
itplan_benchmark(itplan_bench_narrow_water narrow_water.cpp LIBRARIES itplan::itplan)
itplan_benchmark(itplan_bench_export export.cpp LIBRARIES itplan::itplan)

include(${PROJECT_SOURCE_DIR}/cmake/Ompl.cmake)
if(TARGET itplan_ompl)
  itplan_benchmark(itplan_bench_vs_ompl vs_ompl.cpp THIRD_PARTY_SHADOWS LIBRARIES itplan::itplan itplan_ompl)
else()
  message(STATUS "OMPL not found (scripts/install-deps.sh installs it): itplan_bench_vs_ompl is not built")
endif()
# Execution under faults checks every executed history with the tests' independent checker.
if(TARGET itplan_test_checker)
  itplan_benchmark(itplan_bench_execution execution.cpp LIBRARIES itplan::itplan itplan_test_checker)
endif()
