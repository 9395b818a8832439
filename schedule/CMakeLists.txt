itplan_module(schedule
  SOURCES src/Trajectory.cpp src/Reservations.cpp src/SpatialHash.cpp src/DepartureTrials.cpp src/Sipp.cpp src/Schedule.cpp
    src/GuideCache.cpp src/PlanFacts.cpp
  PUBLIC itplan_geometry itplan_graph itplan_search)
# The proven makespan bound (schedule/MakespanBound.hpp) needs no scheduler:
# a target of its own, so that a program can bound a fleet without one.
itplan_module(makespan_bound
  SOURCES src/bound/MakespanBound.cpp src/bound/FreeDistance.cpp
  PUBLIC itplan_geometry itplan_graph itplan_scenario)
