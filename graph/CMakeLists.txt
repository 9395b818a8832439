itplan_module(graph
  SOURCES src/Roadmap.cpp src/NearestNeighbors.cpp src/Prm.cpp src/Components.cpp
  PUBLIC itplan_geometry Boost::headers)
