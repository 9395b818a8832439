#include "Pictures.hpp"

#include <itplan/io/PlanWriter.hpp>

namespace itplan::cli {

void write_map(const std::filesystem::path& file, const scenario::Scenario& scenario,
               const render::PlanDrawing& drawing, const render::PictureOptions& options) {
  const bool png = file.extension() == ".png";
  io::write_file_atomically(
      file, png ? render::map_png(scenario, drawing, options) : render::map_svg(scenario, drawing, options));
}

}  // namespace itplan::cli
