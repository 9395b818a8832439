// The export formats of `itplan export` (docs/formats.md section 10), and
// which one a file's name asks for.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace itplan::exports {

enum class Format { mcap, geojson, gpkg, csv };

std::optional<Format> format_from_string(std::string_view name);
const char* to_string(Format format);
// The format a file's extension names (.mcap, .geojson or .json, .gpkg, .csv); none for another.
std::optional<Format> format_of_path(const std::string& path);
// Whether the format is written by maps/ (through GDAL) rather than here.
inline bool geographic(Format f) { return f == Format::geojson || f == Format::gpkg; }

}  // namespace itplan::exports
