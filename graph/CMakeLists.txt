itplan_module(graph
  SOURCES src/Roadmap.cpp src/NearestNeighbors.cpp src/Prm.cpp src/Components.cpp src/LazySearch.cpp
    src/DistanceFront.cpp src/Lattice.cpp
  PUBLIC itplan_geometry Boost::headers)  # BoostGraph.hpp, the roadmap as a BGL graph, is public
