# Installs the build into a fresh prefix, then configures, builds and runs
# examples/embedding, a program that finds it with find_package(itplan) and
# plans a scenario built in C++.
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
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/embedding" -B "${WORK_DIR}/build"
                        -G "${GENERATOR}" -DCMAKE_CXX_COMPILER=${COMPILER}
                        "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" ${flags}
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
execute_process(COMMAND "${WORK_DIR}/build/embedding" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "embedding printed: ${out}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "task crate: solved" OR NOT out MATCHES "task back: solved"
   OR NOT out MATCHES "ferry \\(boat\\) carries it")
  message(FATAL_ERROR "the embedding example failed (${rc}): ${out}")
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
