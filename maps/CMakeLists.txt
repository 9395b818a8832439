# Map import: vector and raster sources through GDAL, ROS occupancy grids.
find_package(GDAL CONFIG REQUIRED)
find_package(GEOS CONFIG REQUIRED)  # its C API only, to bound GDAL's geometry work (GeosInterrupt.cpp)
itplan_module(maps COMPONENT maps
  SOURCES src/MapImport.cpp src/VectorSource.cpp src/RasterSource.cpp src/RosMap.cpp src/Georef.cpp src/PlanGeodata.cpp
          src/GeosInterrupt.cpp src/LocalFiles.cpp
  PUBLIC itplan_io
  PRIVATE yaml-cpp GDAL::GDAL GEOS::geos_c)
