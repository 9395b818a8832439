// An interaction template as the scenario defines it, in its own frame: the
// participants' start and goal poses and the hand-off cost W (Section IV-A and
// Alg. 1 of the Interaction Templates report).
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <string>
#include <vector>

namespace itplan::templates {

struct Participant {
  std::string type;       // agent type name
  geometry::Pose2 start;  // template frame
  geometry::Pose2 goal;   // template frame: its interaction pose
  // Further agent types that may take this part (`type: [truck, lorry]`):
  // the template is built for each choice of types (variants()).
  std::vector<std::string> alternatives{};

  // `type`, then the alternatives.
  std::vector<std::string> types() const;
};

struct TemplateSpec {
  std::string name;
  double handoff_cost = 0.0;              // W, seconds
  std::vector<Participant> participants;  // two or more
};

// One template of a single agent type per participant for each choice
// among the participants' types, the first participant's choice varying
// slowest; the first is the template of every participant's `type`. A
// template without alternatives is its only variant.
std::vector<TemplateSpec> variants(const TemplateSpec& spec);

// The templates for messages: "dock (truck, boat), ferry (truck or lorry,
// boat)"; "none" for none.
std::string templates_text(const std::vector<TemplateSpec>& specs);

struct TemplateSettings {
  long template_samples = 60;  // PRM samples per participant when a template is built
};

}  // namespace itplan::templates
