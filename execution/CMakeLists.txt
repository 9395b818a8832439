itplan_module(execution
  SOURCES src/Timeline.cpp src/SpaceConflicts.cpp src/ExecutionGraph.cpp src/Faults.cpp src/Executor.cpp
  PUBLIC itplan_schedule)
