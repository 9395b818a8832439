itplan_module(graph PUBLIC itplan_geometry)
