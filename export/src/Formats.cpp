#include <itplan/export/Formats.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace itplan::exports {

std::optional<Format> format_from_string(std::string_view name) {
  if (name == "mcap") return Format::mcap;
  if (name == "geojson") return Format::geojson;
  if (name == "gpkg") return Format::gpkg;
  if (name == "csv") return Format::csv;
  return std::nullopt;
}

const char* to_string(Format format) {
  switch (format) {
    case Format::mcap:
      return "mcap";
    case Format::geojson:
      return "geojson";
    case Format::gpkg:
      return "gpkg";
    case Format::csv:
      return "csv";
  }
  return "csv";
}

std::optional<Format> format_of_path(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".json") return Format::geojson;
  if (extension.size() < 2) return std::nullopt;
  return format_from_string(extension.substr(1));
}

}  // namespace itplan::exports
