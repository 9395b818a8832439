// The components task flows may enter, kept between searches: brought up to
// date from what was appended, found again when a join may have been lost,
// and always what a search from scratch finds.
#include <itplan/search/StaffedComponents.hpp>

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <vector>

namespace itplan::test {
namespace {

graph::VertexId vertex(graph::Roadmap& r, int layer) {
  graph::VertexData d;
  d.layer = layer;
  return r.add_vertex(d);
}

graph::Edge task_edge(graph::Roadmap& r, graph::VertexId a, graph::VertexId b) {
  graph::EdgeData d;
  d.kind = graph::EdgeKind::task;
  d.weight = 1.0;
  return r.add_edge(a, b, d);
}

std::vector<char> usable(const graph::Roadmap& r) {
  std::vector<char> out;
  for (const graph::Edge e : r.edges()) out.push_back(r.usable(e) ? 1 : 0);
  return out;
}

TEST(StaffedComponents, EdgesAddedLaterIntoAComponentWithoutRobotsAreTakenOut) {
  graph::Roadmap r;
  const auto a = vertex(r, 0), b = vertex(r, 0);
  r.add_motion(a, b, 1.0);
  search::StaffedComponents staffed;
  staffed.forbid_unstaffed(r, {a});
  // A task node joined to the robot's component and to a new one without robots.
  const auto t = vertex(r, -1), c = vertex(r, 0);
  const graph::Edge to_b = task_edge(r, t, b), to_c = task_edge(r, t, c);
  staffed.forbid_unstaffed(r, {a});
  EXPECT_TRUE(r.usable(to_b));
  EXPECT_FALSE(r.usable(to_c));
}

TEST(StaffedComponents, AMotionFoundInvalidCutsOffWhatLiesBeyondIt) {
  graph::Roadmap r;
  const auto a = vertex(r, 0), b = vertex(r, 0), t = vertex(r, -1);
  const std::uint32_t ab = r.add_motion(a, b, 1.0);
  const graph::Edge to_b = task_edge(r, t, b);
  search::StaffedComponents staffed;
  staffed.forbid_unstaffed(r, {a});
  EXPECT_TRUE(r.usable(to_b));
  r.set_verdict(ab, graph::Verdict::invalid);  // nothing appended, yet b is now alone
  staffed.forbid_unstaffed(r, {a});
  EXPECT_FALSE(r.usable(to_b));
}

// Random appends, verdicts and re-allowed edges between calls: the kept
// components take out exactly the edges a search from scratch does.
RC_GTEST_PROP(StaffedComponents, EqualsASearchFromScratchAfterEveryChange, ()) {
  graph::Roadmap r;
  for (int i = 0; i < 3; ++i) vertex(r, 0);
  const std::vector<graph::VertexId> robots{0};
  search::StaffedComponents staffed;
  const int steps = *rc::gen::inRange(1, 40);
  for (int step = 0; step < steps; ++step) {
    const auto n = static_cast<graph::VertexId>(r.num_vertices());
    const auto any = [&] { return static_cast<graph::VertexId>(*rc::gen::inRange<int>(0, static_cast<int>(n))); };
    switch (*rc::gen::inRange(0, 5)) {
      case 0:
        vertex(r, *rc::gen::inRange(-1, 2));
        break;
      case 1:
        r.add_motion(any(), any(), 1.0);
        break;
      case 2:
        task_edge(r, any(), any());
        break;
      case 3:
        if (r.num_motions() > 0)
          r.set_verdict(static_cast<std::uint32_t>(*rc::gen::inRange<int>(0, static_cast<int>(r.num_motions()))),
                        *rc::gen::element(graph::Verdict::invalid, graph::Verdict::valid));
        break;
      default:
        if (r.num_edges() > 0)
          r.allow(graph::Edge{static_cast<std::uint32_t>(*rc::gen::inRange<int>(0, static_cast<int>(r.num_edges())))});
        break;
    }
    graph::Roadmap fresh = r;
    staffed.forbid_unstaffed(r, robots);
    search::forbid_unstaffed_components(fresh, robots);
    RC_ASSERT(usable(r) == usable(fresh));
  }
}

}  // namespace
}  // namespace itplan::test
