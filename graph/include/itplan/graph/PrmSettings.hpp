// Settings of the probabilistic roadmap (Kavraki et al. 1996) each agent type's
// layer is built with; the `planner` keys of a scenario (docs/formats.md section 1).
// Paper: Section IV-C (PRM parameters).
#pragma once

namespace itplan::graph {

struct PrmSettings {
  long samples = 400;       // PRM samples per agent type
  long k = 10;              // nearest neighbours tried per sample
  double resolution = 0.1;  // edge validation step, metres
};

}  // namespace itplan::graph
