# Benchmarks: not tests. Each prints its cases as ratios against a baseline
# run in the same process.
if(fcl_FOUND)
  add_executable(itplan_bench_validity validity_vs_fcl.cpp)
  target_link_libraries(itplan_bench_validity PRIVATE itplan::geometry fcl)
  target_compile_options(itplan_bench_validity PRIVATE ${ITPLAN_WARNINGS} -Wno-shadow)
else()
  message(STATUS "FCL not found: itplan_bench_validity is not built")
endif()

add_executable(itplan_bench_stages stages.cpp)
target_link_libraries(itplan_bench_stages PRIVATE itplan::itplan)
target_compile_options(itplan_bench_stages PRIVATE ${ITPLAN_WARNINGS})

add_executable(itplan_bench_knn nearest_neighbors.cpp)
target_link_libraries(itplan_bench_knn PRIVATE itplan::graph CGAL::CGAL)
target_compile_options(itplan_bench_knn PRIVATE ${ITPLAN_WARNINGS} -Wno-shadow)

add_executable(itplan_bench_schedule schedule.cpp)
target_link_libraries(itplan_bench_schedule PRIVATE itplan::itplan)
target_compile_options(itplan_bench_schedule PRIVATE ${ITPLAN_WARNINGS})

add_executable(itplan_bench_placement placement.cpp)
target_link_libraries(itplan_bench_placement PRIVATE itplan::itplan)
target_compile_options(itplan_bench_placement PRIVATE ${ITPLAN_WARNINGS})

# OMPL (benchmarks only): Debian 12's pkg-config file for it is broken (a
# missing link folder), so find its header and library by path.
find_path(OMPL_INCLUDE_DIR ompl/base/SpaceInformation.h PATH_SUFFIXES ompl-1.5 ompl)
find_library(OMPL_LIBRARY ompl)
if(OMPL_INCLUDE_DIR AND OMPL_LIBRARY)
  add_library(itplan_ompl INTERFACE)
  target_include_directories(itplan_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
  target_link_libraries(itplan_ompl INTERFACE ${OMPL_LIBRARY} Boost::headers Eigen3::Eigen)
  add_executable(itplan_bench_vs_ompl vs_ompl.cpp)
  target_link_libraries(itplan_bench_vs_ompl PRIVATE itplan::itplan itplan_ompl)
  target_compile_options(itplan_bench_vs_ompl PRIVATE ${ITPLAN_WARNINGS} -Wno-shadow)
else()
  message(STATUS "OMPL not found (scripts/install-deps.sh --bench installs it): itplan_bench_vs_ompl is not built")
endif()

add_executable(itplan_bench_validity_limit validity_limit.cpp)
target_link_libraries(itplan_bench_validity_limit PRIVATE itplan::geometry)
target_compile_options(itplan_bench_validity_limit PRIVATE ${ITPLAN_WARNINGS} -Wno-shadow)

add_executable(itplan_bench_search search.cpp)
target_link_libraries(itplan_bench_search PRIVATE itplan::itplan)
target_compile_options(itplan_bench_search PRIVATE ${ITPLAN_WARNINGS} -Wno-shadow)
