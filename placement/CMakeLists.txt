# NLopt stays in AutoPlacement.cpp; CGAL is reached through geometry's FreeSpace only.
find_package(NLopt REQUIRED)
itplan_module(placement COMPONENT placement
  SOURCES src/Shoreline.cpp src/Stations.cpp src/TravelTimes.cpp src/Objective.cpp src/AutoPlacement.cpp src/NloptSearch.cpp
    src/StationSearches.cpp
  PUBLIC itplan_geometry itplan_graph itplan_templates itplan_scenario itplan_planner
  PRIVATE NLopt::nlopt)
