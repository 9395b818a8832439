itplan_module(search
  SOURCES src/TaskNodes.cpp src/Subtask.cpp src/Auction.cpp src/TaskFlow.cpp src/StaffedComponents.cpp src/PathSmoothing.cpp
    src/LatticeJoins.cpp
  PUBLIC itplan_geometry itplan_graph itplan_templates itplan_scenario)
