// A raster's cells as classes, shared by GeoTIFF/PNG rasters and ROS maps:
// the cells a box covers, read as numbers, classed, then polygonised by GDAL.
// Internal to io.
#pragma once

#include "MapSources.hpp"

#include <array>
#include <string>
#include <vector>

namespace itplan::maps::map {

struct ClassedGrid {
  int columns = 0, rows = 0;
  std::array<double, 6> transform{};  // GDAL's geotransform of the grid
  std::vector<GByte> cells;           // 0: no class; k: kinds[k - 1]
  std::vector<std::string> kinds;
};

struct Window {
  int x = 0, y = 0, columns = 0, rows = 0;
};

// The cells the box covers (the whole raster without one).
Window window_of(const MapImportOptions& options, const std::array<double, 6>& gt, int columns, int rows);

// Band values inside the window; refuses more than the cell limit.
std::vector<double> read_band(const MapImportOptions& options, GDALRasterBand& band, const Window& w);

// The class id (1-based, first-seen order) of a kind, added when new.
int class_id(ClassedGrid& grid, const std::string& kind);

// The vertices the grid's polygons will have: the cell corners where a
// class's outline turns (a lower bound of what GDAL writes, exact for
// outlines without collinear points).
long long outline_vertices(const ClassedGrid& grid);

// The classes' polygons, each with its kind; `what` names the source in messages.
// Refuses, before polygonising, a grid whose outlines would exceed what a
// scenario holds (or, with --simplify, what polygonising may take in memory).
SourceData polygonise(const MapImportOptions& options, const ClassedGrid& grid, const char* what);

// The extent a geotransform gives `columns` x `rows` cells, whatever the
// signs of its pixel sizes: xmin ymin xmax ymax.
std::array<double, 4> grid_extent(const std::array<double, 6>& gt, int columns, int rows);

}  // namespace itplan::maps::map
