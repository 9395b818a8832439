itplan_module(templates
  SOURCES src/TemplateSpec.cpp src/TemplateBuilder.cpp src/CombinedRoadmap.cpp
  PUBLIC itplan_geometry itplan_graph)
