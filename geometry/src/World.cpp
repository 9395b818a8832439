#include <itplan/geometry/AgentType.hpp>
#include <itplan/geometry/World.hpp>

#include <algorithm>

namespace itplan::geometry {

bool polygon_contains(const Polygon& polygon, const Point2& p) {
  bool inside = false;
  for (std::size_t i = 0, n = polygon.size(), j = n - 1; i < n; j = i++) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

const std::string& World::kind_at(const Point2& p) const {
  for (auto r = terrain.rbegin(); r != terrain.rend(); ++r) {
    if (!polygon_contains(r->polygon, p)) continue;
    const bool in_hole =
        std::any_of(r->holes.begin(), r->holes.end(), [&](const Polygon& h) { return polygon_contains(h, p); });
    if (!in_hole) return r->kind;
  }
  return default_terrain;
}

std::vector<std::string> World::kinds() const {
  std::vector<std::string> out{default_terrain};
  for (const auto& r : terrain)
    if (std::find(out.begin(), out.end(), r.kind) == out.end()) out.push_back(r.kind);
  return out;
}

const char* to_string(MotionModel model) {
  switch (model) {
    case MotionModel::dubins:
      return "dubins";
    case MotionModel::reeds_shepp:
      return "reeds_shepp";
    case MotionModel::holonomic:
      break;
  }
  return "holonomic";
}

bool AgentType::allows(const std::string& kind) const {
  return std::find(terrain.begin(), terrain.end(), kind) != terrain.end();
}

}  // namespace itplan::geometry
