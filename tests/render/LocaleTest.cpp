// What itplan writes is the same in a process whose locale writes numbers
// with a decimal comma (a host program, a Python script, may have set one):
// SVG coordinates as "12,5" would be a broken picture.
#include <itplan/render/Picture.hpp>

#include "support/Planning.hpp"

#include <itplan/geometry/Pose2.hpp>
#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <clocale>
#include <locale>
#include <stdexcept>
#include <utility>

namespace itplan::test {
namespace {

struct Written {
  std::string map_svg, timeline_svg, html, plan_json, graphml;
};

Written write_all(const Planned& p) {
  const auto& s = p.loaded.scenario;
  const render::PlanDrawing drawing = render::drawing_of(s, p.result);
  return {render::map_svg(s, drawing), render::timeline_svg(s, p.result.schedule),
          render::plan_html(s, drawing, p.text, "plan.json"), io::plan_json(s, p.result, 7),
          io::roadmap_graphml(s, {}, p.result.queried, 7)};
}

TEST(Locale, ADecimalCommaLocaleChangesNoByteOfWhatIsWritten) {
  const Planned p = plan_scenario(example("river"));
  ASSERT_EQ(p.result.status, planner::Status::solved);
  const Written plain = write_all(p);
  const char* chosen = nullptr;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8"})
    if (std::setlocale(LC_NUMERIC, name)) {
      chosen = name;
      break;
    }
  if (!chosen) GTEST_SKIP() << "no locale with a decimal comma is installed (scripts/install-deps.sh makes de_DE)";
  const Written comma = write_all(p);
  std::setlocale(LC_NUMERIC, "C");
  EXPECT_EQ(comma.map_svg, plain.map_svg) << chosen;
  EXPECT_EQ(comma.timeline_svg, plain.timeline_svg) << chosen;
  EXPECT_EQ(comma.html, plain.html) << chosen;
  EXPECT_EQ(comma.plan_json, plain.plan_json) << chosen;
  EXPECT_EQ(comma.graphml, plain.graphml) << chosen;
  EXPECT_NE(plain.map_svg.find("points=\""), std::string::npos);
}

// A host program may set the global C++ locale too (std::locale::global),
// which every std::ostream follows: "12,5" for numbers and "1.000" for
// integers in German. Pictures, plan.json, GraphML over a real roadmap, a
// written scenario and the scenario check's messages stay as in "C".
TEST(Locale, AGlobalCppLocaleChangesNoByteOfWhatIsWritten) {
  const Planned p = plan_scenario(example("river"));
  ASSERT_EQ(p.result.status, planner::Status::solved);
  planner::Planner planner(p.loaded.scenario, p.loaded.free_spaces, 7);
  planner.build();
  scenario::Scenario bad = p.loaded.scenario;
  bad.robots[0].start = {1234.5, 30.25, 0.5};  // outside the world: a message with numbers
  const auto write = [&] {
    Written w = write_all(p);
    w.graphml = io::roadmap_graphml(p.loaded.scenario, planner.roadmap(), p.result.queried, 7);
    std::string messages;
    for (const auto& problem : scenario::check_scenario(bad).problems) messages += problem.message + "\n";
    return std::pair{w, io::scenario_yaml(p.loaded.scenario) + messages + geometry::to_string(bad.robots[0].start)};
  };
  const auto [plain, plain_text] = write();
  std::locale comma;
  try {
    comma = std::locale("de_DE.UTF-8");
  } catch (const std::runtime_error&) {
    GTEST_SKIP() << "no de_DE.UTF-8 locale is installed (scripts/install-deps.sh makes it)";
  }
  const std::locale before = std::locale::global(comma);
  const auto [german, german_text] = write();
  std::locale::global(before);
  std::setlocale(LC_ALL, "C");
  // Compared by hand: gtest's line diff of two long texts takes gigabytes.
  const auto same = [](const std::string& a, const std::string& b) {
    const auto at = std::mismatch(a.begin(), a.end(), b.begin(), b.end()).first - a.begin();
    return a == b ? testing::AssertionSuccess()
                  : testing::AssertionFailure()
                        << "first difference at byte " << at << ": '" << a.substr(static_cast<std::size_t>(at), 40)
                        << "' against '" << b.substr(static_cast<std::size_t>(at), 40) << "'";
  };
  EXPECT_TRUE(same(german.map_svg, plain.map_svg));
  EXPECT_TRUE(same(german.timeline_svg, plain.timeline_svg));
  EXPECT_TRUE(same(german.html, plain.html));
  EXPECT_TRUE(same(german.plan_json, plain.plan_json));
  EXPECT_TRUE(same(german.graphml, plain.graphml));
  EXPECT_TRUE(same(german_text, plain_text));
  EXPECT_NE(plain_text.find("1234.5"), std::string::npos) << plain_text;
  EXPECT_GT(plain.graphml.size(), 10000u);  // a roadmap of hundreds of poses
}

}  // namespace
}  // namespace itplan::test
