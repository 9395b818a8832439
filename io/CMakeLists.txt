itplan_module(io
  SOURCES src/Diagnostic.cpp src/YamlValues.cpp src/YamlPrescan.cpp src/ScenarioLoader.cpp
  PUBLIC itplan_search
  PRIVATE yaml-cpp)
