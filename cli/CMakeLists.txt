add_executable(itplan src/main.cpp src/ValidateCommand.cpp src/Summary.cpp src/Logging.cpp
  src/BadInput.cpp src/PlanCommand.cpp src/RenderCommand.cpp src/Pictures.cpp src/BenchCommand.cpp
  src/Placing.cpp src/PlaceCommand.cpp src/OptionChecks.cpp src/Outputs.cpp src/ImportMapCommand.cpp
  src/SimulateCommand.cpp src/FaultOptions.cpp src/ServeCommand.cpp src/GuardedHttpServer.cpp src/GeorefCommand.cpp src/PlanFile.cpp
  src/ExportCommand.cpp src/MethodOptions.cpp src/ExecuteCommand.cpp)
# cpp-httplib for `itplan serve`: Debian builds it as a library, found by pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(itplan PRIVATE itplan::run itplan::service itplan::render itplan::maps itplan::run_export CLI11::CLI11 spdlog::spdlog
  PkgConfig::HTTPLIB)
target_compile_options(itplan PRIVATE ${ITPLAN_WARNINGS})
# httplib.h defines macros that Eigen's headers (in the files beside it) then trip over.
set_source_files_properties(src/GuardedHttpServer.cpp src/ServeCommand.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_compile_definitions(itplan PRIVATE ITPLAN_VERSION="${PROJECT_VERSION}")
install(TARGETS itplan RUNTIME DESTINATION bin)
