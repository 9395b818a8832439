itplan_module(schedule
  SOURCES src/Trajectory.cpp src/Reservations.cpp src/Sipp.cpp src/Schedule.cpp src/MakespanBound.cpp src/FreeDistance.cpp src/PlanFacts.cpp
  PUBLIC itplan_geometry itplan_graph itplan_search)
