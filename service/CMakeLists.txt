# The planning service behind `itplan serve`, transport-free: requests in,
# answers out (cli carries them over HTTP). A component of its own, as it
# draws the viewer (render, cairo).
itplan_module(service COMPONENT service
  SOURCES src/HttpMessage.cpp src/RequestPolicy.cpp src/PlanningService.cpp src/PlanChanges.cpp
  PUBLIC itplan_planner itplan_io itplan_render)
