// Trajectories as one CSV file (docs/formats.md section 10): a header
// `robot,t,x,y,theta`, then every sample of plan.json's trajectories,
// sorted by robot name, then time; numbers as the shortest text that reads
// back as the same double, so that pandas reads what plan.json holds.
#pragma once

#include <itplan/io/PlanRecord.hpp>

#include <string>

namespace itplan::exports {

std::string trajectories_csv(const io::PlanRecord& plan);

}  // namespace itplan::exports
