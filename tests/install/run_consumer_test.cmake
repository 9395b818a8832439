# Installs the build into a fresh prefix, then configures, builds and runs
# examples/embedding, a program that finds it with find_package(itplan) and
# plans a scenario built in C++, with GDAL, GEOS, NLopt and cairo hidden
# from CMake and pkg-config: a program that only plans needs none of them.
# Then a program that asks for every component draws a map, and asking for
# maps with GDAL hidden fails.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
set(flags "")
if(SANITIZE)
  set(flags "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
set(hidden -DCMAKE_DISABLE_FIND_PACKAGE_GDAL=ON -DCMAKE_DISABLE_FIND_PACKAGE_GEOS=ON
           -DCMAKE_DISABLE_FIND_PACKAGE_NLopt=ON
           -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON)
execute_process(COMMAND ${CMAKE_COMMAND} -E env PKG_CONFIG_LIBDIR=${WORK_DIR}/no-pkgconfig
                        ${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/embedding" -B "${WORK_DIR}/build"
                        -G "${GENERATOR}" -DCMAKE_CXX_COMPILER=${COMPILER}
                        "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" ${flags} ${hidden}
                RESULT_VARIABLE rc OUTPUT_VARIABLE configure_out ERROR_VARIABLE configure_err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed: ${rc}\n${configure_out}\n${configure_err}")
endif()
# A newcomer's first configure is quiet: the example sets a build type, so CGAL has nothing to warn about.
if(configure_out MATCHES "performance notice" OR configure_err MATCHES "performance notice")
  message(FATAL_ERROR "configuring the consumer printed CGAL's notice:\n${configure_out}\n${configure_err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed: ${rc}")
endif()
# Linked without them, too (not merely configured).
file(READ "${WORK_DIR}/build/build.ninja" link_rules)
if(link_rules MATCHES "gdal|geos|nlopt|cairo")
  message(FATAL_ERROR "the embedding example links a component's dependency: ${CMAKE_MATCH_0}")
endif()
execute_process(COMMAND "${WORK_DIR}/build/embedding" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "embedding printed: ${out}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "task crate: solved" OR NOT out MATCHES "task back: solved"
   OR NOT out MATCHES "ferry \\(boat\\) carries it")
  message(FATAL_ERROR "the embedding example failed (${rc}): ${out}")
endif()
# Every component: a program that plans the river through run::run_scenario,
# draws it with render and calls into maps.
set(all_dir "${WORK_DIR}/components")
file(MAKE_DIRECTORY "${all_dir}")
file(WRITE "${all_dir}/CMakeLists.txt" "cmake_minimum_required(VERSION 3.20)
project(itplan_components LANGUAGES CXX)
set(CMAKE_BUILD_TYPE Release)
set(CMAKE_CXX_STANDARD 20)
find_package(itplan 0.1 REQUIRED COMPONENTS render maps run)
add_executable(components main.cpp)
target_link_libraries(components PRIVATE itplan::itplan)
")
file(WRITE "${all_dir}/main.cpp" [=[
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/maps/MapImport.hpp>
#include <itplan/render/Picture.hpp>
#include <itplan/run/Run.hpp>
#include <cstdio>
int main(int, char** argv) {
  const auto loaded = itplan::io::load_scenario_file(argv[1]);
  const auto run = itplan::run::run_scenario(loaded, {});
  const std::string svg = itplan::render::map_svg(loaded.scenario, itplan::render::drawing_of(loaded.scenario, run.result));
  std::printf("%s %s\n", itplan::maps::kind_problem("land") ? "bad" : "ok", svg.find("<svg") != std::string::npos ? "ok" : "bad");
  return run.status() == itplan::planner::Status::solved ? 0 : 1;
}
]=])
execute_process(COMMAND ${CMAKE_COMMAND} -S "${all_dir}" -B "${all_dir}/build" -G "${GENERATOR}"
                        -DCMAKE_CXX_COMPILER=${COMPILER} "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" ${flags}
                RESULT_VARIABLE rc OUTPUT_VARIABLE configure_out ERROR_VARIABLE configure_err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring with every component failed: ${rc}\n${configure_out}\n${configure_err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${all_dir}/build" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building with every component failed: ${rc}")
endif()
execute_process(COMMAND "${all_dir}/build/components" "${SOURCE_DIR}/examples/river.yaml" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out STREQUAL "ok ok\n")
  message(FATAL_ERROR "the components program failed (${rc}): ${out}")
endif()
# Asking for maps where GDAL cannot be found fails at configure time, naming the component.
execute_process(COMMAND ${CMAKE_COMMAND} -S "${all_dir}" -B "${all_dir}/build-hidden" -G "${GENERATOR}"
                        -DCMAKE_CXX_COMPILER=${COMPILER} "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" ${hidden}
                RESULT_VARIABLE rc OUTPUT_VARIABLE configure_out ERROR_VARIABLE configure_err)
if(rc EQUAL 0 OR NOT configure_err MATCHES "component maps needs GDAL")
  message(FATAL_ERROR "asking for maps without GDAL configured (${rc}):\n${configure_out}\n${configure_err}")
endif()

# The Python module, where it was built, is installed beside the libraries and imports from there.
file(GLOB built_module "${BUILD_DIR}/python/itplan/_itplan*.so")
if(built_module AND EXISTS /usr/bin/python3)
  file(GLOB_RECURSE installed "${WORK_DIR}/prefix/_itplan*.so")
  if(NOT installed)
    message(FATAL_ERROR "cmake --install did not install the Python module")
  endif()
  list(GET installed 0 module)
  get_filename_component(package "${module}" DIRECTORY)
  get_filename_component(site "${package}" DIRECTORY)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site} /usr/bin/python3 -c
                          "import itplan, os; assert itplan.__file__.startswith(os.environ['PYTHONPATH']); print(itplan.plot.__doc__.split()[0])"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "Draws")
    message(FATAL_ERROR "the installed Python module does not import: ${out}${err}")
  endif()
endif()
