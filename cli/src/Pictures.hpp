// Writing the pictures a command was asked for: one file per format, whole
// or not at all.
#pragma once

#include <itplan/render/Picture.hpp>

#include <filesystem>
#include <string>

namespace itplan::cli {

// Writes the map to `file`: PNG when its name ends in .png, else SVG.
void write_map(const std::filesystem::path& file, const scenario::Scenario& scenario,
               const render::PlanDrawing& drawing, const render::PictureOptions& options);

}  // namespace itplan::cli
