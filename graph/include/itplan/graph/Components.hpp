// Which vertices of a roadmap motion can join: components over the usable
// motion edges (interaction and task edges left out), so that one label is
// one place a robot can drive within its agent type's layer.
#pragma once

#include <itplan/graph/Roadmap.hpp>

#include <vector>

namespace itplan::graph {

// Per vertex, the smallest vertex id of its component.
std::vector<VertexId> motion_components(const Roadmap& roadmap);

}  // namespace itplan::graph
