itplan_module(geometry
  SOURCES
    src/Pose2.cpp src/Footprint.cpp src/World.cpp src/Curves.cpp src/Motion.cpp
    src/SegmentGrid.cpp src/FreeSpace.cpp src/FootprintDistance.cpp
    src/cgal/RegionGeometryCgal.cpp src/cgal/PolygonCheckCgal.cpp
  PUBLIC itplan_core Eigen3::Eigen
  PRIVATE CGAL::CGAL Boost::headers)  # Boost.Container in FreeSpace.cpp
# CGAL checks its preconditions only without NDEBUG; we validate input ourselves.
set_source_files_properties(src/cgal/RegionGeometryCgal.cpp src/cgal/PolygonCheckCgal.cpp
  PROPERTIES COMPILE_OPTIONS "-Wno-shadow")
# CGAL's arrangements reach their DCEL records through static casts between
# base and wrapper types that UBSan's vptr check flags (a known pattern of
# CGAL, harmless in practice); every other UB check stays on.
if(ITPLAN_SANITIZE OR ITPLAN_BUILD_FUZZ)
  set_property(SOURCE src/cgal/RegionGeometryCgal.cpp APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
