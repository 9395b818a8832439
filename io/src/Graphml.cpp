#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>
#include <itplan/io/PlanWriter.hpp>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphml.hpp>
#include <boost/property_map/dynamic_property_map.hpp>

#include <boost/make_shared.hpp>

#include <zlib.h>

#include <sstream>

namespace itplan::io {
namespace {

struct NodeOut {
  std::string agent_type, role, task;
  double x = 0, y = 0, theta = 0;
  std::string robot;  // the robot whose start this vertex is, else empty
};
struct EdgeOut {
  std::string kind, template_name;
  double weight = 0;
  int placement = -1;
  bool checked = false;
};
using ExportGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, NodeOut, EdgeOut>;

const char* role_name(graph::VertexRole r) {
  switch (r) {
    case graph::VertexRole::roadmap:
      return "roadmap";
    case graph::VertexRole::template_vertex:
      return "template";
    case graph::VertexRole::interaction:
      return "interaction";
    case graph::VertexRole::task_start:
      return "task_start";
    case graph::VertexRole::task_goal:
      return "task_goal";
  }
  return "";
}

const char* kind_name(graph::EdgeKind k) {
  switch (k) {
    case graph::EdgeKind::motion:
      return "motion";
    case graph::EdgeKind::interaction:
      return "interaction";
    case graph::EdgeKind::task:
      return "task";
  }
  return "";
}

// Boost's own adaptor prints doubles with an ostream's default 6 digits, which
// would round weights and poses; this one prints the shortest text that reads
// back as the same double.
template <class PropertyMap>
class ExactDoubleMap : public boost::dynamic_property_map {
 public:
  using Key = typename boost::property_traits<PropertyMap>::key_type;
  explicit ExactDoubleMap(PropertyMap map) : map_(map) {}
  boost::any get(const boost::any& key) override { return boost::get(map_, boost::any_cast<Key>(key)); }
  std::string get_string(const boost::any& key) override {
    return core::exact_text(boost::get(map_, boost::any_cast<Key>(key)));
  }
  void put(const boost::any&, const boost::any&) override { throw boost::dynamic_const_put_error(); }
  const std::type_info& key() const override { return typeid(Key); }
  const std::type_info& value() const override { return typeid(double); }

 private:
  PropertyMap map_;
};

template <class PropertyMap>
void exact(boost::dynamic_properties& dp, const std::string& name, PropertyMap map) {
  dp.insert(name, boost::make_shared<ExactDoubleMap<PropertyMap>>(map));
}

}  // namespace

std::string roadmap_graphml(const scenario::Scenario& s, const graph::Roadmap& r,
                            const std::vector<scenario::Task>& tasks, std::uint64_t seed,
                            const std::vector<graph::VertexId>& robot_starts) {
  ExportGraph g(r.num_vertices());
  for (graph::VertexId v = 0; v < r.num_vertices(); ++v) {
    const auto& d = r.vertex(v);
    g[v] = {d.layer >= 0 ? s.agent_types[d.layer].name : "",
            role_name(d.role),
            d.task >= 0 ? tasks[d.task].name : "",
            d.pose.x,
            d.pose.y,
            d.pose.theta,
            ""};
  }
  for (std::size_t i = 0; i < robot_starts.size() && i < s.robots.size(); ++i)
    g[robot_starts[i]].robot = s.robots[i].name;
  for (const graph::Edge e : r.edges()) {
    if (!r.usable(e)) continue;  // the graph the final search ran on
    const auto& d = r.edge(e);
    EdgeOut out{kind_name(d.kind), d.kind == graph::EdgeKind::interaction ? s.templates[d.template_index].name : "",
                d.weight, d.kind == graph::EdgeKind::interaction ? d.placement : -1,
                d.kind != graph::EdgeKind::motion || r.verdict(e) == graph::Verdict::valid};
    boost::add_edge(r.source(e), r.target(e), out, g);
  }
  boost::dynamic_properties dp;
  dp.property("agent_type", get(&NodeOut::agent_type, g));
  dp.property("role", get(&NodeOut::role, g));
  exact(dp, "x", get(&NodeOut::x, g));
  exact(dp, "y", get(&NodeOut::y, g));
  exact(dp, "theta", get(&NodeOut::theta, g));
  dp.property("task", get(&NodeOut::task, g));
  dp.property("robot", get(&NodeOut::robot, g));
  dp.property("kind", get(&EdgeOut::kind, g));
  exact(dp, "weight", get(&EdgeOut::weight, g));
  dp.property("template", get(&EdgeOut::template_name, g));
  dp.property("placement", get(&EdgeOut::placement, g));
  dp.property("checked", get(&EdgeOut::checked, g));
  dp.property("scenario", boost::make_constant_property<ExportGraph*>(s.name));
  dp.property("seed", boost::make_constant_property<ExportGraph*>(static_cast<unsigned long long>(seed)));
  dp.property("version", boost::make_constant_property<ExportGraph*>(1));
  std::ostringstream out = core::text_stream();
  boost::write_graphml(out, g, dp, true);
  return out.str();
}

std::string gzip(const std::string& text) {
  z_stream z{};
  // 15 window bits + 16: a gzip header and trailer around the deflate stream.
  if (deflateInit2(&z, Z_BEST_SPEED, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw OutputError("zlib cannot start compressing");
  std::string out(deflateBound(&z, static_cast<uLong>(text.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (status != Z_STREAM_END) throw OutputError("zlib could not compress the roadmap");
  return out;
}

}  // namespace itplan::io
