add_executable(fuzz_scenario FuzzScenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE itplan::io)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_plan_picture FuzzPlanPicture.cpp)
target_link_libraries(fuzz_plan_picture PRIVATE itplan::render itplan::export)
target_link_options(fuzz_plan_picture PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_map_import FuzzMapImport.cpp)
target_link_libraries(fuzz_map_import PRIVATE itplan::maps)
target_link_options(fuzz_map_import PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_arrivals FuzzArrivals.cpp)
target_link_libraries(fuzz_arrivals PRIVATE itplan::io)
target_link_options(fuzz_arrivals PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_service_request FuzzServiceRequest.cpp)
target_link_libraries(fuzz_service_request PRIVATE itplan::service)
target_link_options(fuzz_service_request PRIVATE -fsanitize=fuzzer)
