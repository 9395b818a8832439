// Templates whose parts several agent types may take (type: [truck, lorry]):
// one template built for each choice of types, every one tiled at each
// placement; and what an infeasible task says when a type hands over nowhere.
#include "support/Planning.hpp"

#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/planner/ScenarioTemplates.hpp>

#include <gtest/gtest.h>

namespace itplan::test {
namespace {

TEST(MixedFleet, ALorryTakesTheDocksLandPartAndTheCheckerAcceptsThePlan) {
  const Planned p = plan_scenario(example("mixed-fleet"));
  ASSERT_EQ(p.result.status, planner::Status::solved) << p.text;
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  EXPECT_EQ(p.types(), (std::vector<std::string>{"lorry", "boat", "truck"}));
  const auto& legs = p.json["tasks"][0]["subtasks"];
  EXPECT_EQ(legs[0]["robot"], "lorry1");
  EXPECT_EQ(legs[0]["handoff"]["template"], "dock");  // the scenario's name, whichever types took the parts
  EXPECT_TRUE(p.loaded.warnings.empty());
}

TEST(MixedFleet, EachChoiceOfTypesIsATemplateOfItsOwnAndOneTypeBuildsAsBefore) {
  const io::LoadedScenario mixed = io::load_scenario_text(example("mixed-fleet"), "mixed.yaml");
  const auto variants = planner::build_scenario_template_variants(mixed.scenario, 0, 7);
  ASSERT_EQ(variants.size(), 2u);
  EXPECT_EQ(variants[0].participants[0].type, mixed.scenario.agent_type_index("truck"));
  EXPECT_EQ(variants[1].participants[0].type, mixed.scenario.agent_type_index("lorry"));
  for (const auto& v : variants) {
    EXPECT_EQ(v.spec, 0u);
    EXPECT_EQ(v.participants[1].type, mixed.scenario.agent_type_index("boat"));
  }
  // The first variant is the template of every part's first type, from the same seed stream.
  const auto first = planner::build_scenario_template(mixed.scenario, 0, 7);
  EXPECT_EQ(first.participants[0].poses, variants[0].participants[0].poses);
  EXPECT_EQ(first.participants[1].edges, variants[0].participants[1].edges);
  // The lorry's own roadmap: built for its footprint, not the truck's.
  EXPECT_NE(variants[1].participants[0].poses, variants[0].participants[0].poses);

  // Three parts with two, one and three types: six templates, the last part's choice varying fastest.
  templates::TemplateSpec spec{"three", 1.0, {{"a", {}, {}, {"b"}}, {"c", {}, {}}, {"d", {}, {}, {"e", "f"}}}};
  std::vector<std::string> seen;
  for (const auto& v : templates::variants(spec)) {
    std::string types;
    for (const auto& part : v.participants) {
      EXPECT_TRUE(part.alternatives.empty());
      types += part.type;
    }
    seen.push_back(types);
  }
  EXPECT_EQ(seen, (std::vector<std::string>{"acd", "ace", "acf", "bcd", "bce", "bcf"}));
  EXPECT_EQ(templates::templates_text({spec}), "three (a or b, c, d or e or f)");
}

TEST(MixedFleet, ATypeListIsWrittenBackAsOne) {
  const io::LoadedScenario mixed = io::load_scenario_text(example("mixed-fleet"), "mixed.yaml");
  const std::string text = io::scenario_yaml(mixed.scenario);
  EXPECT_NE(text.find("{type: [\"truck\", \"lorry\"], start:"), std::string::npos) << text;
  const io::LoadedScenario again = io::load_scenario_text(text, "again.yaml");
  EXPECT_EQ(again.scenario.templates[0].participants[0].alternatives, std::vector<std::string>{"lorry"});
}

TEST(MixedFleet, ALorryNoTemplateNamesIsWarnedOfAndTheInfeasibleTaskNamesTheMissingLink) {
  const std::string text = replaced(example("mixed-fleet"), "{type: [truck, lorry],", "{type: truck,");
  const Planned p = plan_scenario(text);
  ASSERT_EQ(p.loaded.warnings.size(), 1u);
  const auto& w = p.loaded.warnings.front();
  EXPECT_EQ(w.path, "agent_types.lorry");
  EXPECT_NE(w.message.find("agent type 'lorry' takes part in no template, so its robots never hand over "
                           "(templates: dock (truck, boat))"),
            std::string::npos)
      << w.str();
  ASSERT_EQ(p.result.status, planner::Status::infeasible);
  const std::string& message = p.result.tasks[0].message;
  EXPECT_NE(message.find("no template lets a lorry hand over (templates: dock (truck, boat))"), std::string::npos)
      << message;
  // The truck's template has room: only the lorry is named.
  EXPECT_EQ(message.find("a truck"), std::string::npos) << message;

  // A lorry the template names, at a west dock too narrow for it (it would stand in the water; the truck
  // would not): the message says so instead.
  const Planned q = plan_scenario(replaced(example("mixed-fleet"), "  - {template: dock, pose: [45, 30, 0]}",
                                           "  - {template: dock, pose: [45.6, 30, 0]}"));
  ASSERT_EQ(q.result.status, planner::Status::infeasible) << q.text;
  EXPECT_NE(q.result.tasks[0].message.find("no placement that a lorry can reach has room for it to hand over "
                                           "(templates: dock (truck or lorry, boat))"),
            std::string::npos)
      << q.result.tasks[0].message;
}

}  // namespace
}  // namespace itplan::test
