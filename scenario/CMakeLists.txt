itplan_module(scenario
  SOURCES src/Scenario.cpp src/ScenarioCheck.cpp
  PUBLIC itplan_geometry itplan_graph itplan_templates)
