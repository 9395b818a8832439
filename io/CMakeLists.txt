find_package(nlohmann_json REQUIRED)
itplan_module(io
  SOURCES src/Diagnostic.cpp src/YamlValues.cpp src/YamlPrescan.cpp src/ScenarioLoader.cpp
          src/PlanJson.cpp src/Graphml.cpp
  PUBLIC itplan_search
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
