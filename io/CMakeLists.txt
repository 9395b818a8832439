find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
itplan_module(io
  SOURCES src/Diagnostic.cpp src/Utf8.cpp src/YamlValues.cpp src/YamlPrescan.cpp src/ScenarioLoader.cpp
          src/PlanJson.cpp src/Graphml.cpp src/ScenarioWriter.cpp
          src/picture/SvgCanvas.cpp src/picture/PngCanvas.cpp src/picture/Palette.cpp src/picture/Map.cpp
          src/picture/Drawing.cpp src/picture/Timeline.cpp src/picture/Labels.cpp
  PUBLIC itplan_scenario itplan_planner
  PRIVATE Boost::headers yaml-cpp nlohmann_json::nlohmann_json PkgConfig::CAIRO)
