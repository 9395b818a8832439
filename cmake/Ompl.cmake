# OMPL, for the benchmarks against it and the test of our curves against
# its own (never in the library's link line). Debian 12's pkg-config file
# for it is broken (a missing link folder), so its header and library are
# found by path. Defines the target itplan_ompl where OMPL is installed.
if(NOT TARGET itplan_ompl)
  find_path(OMPL_INCLUDE_DIR ompl/base/SpaceInformation.h PATH_SUFFIXES ompl-1.5 ompl)
  find_library(OMPL_LIBRARY ompl)
  if(OMPL_INCLUDE_DIR AND OMPL_LIBRARY)
    add_library(itplan_ompl INTERFACE)
    target_include_directories(itplan_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
    target_link_libraries(itplan_ompl INTERFACE ${OMPL_LIBRARY} Boost::headers Eigen3::Eigen)
  endif()
endif()
