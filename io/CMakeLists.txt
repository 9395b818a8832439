find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(ZLIB REQUIRED)
find_package(GDAL CONFIG REQUIRED)
find_package(GEOS CONFIG REQUIRED)  # its C API only, to bound GDAL's geometry work (GeosInterrupt.cpp)
# The viewer's script and style, compiled into the library (plan.html is self-contained).
file(READ src/viewer/viewer.js VIEWER_JS)
file(READ src/viewer/viewer.css VIEWER_CSS)
configure_file(src/viewer/ViewerAssets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/viewer/viewer.js src/viewer/viewer.css)
itplan_module(io
  SOURCES src/Diagnostic.cpp src/Utf8.cpp src/YamlValues.cpp src/YamlPrescan.cpp src/ScenarioLoader.cpp
          src/PlanJson.cpp src/PlanText.cpp src/Graphml.cpp src/ScenarioWriter.cpp src/TemplateDiagnostic.cpp
          src/picture/SvgCanvas.cpp src/picture/PngCanvas.cpp src/picture/Palette.cpp src/picture/Map.cpp
          src/picture/Drawing.cpp src/picture/Timeline.cpp src/picture/Labels.cpp
          src/viewer/PlanHtml.cpp ${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.cpp
          src/map/MapImport.cpp src/map/VectorSource.cpp src/map/RasterSource.cpp src/map/RosMap.cpp
          src/map/GeosInterrupt.cpp src/map/LocalFiles.cpp
  PUBLIC itplan_scenario itplan_planner
  PRIVATE Boost::headers yaml-cpp nlohmann_json::nlohmann_json PkgConfig::CAIRO ZLIB::ZLIB GDAL::GDAL GEOS::geos_c)
target_include_directories(itplan_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/viewer)
