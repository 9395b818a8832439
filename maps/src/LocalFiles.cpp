// What import-map lets GDAL open. GDAL reads far more than files: URLs
// through /vsicurl/ and its HTTP drivers, standard input through
// /vsistdin/, and VRT or WMS documents that name further sources. A map
// from anyone must not make the machine fetch a URL or block on a pipe, so
// paths are checked and only drivers of self-contained local formats open.
#include "MapSources.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace itplan::maps::map {
namespace {

bool contains_nocase(std::string text, std::string what) {
  const auto lower = [](std::string& s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  };
  lower(text);
  lower(what);
  return text.find(what) != std::string::npos;
}

}  // namespace

const char* const* local_drivers(bool rasters_only) {
  static const char* const all[] = {"ESRI Shapefile",
                                    "GeoJSON",
                                    "GeoJSONSeq",
                                    "ESRIJSON",
                                    "TopoJSON",
                                    "GPKG",
                                    "SQLite",
                                    "CSV",
                                    "KML",
                                    "FlatGeobuf",
                                    "MapInfo File",
                                    "OpenFileGDB",
                                    "GPX",
                                    "GTiff",
                                    "PNG",
                                    "PNM",
                                    "BMP",
                                    "JPEG",
                                    "GIF",
                                    "AAIGrid",
                                    "HFA",
                                    nullptr};
  static const char* const rasters[] = {"GTiff", "PNG", "PNM", "BMP", "JPEG", "GIF", nullptr};
  return rasters_only ? rasters : all;
}

std::optional<std::string> local_file_problem(const std::string& path, bool archives) {
  if (path.empty()) return std::string("expected a file name, found an empty path");
  if (contains_nocase(path, "://")) return "'" + path + "' is a URL; import-map reads local files only";
  std::string file = path;
  if (contains_nocase(path.substr(0, 4), "/vsi")) {
    std::string inner;
    for (const char* prefix : {"/vsizip/", "/vsitar/", "/vsigzip/"})
      if (path.rfind(prefix, 0) == 0) inner = path.substr(std::string(prefix).size());
    if (!archives || inner.empty() || contains_nocase(inner, "/vsi"))
      return "'" + path + "' is a GDAL virtual file; import-map reads local files" +
             (archives ? std::string(" (and /vsizip/, /vsitar/, /vsigzip/ archives of them)") : std::string());
    return std::nullopt;  // GDAL finds the archive inside the path; a missing one is its error
  }
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) return std::string("no such file");
  if (std::filesystem::is_regular_file(status)) return std::nullopt;
  if (archives && std::filesystem::is_directory(status)) return std::nullopt;  // a folder of shapefiles
  return "'" + path + "' is not a regular file";
}

}  // namespace itplan::maps::map
