// Which best-first search answers shortest-path queries (planner.search).
#pragma once

namespace itplan::graph {

enum class SearchAlgorithm { astar, dijkstra };

}  // namespace itplan::graph
