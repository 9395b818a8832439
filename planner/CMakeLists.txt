itplan_module(planner
  SOURCES src/Status.cpp src/Methods.cpp src/ScenarioTemplates.cpp src/Planner.cpp src/Coordinator.cpp src/SchedulerCheckpoints.cpp src/PriorityRepair.cpp
    src/Improvement.cpp src/Insertion.cpp src/PlanQuery.cpp
    src/Session.cpp src/SessionFaults.cpp src/StopsForGood.cpp src/SessionPast.cpp src/BuiltRoadmap.cpp src/QueryContext.cpp
  PUBLIC itplan_scenario itplan_templates itplan_search itplan_schedule itplan_makespan_bound itplan_baseline itplan_execution)
