itplan_module(baseline
  SOURCES src/Strips.cpp src/ForwardSearch.cpp src/HandoffDomain.cpp src/FfrobPlanner.cpp
  PUBLIC itplan_geometry itplan_graph itplan_search)
