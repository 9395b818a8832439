itplan_module(run COMPONENT run
  SOURCES src/Run.cpp src/BenchRow.cpp src/OmplLog.cpp src/Simulation.cpp src/Execute.cpp src/SimulationUnderFaults.cpp
  PUBLIC itplan_io itplan_placement itplan_planner)
# Plans out to other tools' formats (CSV, GeoJSON, GeoPackage): a target of
# its own, so that the pipeline above needs no GDAL.
itplan_module(run_export COMPONENT export
  SOURCES src/Export.cpp
  PUBLIC itplan_export itplan_maps)
target_compile_definitions(itplan_run_export PRIVATE ITPLAN_VERSION="${PROJECT_VERSION}")  # the bag's library
