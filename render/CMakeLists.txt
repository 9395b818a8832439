# Pictures (SVG as text, PNG on cairo) and the HTML viewer.
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# The viewer's script and style, compiled into the library (plan.html is self-contained).
file(READ src/viewer/viewer.js VIEWER_JS)
file(READ src/viewer/viewer.css VIEWER_CSS)
configure_file(src/viewer/ViewerAssets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/viewer/viewer.js src/viewer/viewer.css)
itplan_module(render COMPONENT render
  SOURCES src/picture/SvgCanvas.cpp src/picture/PngCanvas.cpp src/picture/Palette.cpp src/picture/Map.cpp
          src/picture/Drawing.cpp src/picture/Timeline.cpp src/picture/Labels.cpp
          src/viewer/PlanHtml.cpp ${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.cpp
  PUBLIC itplan_io
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO)
target_include_directories(itplan_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/viewer)
