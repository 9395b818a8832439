# The Python module `itplan` (pybind11): built with the project when Debian's
# python3 with its development files, numpy and pybind11 are there; not in the
# sanitizer builds (the interpreter would need the sanitizer runtime preloaded).
if(ITPLAN_SANITIZE OR ITPLAN_BUILD_FUZZ)
  return()
endif()
# Debian's /usr/bin/python3 unless the user names another: a python3 earlier on
# PATH (pyenv, a virtualenv) would otherwise be picked, without its numpy.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "itplan: the Python module is left out (needs python3-dev and pybind11-dev: scripts/install-deps.sh)")
  return()
endif()
message(STATUS "itplan: the Python module is built for ${Python3_EXECUTABLE} (Python ${Python3_VERSION})")
set(ITPLAN_PYTHON_MODULE_PYTHON ${Python3_EXECUTABLE} PARENT_SCOPE)

# NO_EXTRAS: no link-time optimisation, which would make every build slower for little.
pybind11_add_module(_itplan NO_EXTRAS src/Module.cpp src/Errors.cpp src/Objects.cpp src/Planning.cpp src/Views.cpp src/Execution.cpp)
target_link_libraries(_itplan PRIVATE itplan::run itplan::run_export itplan::render itplan::maps)
target_compile_options(_itplan PRIVATE ${ITPLAN_WARNINGS})
target_compile_definitions(_itplan PRIVATE ITPLAN_VERSION="${PROJECT_VERSION}")
# build/python/itplan is the package: the extension beside the pure-Python files.
set(package_dir ${PROJECT_BINARY_DIR}/python/itplan)
set_target_properties(_itplan PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
foreach(file __init__.py __init__.pyi py.typed sweep.py)
  configure_file(itplan/${file} ${package_dir}/${file} COPYONLY)
endforeach()

# The interpreter's package folder under the install prefix: Debian's python3
# reads PREFIX/lib/python3.X/dist-packages for PREFIX=/usr/local (its default
# scheme names the folder relative to /usr as local/lib/..., hence the strip).
execute_process(COMMAND ${Python3_EXECUTABLE} -c
                        "import sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '', 'base': ''}).lstrip('/'); print(p[len('local/'):] if p.startswith('local/') else p)"
                OUTPUT_VARIABLE python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS _itplan LIBRARY DESTINATION ${python_site}/itplan)
install(FILES itplan/__init__.py itplan/__init__.pyi itplan/py.typed itplan/sweep.py DESTINATION ${python_site}/itplan)
