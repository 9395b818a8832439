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
