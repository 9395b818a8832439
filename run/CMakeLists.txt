itplan_module(run COMPONENT run
  SOURCES src/Run.cpp src/BenchRow.cpp src/Simulation.cpp
  PUBLIC itplan_io itplan_placement itplan_planner)
