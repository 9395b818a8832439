itplan_module(search
  SOURCES src/Scenario.cpp src/ScenarioCheck.cpp src/LazySearch.cpp src/TaskNodes.cpp src/Subtask.cpp
          src/Auction.cpp src/ItPlanner.cpp src/Trajectory.cpp src/Reservations.cpp
          src/Sipp.cpp src/Schedule.cpp src/Planner.cpp
          src/tmp/Strips.cpp src/tmp/ForwardSearch.cpp src/tmp/HandoffDomain.cpp src/tmp/FfrobPlanner.cpp
  PUBLIC itplan_geometry itplan_graph itplan_templates)
