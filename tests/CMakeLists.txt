find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(nlohmann_json REQUIRED)
include(GoogleTest)

# One test binary per module (itplan_<module>_tests), linking that module and
# the floors below it. Tests whose worlds are scenario YAML (support/Planning.hpp,
# ScenarioText.hpp, RandomWorlds.hpp) also link io, where the text is read:
# planner's and placement's, and render's. Tests of the command (cli, run,
# maps) start the built `itplan` as a user does.

# Paths of the built command and the source tree, in one file only: the other
# compile commands stay the same in every clone (ccache).
add_library(itplan_test_paths STATIC support/Paths.cpp)
target_include_directories(itplan_test_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_source_files_properties(support/Paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "ITPLAN_EXE=\"$<TARGET_FILE:itplan>\";ITPLAN_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

# The independent plan checker (support/PlanChecker.hpp), compiled once: its
# Boost.Geometry half is the heaviest code the tests compile.
add_library(itplan_test_checker STATIC support/PlanChecker.cpp support/ScheduleChecker.cpp)
target_include_directories(itplan_test_checker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(itplan_test_checker PUBLIC itplan::scenario nlohmann_json::nlohmann_json PRIVATE Boost::headers)
target_compile_options(itplan_test_checker PRIVATE ${ITPLAN_WARNINGS})
# Boost.Geometry includes a header Boost 1.74 calls deprecated.
target_compile_definitions(itplan_test_checker PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)

# itplan_tests(MODULE SOURCES ... [LIBRARIES ...] [COMMAND]): COMMAND for
# tests that run the built `itplan`.
function(itplan_tests module)
  cmake_parse_arguments(T "COMMAND" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target itplan_${module}_tests)
  add_executable(${target} ${T_SOURCES})
  target_link_libraries(${target} PRIVATE ${T_LIBRARIES} itplan_test_paths
    GTest::gtest_main rapidcheck rapidcheck_gtest nlohmann_json::nlohmann_json)
  target_compile_options(${target} PRIVATE ${ITPLAN_WARNINGS})
  # Boost.Geometry (the checker's reference) includes a header Boost 1.74 calls deprecated.
  target_compile_definitions(${target} PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)
  if(T_COMMAND)
    add_dependencies(${target} itplan)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20261214")
endfunction()

itplan_tests(core SOURCES core/RngTest.cpp core/StopConditionTest.cpp core/NumbersTest.cpp LIBRARIES itplan::core)
itplan_tests(geometry
  SOURCES geometry/Pose2Test.cpp geometry/PolygonCheckTest.cpp geometry/FreeSpaceTest.cpp
          geometry/FreeSpacePropertyTest.cpp geometry/MotionTest.cpp geometry/CurvesTest.cpp
          geometry/SamplingTest.cpp geometry/FootprintDistanceTest.cpp
  LIBRARIES itplan::geometry)
# FCL, the independent oracle of geometry/FclOracleTest.cpp: in this test alone,
# never in the library's link line.
if(fcl_FOUND)
  target_sources(itplan_geometry_tests PRIVATE geometry/FclOracleTest.cpp)
  target_link_libraries(itplan_geometry_tests PRIVATE fcl)
  set_source_files_properties(geometry/FclOracleTest.cpp PROPERTIES COMPILE_OPTIONS "-Wno-shadow")
endif()
# OMPL's Dubins and Reeds-Shepp curves, the reference of geometry/CurvesOmplTest.cpp.
include(${PROJECT_SOURCE_DIR}/cmake/Ompl.cmake)
if(TARGET itplan_ompl)
  target_sources(itplan_geometry_tests PRIVATE geometry/CurvesOmplTest.cpp)
  target_link_libraries(itplan_geometry_tests PRIVATE itplan_ompl)
  set_source_files_properties(geometry/CurvesOmplTest.cpp PROPERTIES COMPILE_OPTIONS "-Wno-shadow;-Wno-conversion;-Wno-sign-conversion;-Wno-old-style-cast;-Wno-useless-cast")
endif()
itplan_tests(graph SOURCES graph/PrmTest.cpp graph/NearestNeighborsTest.cpp graph/LazySearchTest.cpp
  graph/DistanceFrontTest.cpp graph/LatticeTest.cpp
  LIBRARIES itplan::graph)
itplan_tests(templates SOURCES templates/TemplateTest.cpp LIBRARIES itplan::templates)
itplan_tests(scenario SOURCES scenario/ScenarioCheckTest.cpp LIBRARIES itplan::scenario)
itplan_tests(search SOURCES search/TaskFlowTest.cpp search/StaffedComponentsTest.cpp search/PathSmoothingTest.cpp
  search/AuctionTest.cpp
  LIBRARIES itplan::search)
itplan_tests(schedule SOURCES schedule/ReservationsTest.cpp schedule/SchedulerTest.cpp schedule/SippTest.cpp
  schedule/PlanFactsTest.cpp LIBRARIES itplan::schedule)
itplan_tests(baseline SOURCES baseline/StripsTest.cpp LIBRARIES itplan::baseline)
itplan_tests(execution SOURCES execution/ExecutionGraphTest.cpp execution/ExecutorTest.cpp
  LIBRARIES itplan::execution itplan::io itplan_test_checker)
itplan_tests(planner
  SOURCES planner/PlanningTest.cpp planner/PlanningPropertyTest.cpp planner/KinematicsTest.cpp
          planner/PlannerFacadeTest.cpp planner/CoordinatorTest.cpp planner/PlannedScheduleTest.cpp
          planner/FfrobPlannerTest.cpp planner/FfrobPropertyTest.cpp planner/CombinedRoadmapBglTest.cpp
          planner/SmoothedPlanPropertyTest.cpp planner/CoordinatorPolicyTest.cpp
          planner/MakespanBoundTest.cpp planner/SessionTest.cpp planner/SessionFaultsTest.cpp planner/SessionPastTest.cpp planner/DetourGuidesTest.cpp planner/MixedFleetTest.cpp
          planner/MethodsTest.cpp
  LIBRARIES itplan::planner itplan::io itplan_test_checker)
itplan_tests(placement SOURCES placement/PlacementTest.cpp LIBRARIES itplan::placement itplan::io itplan_test_checker)
itplan_tests(io SOURCES io/LoaderTest.cpp io/LoaderErrorTest.cpp io/LoaderStandingTest.cpp io/JsonTextTest.cpp
  io/OutputFileTest.cpp LIBRARIES itplan::io)
itplan_tests(render SOURCES render/ViewerTest.cpp render/LocaleTest.cpp render/PaletteTest.cpp LIBRARIES itplan::render itplan_test_checker)
# GEOS's C API: MapImportHardeningTest chains a callback of its own before itplan's.
find_package(GEOS CONFIG REQUIRED)
itplan_tests(maps SOURCES maps/MapImportTest.cpp maps/MapImportHardeningTest.cpp maps/GeorefTest.cpp
  LIBRARIES itplan::maps GEOS::geos_c COMMAND)
itplan_tests(run SOURCES run/RunTest.cpp run/RunDirectTest.cpp LIBRARIES itplan::run itplan::run_export itplan_test_checker
  COMMAND)
# The MCAP writer and CDR encoder are export's own parts: tested through its internal headers.
find_package(ZLIB REQUIRED)  # the chunks' CRC-32, computed by zlib itself
itplan_tests(export SOURCES export/McapWriterTest.cpp LIBRARIES itplan::export ZLIB::ZLIB)
target_include_directories(itplan_export_tests PRIVATE ${PROJECT_SOURCE_DIR}/export/src)
itplan_tests(service SOURCES service/PlanningServiceTest.cpp service/RequestPolicyTest.cpp
  LIBRARIES itplan::service itplan_test_checker)
itplan_tests(cli
  SOURCES cli/CliTest.cpp cli/CliOutputTest.cpp cli/CliBenchTest.cpp cli/CliPlaceTest.cpp cli/CliHardeningTest.cpp
          cli/CliSimulateTest.cpp cli/CliServeTest.cpp cli/CliServeHardeningTest.cpp
          cli/CliOutputPlacesTest.cpp cli/CliExecuteTest.cpp
  LIBRARIES itplan::io itplan_test_checker COMMAND)

# No module includes a floor above its own (the layer rule, CONTRIBUTING.md).
find_program(ITPLAN_LAYER_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME style.layers COMMAND ${ITPLAN_LAYER_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME style.layers_self_test COMMAND ${ITPLAN_LAYER_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py --self-test)
# Every relative link of the README, CONTRIBUTING and docs/ reaches its file and heading.
add_test(NAME style.doc_links COMMAND ${ITPLAN_LAYER_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check_links.py ${PROJECT_SOURCE_DIR})

# The C++ snippets of the README and docs/, each compiled as written against
# the library's headers (tests/docs/doc_snippets.py): a snippet that no
# longer compiles breaks the build.
file(GLOB ITPLAN_DOC_PAGES ${PROJECT_SOURCE_DIR}/docs/*.md)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/doc_snippets.cpp
  COMMAND ${ITPLAN_LAYER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_snippets.py ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/doc_snippets.cpp
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_snippets.py ${PROJECT_SOURCE_DIR}/README.md ${ITPLAN_DOC_PAGES}
  COMMENT "Writing the docs' C++ snippets as one source")
add_library(itplan_doc_snippets OBJECT ${CMAKE_CURRENT_BINARY_DIR}/doc_snippets.cpp)
target_link_libraries(itplan_doc_snippets PRIVATE itplan::planner itplan::io)
target_compile_options(itplan_doc_snippets PRIVATE -Wall -Wno-unused)
add_test(NAME docs.cpp_snippets_compile
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target itplan_doc_snippets)

# examples/embedding configured, built and run against an installed prefix with find_package(itplan).
add_test(NAME install.find_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
    -DGENERATOR=${CMAKE_GENERATOR} -DCOMPILER=${CMAKE_CXX_COMPILER}
    -DSANITIZE=${ITPLAN_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_consumer_test.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600)

# The GraphML file read by an outside reader (networkx).
# Debian's python3, for which scripts/install-deps.sh installs python3-networkx.
find_program(ITPLAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(ITPLAN_PYTHON python3)
find_program(ITPLAN_RSVG rsvg-convert)
if(ITPLAN_PYTHON AND ITPLAN_RSVG)
  # The pictures read by an XML parser and rendered by librsvg.
  foreach(example river harbour tutorial)
    add_test(NAME io.pictures_rsvg.${example}
      COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/check_pictures.py $<TARGET_FILE:itplan> ${ITPLAN_RSVG}
              ${PROJECT_SOURCE_DIR}/examples/${example}.yaml ${CMAKE_CURRENT_BINARY_DIR}/pictures-${example})
  endforeach()
  # A 100 km world over hours: axes in km, robots that show, times on a clock.
  add_test(NAME io.pictures_rsvg.strait_100km
    COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/check_picture_scales.py $<TARGET_FILE:itplan>
            ${ITPLAN_RSVG} ${CMAKE_CURRENT_SOURCE_DIR}/io/strait-100km.yaml ${CMAKE_CURRENT_BINARY_DIR}/pictures-strait)
endif()
# The MCAP export decoded by the MCAP reference reader and Foxglove's ROS 2 CDR
# deserialiser (Node.js; scripts/npm-readers.sh installs them, pinned).
if(ITPLAN_PYTHON)
  foreach(example harbour east-river ferry-channel mixed-fleet)
    add_test(NAME export.mcap_reference_reader.${example}
      COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/export/check_mcap_export.py $<TARGET_FILE:itplan>
              ${PROJECT_SOURCE_DIR}/examples/${example}.yaml ${CMAKE_CURRENT_BINARY_DIR}/mcap-${example}
              ${CMAKE_CURRENT_SOURCE_DIR}/export/npm/node_modules)
    set_tests_properties(export.mcap_reference_reader.${example} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  endforeach()
endif()
# The viewer opened by a real browser (WebDriver), offline, in windows of
# 1400x900 and 800x600; its screenshots' pixels checked, real pointer and keys.
find_program(ITPLAN_CHROMIUM NAMES chromium chromium-browser)
find_program(ITPLAN_CHROMEDRIVER NAMES chromedriver PATHS /usr/bin)
if(ITPLAN_PYTHON AND ITPLAN_CHROMIUM AND ITPLAN_CHROMEDRIVER)
  # Every robot at least 100 pixels of its colour at 1400x900, 60 at 800x600:
  # the examples, the East River (a real map of kilometres) and a world of
  # 100 km, where robots at their true size would be under a pixel.
  foreach(example river harbour east-river)
    add_test(NAME io.viewer_chromium.${example}
      COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/check_viewer.py $<TARGET_FILE:itplan> ${ITPLAN_CHROMIUM}
              ${PROJECT_SOURCE_DIR}/examples/${example}.yaml ${CMAKE_CURRENT_BINARY_DIR}/viewer-${example}
              --min-pixels 100 60)
    set_tests_properties(io.viewer_chromium.${example} PROPERTIES TIMEOUT 600)
  endforeach()
  add_test(NAME io.viewer_chromium.strait_100km
    COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/check_viewer.py $<TARGET_FILE:itplan> ${ITPLAN_CHROMIUM}
            ${CMAKE_CURRENT_SOURCE_DIR}/io/strait-100km.yaml ${CMAKE_CURRENT_BINARY_DIR}/viewer-strait
            --min-pixels 100 60)
  set_tests_properties(io.viewer_chromium.strait_100km PROPERTIES TIMEOUT 600)
  add_test(NAME io.viewer_chromium.hostile_names
    COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/check_viewer.py $<TARGET_FILE:itplan> ${ITPLAN_CHROMIUM}
            ${PROJECT_SOURCE_DIR}/examples/river.yaml ${CMAKE_CURRENT_BINARY_DIR}/viewer-hostile --hostile-names)
  set_tests_properties(io.viewer_chromium.hostile_names PROPERTIES TIMEOUT 600)
  # itplan serve's live viewer, from the running service.
  add_test(NAME io.serve_viewer_chromium
    COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/check_serve_viewer.py $<TARGET_FILE:itplan>
            ${ITPLAN_CHROMIUM} ${PROJECT_SOURCE_DIR}/examples/river.yaml ${CMAKE_CURRENT_BINARY_DIR}/serve-viewer)
  set_tests_properties(io.serve_viewer_chromium PROPERTIES TIMEOUT 600)
else()
  message(WARNING "chromium or chromedriver not found: the viewer's browser tests are left out "
                  "(scripts/install-deps.sh installs them)")
endif()
if(ITPLAN_PYTHON)
  # The script that reproduces the paper's figures 3 to 5, run with two trials each.
  add_test(NAME bench.paper_experiments
    COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench/check_paper_experiments.py $<TARGET_FILE:itplan>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paper-experiments)
  if(ITPLAN_BUILD_BENCH)
    # The performance plots (bench/performance_plots.py) at small sizes.
    add_test(NAME bench.performance_plots
      COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench/check_performance_plots.py ${PROJECT_BINARY_DIR}
              ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/performance-plots)
    set_tests_properties(bench.performance_plots PROPERTIES TIMEOUT 900)
    # Fleets (itplan_bench_scale) at two small sizes, and the same worlds through `itplan bench`.
    add_test(NAME bench.scale
      COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench/check_scale.py ${PROJECT_BINARY_DIR}
              ${CMAKE_CURRENT_BINARY_DIR}/scale)
  endif()
  # `itplan bench --format ompl` read by OMPL's ompl_benchmark_statistics (Debian's ompl-demos).
  find_program(ITPLAN_OMPL_STATISTICS ompl_benchmark_statistics)
  if(ITPLAN_OMPL_STATISTICS)
    add_test(NAME bench.ompl_log_reader
      COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench/check_ompl_log.py $<TARGET_FILE:itplan>
              ${ITPLAN_OMPL_STATISTICS} ${PROJECT_SOURCE_DIR}/examples/harbour.yaml ${CMAKE_CURRENT_BINARY_DIR}/ompl-log)
  else()
    message(WARNING "ompl_benchmark_statistics not found: the OMPL log's reader test is left out "
                    "(scripts/install-deps.sh installs ompl-demos)")
  endif()
  # The East River example re-imported from the NYC zip and compared with geopandas (skipped without the zip).
  add_test(NAME io.map_import_nyc
    COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/check_nyc_map.py $<TARGET_FILE:itplan>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/map-import-nyc)
  set_tests_properties(io.map_import_nyc PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  foreach(example river field lake)
    add_test(NAME io.graphml_networkx.${example}
      COMMAND ${ITPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/check_graphml.py $<TARGET_FILE:itplan>
              ${PROJECT_SOURCE_DIR}/examples/${example}.yaml ${CMAKE_CURRENT_BINARY_DIR}/graphml-${example})
  endforeach()
endif()

# The tree is formatted by .clang-format (scripts/format.sh formats it).
find_program(ITPLAN_CLANG_FORMAT clang-format)
if(ITPLAN_CLANG_FORMAT)
  add_test(NAME style.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
endif()

# The Python module with pytest (Debian's python3-pytest), as a user imports it from build/python.
if(ITPLAN_PYTHON_MODULE_PYTHON)
  execute_process(COMMAND ${ITPLAN_PYTHON_MODULE_PYTHON} -c "import pytest, numpy" RESULT_VARIABLE no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest EQUAL 0)
    add_test(NAME python.pytest
      COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python ITPLAN_EXE=$<TARGET_FILE:itplan>
              ${ITPLAN_PYTHON_MODULE_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
    set_tests_properties(python.pytest PROPERTIES TIMEOUT 900)
  else()
    message(WARNING "pytest or numpy missing for ${ITPLAN_PYTHON_MODULE_PYTHON}: the Python tests are left out")
  endif()
endif()
