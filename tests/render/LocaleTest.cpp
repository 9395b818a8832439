// What itplan writes is the same in a process whose locale writes numbers
// with a decimal comma (a host program, a Python script, may have set one):
// SVG coordinates as "12,5" would be a broken picture.
#include <itplan/render/Picture.hpp>

#include "support/Planning.hpp"

#include <gtest/gtest.h>

#include <clocale>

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

}  // namespace
}  // namespace itplan::test
