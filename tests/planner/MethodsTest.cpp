// The method registry (planner/Methods.hpp): every name and alias finds its
// method and writes back as files write it, and every declared parameter
// reads and writes the planner setting it names, refusing what the scenario
// file refuses.
#include <itplan/Error.hpp>
#include <itplan/planner/Methods.hpp>

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace itplan::test {
namespace {

using planner::MethodInfo;
using planner::MethodParam;
using scenario::PlannerSettings;

// Every parameter's value, as text.
std::string values(const MethodInfo& m, const PlannerSettings& s) {
  std::string all;
  for (const MethodParam& p : m.params) all += p.name + "=" + p.get(s) + ";";
  return all;
}

// A value of the parameter other than the default, in its range.
std::string other_value(const MethodParam& p, const PlannerSettings& defaults) {
  if (p.kind == "boolean") return p.get(defaults) == "true" ? "false" : "true";
  if (p.kind == "choice") {
    const std::string first = p.range.substr(0, p.range.find(' '));
    return first == p.get(defaults) ? p.range.substr(p.range.rfind(' ') + 1) : first;
  }
  if (p.kind == "real") return "0.25";
  return p.get(defaults) == "1" ? "2" : "1";
}

TEST(Methods, EveryNameAndAliasFindsItsMethodAndNamesAreUnique) {
  std::set<std::string> names;
  ASSERT_EQ(planner::registered_methods().front().method, planner::Method::it);
  for (const MethodInfo& m : planner::registered_methods()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    EXPECT_EQ(planner::find_method(m.name), &m);
    EXPECT_EQ(&planner::method_info(m.method), &m);
    EXPECT_EQ(planner::to_string(m.method), m.name);
    for (const std::string& alias : m.aliases) {
      EXPECT_TRUE(names.insert(alias).second) << alias;
      EXPECT_EQ(planner::method_from_string(alias), m.method);
    }
    EXPECT_FALSE(m.params.empty());
  }
  EXPECT_EQ(planner::find_method("rrt"), nullptr);
  EXPECT_EQ(planner::method_from_string("ffrob"), planner::Method::ffrob);
}

TEST(Methods, EachParameterWritesTheSettingItNamesAndNoOther) {
  const PlannerSettings defaults;
  for (const MethodInfo& m : planner::registered_methods())
    for (const MethodParam& p : m.params) {
      PlannerSettings s = defaults;
      planner::set_param(m, s, p.name + "=" + p.get(defaults));
      EXPECT_EQ(values(m, s), values(m, defaults)) << m.name << " " << p.name;
      const std::string value = other_value(p, defaults);
      planner::set_param(m, s, p.name + "=" + value);
      EXPECT_EQ(p.get(s), value) << m.name << " " << p.name;
      // Only that one moved.
      for (const MethodParam& q : m.params) {
        if (q.name == p.name) continue;
        EXPECT_EQ(q.get(s), q.get(defaults)) << p.name << " moved " << q.name;
      }
    }
}

TEST(Methods, TheBaselineDeclaresOnlyWhatItReads) {
  const MethodInfo& tmp = planner::method_info(planner::Method::ffrob);
  for (const char* it_only : {"insertion", "improvement.iterations", "detours", "smoothing"})
    EXPECT_EQ(planner::find_param(tmp, it_only), nullptr) << it_only;
  for (const MethodParam& p : tmp.params)
    EXPECT_NE(planner::find_param(planner::method_info(planner::Method::it), p.name), nullptr) << p.name;
}

TEST(Methods, ValuesOutsideTheirRangeAndUnknownNamesAreRefusedSayingWhatWasExpected) {
  const MethodInfo& it = planner::method_info(planner::Method::it);
  PlannerSettings s;
  const auto message = [&](const std::string& assignment) {
    try {
      planner::set_param(it, s, assignment);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("samples=0"), "samples: expected 1 to 1000000, found '0'");
  EXPECT_EQ(message("samples=12x"), "samples: expected 1 to 1000000, found '12x'");
  EXPECT_EQ(message("improvement.iterations=10001"), "improvement.iterations: expected 0 to 10000, found '10001'");
  EXPECT_EQ(message("resolution=nan"), "resolution: expected a number above 0, found 'nan'");
  EXPECT_EQ(message("resolution=-1"), "resolution: expected a number above 0, found '-1'");
  EXPECT_EQ(message("smoothing=yes"), "smoothing: expected true or false, found 'yes'");
  EXPECT_EQ(message("search=bfs"), "search: expected astar or dijkstra, found 'bfs'");
  EXPECT_EQ(message("samples"), "expected NAME=VALUE, found 'samples'");
  EXPECT_NE(message("rewiring=1").find("method 'it' has no parameter 'rewiring' (it has samples, k,"),
            std::string::npos);
  EXPECT_EQ(PlannerSettings{}.prm.samples, s.prm.samples);  // nothing refused was half applied
}

}  // namespace
}  // namespace itplan::test
