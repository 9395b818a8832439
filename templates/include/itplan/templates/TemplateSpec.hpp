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
};

struct TemplateSpec {
  std::string name;
  double handoff_cost = 0.0;              // W, seconds
  std::vector<Participant> participants;  // two or more
};

struct TemplateSettings {
  long template_samples = 60;  // PRM samples per participant when a template is built
};

}  // namespace itplan::templates
