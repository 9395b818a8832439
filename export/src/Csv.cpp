#include <itplan/core/Numbers.hpp>
#include <itplan/export/Csv.hpp>
#include <itplan/io/CsvField.hpp>

#include <algorithm>
#include <vector>

namespace itplan::exports {
using io::csv_field;

std::string trajectories_csv(const io::PlanRecord& plan) {
  std::vector<const io::PlanRecord::Robot*> robots;
  for (const auto& r : plan.robots) robots.push_back(&r);
  std::stable_sort(robots.begin(), robots.end(), [](const auto* a, const auto* b) { return a->name < b->name; });
  std::string out = "robot,t,x,y,theta\n";
  for (const auto* r : robots) {
    const std::string name = csv_field(r->name);
    for (const auto& s : r->trajectory)  // times do not go back: sorted already
      out += name + "," + core::exact_text(s.t) + "," + core::exact_text(s.pose.x) + "," + core::exact_text(s.pose.y) +
             "," + core::exact_text(s.pose.theta) + "\n";
  }
  return out;
}

}  // namespace itplan::exports
