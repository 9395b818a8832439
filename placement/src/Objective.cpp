#include <itplan/placement/Objective.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace itplan::placement {

PlacementObjective::PlacementObjective(const TravelTimes& times, std::vector<Slot> slots, std::vector<TaskEnds> tasks)
    : times_(times), slots_(std::move(slots)), tasks_(std::move(tasks)) {
  for (std::size_t i = 0; i < slots_.size(); ++i)
    if (slots_[i].automatic()) automatic_.push_back(i);
}

bool PlacementObjective::blends(const std::vector<double>& u, std::vector<std::vector<Blend>>& out) const {
  out.assign(slots_.size(), {});
  std::size_t next_auto = 0;
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    const Slot& slot = slots_[s];
    const std::size_t n = slot.types.size();
    if (!slot.automatic()) {
      out[s].resize(n);
      for (std::size_t p = 0; p < n; ++p) out[s][p] = {{slot.fixed_points[p], -1}, {1.0, 0.0}};
      continue;
    }
    const double at = u[next_auto++];
    if (at < 0) continue;  // left out
    const auto& st = *slot.stations;
    // The stations around `at`: st[i].u <= at < st[j].u (the last of equal ones at a join of lines).
    const std::size_t upper = static_cast<std::size_t>(
        std::upper_bound(st.begin(), st.end(), at, [](double v, const Station& a) { return v < a.u; }) - st.begin());
    const std::size_t j = std::min(upper, st.size() - 1);
    const std::size_t i = upper == 0 ? 0 : std::min(upper - 1, st.size() - 1);
    const double span = st[j].u - st[i].u;
    const double w = span > 0 ? std::clamp((at - st[i].u) / span, 0.0, 1.0) : 0.0;
    if ((w < 1.0 && !st[i].valid) || (w > 0.0 && !st[j].valid)) return false;
    out[s].resize(n);
    for (std::size_t p = 0; p < n; ++p) {
      Blend& b = out[s][p];
      b.point[0] = slot.station_points[i][p];
      b.weight[0] = 1.0 - w;
      b.point[1] = slot.station_points[j][p];
      b.weight[1] = w;
    }
  }
  return true;
}

double PlacementObjective::between(const Blend& a, const Blend& b) const {
  double sum = 0.0;
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y) {
      const double w = a.weight[x] * b.weight[y];
      if (w > 0.0) sum += w * times_.time(a.point[x], b.point[y]);
    }
  return sum;  // infinite when any weighted part is unreachable
}

double PlacementObjective::from_ends(const std::vector<int>& ends, const Blend& b) const {
  double best = kUnreachable;
  for (const int e : ends) {
    double sum = 0.0;
    for (int y = 0; y < 2; ++y)
      if (b.weight[y] > 0.0) sum += b.weight[y] * times_.time(e, b.point[y]);
    best = std::min(best, sum);
  }
  return best;
}

double PlacementObjective::task_cost(std::size_t task, const std::vector<double>& u) const {
  std::vector<std::vector<Blend>> where;
  if (!blends(u, where)) return kInvalidPlacement;
  const TaskEnds& ends = tasks_[task];
  // Nodes: 0 start, 1 goal, then every participant of every slot placed.
  struct Node {
    std::size_t slot, participant;
  };
  std::vector<Node> nodes;
  for (std::size_t s = 0; s < where.size(); ++s)
    for (std::size_t p = 0; p < where[s].size(); ++p) nodes.push_back({s, p});
  const std::size_t n = nodes.size() + 2;
  auto type_of = [&](std::size_t v) { return slots_[nodes[v - 2].slot].types[nodes[v - 2].participant]; };
  auto blend_of = [&](std::size_t v) -> const Blend& { return where[nodes[v - 2].slot][nodes[v - 2].participant]; };
  // One robot carrying it all the way, of whichever type is quickest; the same in every round below.
  double direct = kUnreachable;
  for (std::size_t t = 0; t < ends.start.size(); ++t)
    for (const int s : ends.start[t])
      for (const int g : ends.goal[t]) direct = std::min(direct, times_.time(s, g));
  auto edge = [&](std::size_t a, std::size_t b) {
    if (a == b || b == 0 || a == 1) return kUnreachable;  // out of the start, into the goal
    if (a == 0 && b == 1) return direct;
    if (a == 0) return from_ends(ends.start[type_of(b)], blend_of(b));
    if (b == 1) return from_ends(ends.goal[type_of(a)], blend_of(a));
    const Node& x = nodes[a - 2];
    const Node& y = nodes[b - 2];
    double cost = kUnreachable;
    if (x.slot == y.slot) cost = slots_[x.slot].handoff_cost;  // two participants of one placement
    if (type_of(a) == type_of(b)) cost = std::min(cost, between(blend_of(a), blend_of(b)));
    return cost;
  };
  // Dense Dijkstra: a handful of nodes.
  std::vector<double> d(n, kUnreachable);
  std::vector<char> done(n, 0);
  d[0] = 0.0;
  for (std::size_t round = 0; round < n; ++round) {
    std::size_t v = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && d[i] < kUnreachable && (v == n || d[i] < d[v])) v = i;
    if (v == n || v == 1) break;
    done[v] = 1;
    for (std::size_t w = 0; w < n; ++w)
      if (!done[w]) d[w] = std::min(d[w], d[v] + edge(v, w));
  }
  return d[1] < kUnreachable ? d[1] : kNoFlow;
}

double PlacementObjective::operator()(const std::vector<double>& u) const {
  if (tasks_.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    const double c = task_cost(t, u);
    if (c >= kInvalidPlacement) return kInvalidPlacement;
    sum += c;
  }
  return sum / static_cast<double>(tasks_.size());
}

}  // namespace itplan::placement
