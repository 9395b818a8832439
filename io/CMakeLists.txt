# The core formats: the scenario YAML read with located errors, plan.json and
# GraphML written, plan.json read back. Neither cairo nor GDAL: a program that
# only plans links this and the floors below.
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)  # roadmap.graphml.gz
itplan_module(io
  SOURCES src/Diagnostic.cpp src/Utf8.cpp src/YamlValues.cpp src/YamlPrescan.cpp src/ScenarioLoader.cpp src/ScenarioSections.cpp
          src/PlanJson.cpp src/PlanText.cpp src/Graphml.cpp src/ScenarioWriter.cpp src/TemplateDiagnostic.cpp
          src/Arrivals.cpp src/PlanRecord.cpp src/ExecutionJson.cpp src/JsonText.cpp src/JsonReader.cpp src/OutputFile.cpp src/Palette.cpp src/CsvField.cpp
  PUBLIC itplan_scenario itplan_planner itplan_execution nlohmann_json::nlohmann_json  # Arrivals.hpp: json_fwd
  PRIVATE Boost::headers yaml-cpp ZLIB::ZLIB)
