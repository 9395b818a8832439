// Where the world lies on the map picture, for drawings laid over it (the
// viewer's moving robots): pixel = (left + (x - xmin) scale, top + (ymax - y) scale).
#pragma once

#include <itplan/render/Picture.hpp>

namespace itplan::render::picture {

struct MapFrame {
  double left, top, scale, xmin, ymax;
  double width, height;  // of the whole picture
};

MapFrame map_frame(const scenario::Scenario& scenario, const PlanDrawing& drawing, const PictureOptions& options);

}  // namespace itplan::render::picture
