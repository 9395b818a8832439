itplan_module(geometry
  SOURCES
    src/Pose2.cpp src/Footprint.cpp src/World.cpp src/Motion.cpp src/Rng.cpp
    src/SegmentGrid.cpp src/FreeSpace.cpp
    src/cgal/RegionGeometryCgal.cpp src/cgal/PolygonCheckCgal.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL)
# CGAL checks its preconditions only without NDEBUG; we validate input ourselves.
set_source_files_properties(src/cgal/RegionGeometryCgal.cpp src/cgal/PolygonCheckCgal.cpp
  PROPERTIES COMPILE_OPTIONS "-Wno-shadow")
