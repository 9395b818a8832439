itplan_module(graph
  SOURCES src/Roadmap.cpp src/NearestNeighbors.cpp src/Prm.cpp
  PUBLIC itplan_geometry Boost::headers)
