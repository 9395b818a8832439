# itplan_module(NAME [COMPONENT C] SOURCES ... PUBLIC ... PRIVATE ...)
# One folder, one target: itplan_NAME, aliased itplan::NAME, exported as itplan::NAME.
# A module without sources is a header-only INTERFACE target. COMPONENT names
# the find_package(itplan COMPONENTS ...) component whose export set holds it
# (none: the core, found always), so that a consumer finds a component's
# dependencies only when it asks for that component.
set(ITPLAN_COMPONENTS "" CACHE INTERNAL "")
function(itplan_module name)
  cmake_parse_arguments(M "" "COMPONENT" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(M_COMPONENT)
    set(export_set itplan-${M_COMPONENT}-targets)
    set(components ${ITPLAN_COMPONENTS})
    list(APPEND components ${M_COMPONENT})
    list(REMOVE_DUPLICATES components)
    set(ITPLAN_COMPONENTS "${components}" CACHE INTERNAL "")
  else()
    set(export_set itplanTargets)
  endif()
  set(target itplan_${name})
  if(M_SOURCES)
    add_library(${target} STATIC ${M_SOURCES})
    target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
    target_link_libraries(${target} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
    target_compile_options(${target} PRIVATE ${ITPLAN_WARNINGS})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
    target_link_libraries(${target} INTERFACE ${M_PUBLIC})
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(itplan::${name} ALIAS ${target})
  install(TARGETS ${target} EXPORT ${export_set}
          ARCHIVE DESTINATION lib LIBRARY DESTINATION lib RUNTIME DESTINATION bin)
  install(DIRECTORY include/ DESTINATION include)
endfunction()
