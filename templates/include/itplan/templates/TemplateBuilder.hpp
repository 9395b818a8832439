// Alg. 1 of the Interaction Templates report: each participant plans from its
// start to its goal in an empty world, with every other participant standing
// at its goal as an obstacle; its roadmap and final configuration are kept,
// and every pair of final configurations is joined by an interaction edge of
// weight W (the hand-off cost), in both directions.
#pragma once

#include <itplan/Error.hpp>
#include <itplan/core/Rng.hpp>
#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/AgentType.hpp>
#include <itplan/graph/PrmSettings.hpp>
#include <itplan/templates/TemplateSpec.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace itplan::templates {

// One participant's roadmap in the template frame; its edges were checked in
// the empty world (the tiles' edges are checked again, lazily, in the real one).
struct ParticipantRoadmap {
  int type = -1;  // agent type index
  std::vector<geometry::Pose2> poses;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // each once
  std::uint32_t start = 0;                                     // index of the start pose
  std::uint32_t goal = 0;                                      // index of the final configuration (interaction pose)
};

struct BuiltTemplate {
  std::string name;
  double handoff_cost = 0.0;
  std::vector<ParticipantRoadmap> participants;
  // The scenario's template this is a variant of (placements name it); set by
  // the caller that builds a scenario's templates.
  std::size_t spec = 0;
};

// A template that cannot be built (a participant cannot reach its goal).
class TemplateError : public Error {
 public:
  TemplateError(std::string template_name, int participant, const std::string& message)
      : Error(message), template_name_(std::move(template_name)), participant_(participant) {}
  const std::string& template_name() const { return template_name_; }
  int participant() const { return participant_; }  // index in the spec

 private:
  std::string template_name_;
  int participant_;
};

// `types` are the scenario's agent types; participant types are looked up by name.
// Throws core::Stopped when `stop` expires.
BuiltTemplate build_template(const TemplateSpec& spec, const std::vector<geometry::AgentType>& types, long samples,
                             const graph::PrmSettings& prm, core::Rng& rng, const core::StopCondition& stop = {});

}  // namespace itplan::templates
