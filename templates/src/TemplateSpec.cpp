#include <itplan/templates/TemplateSpec.hpp>

namespace itplan::templates {

std::vector<std::string> Participant::types() const {
  std::vector<std::string> out{type};
  out.insert(out.end(), alternatives.begin(), alternatives.end());
  return out;
}

std::vector<TemplateSpec> variants(const TemplateSpec& spec) {
  std::vector<TemplateSpec> out{spec};
  for (auto& p : out.front().participants) p.alternatives.clear();
  // Each participant's choices multiply the variants so far, the later
  // participants' choices varying fastest.
  for (std::size_t j = 0; j < spec.participants.size(); ++j) {
    const auto& alternatives = spec.participants[j].alternatives;
    if (alternatives.empty()) continue;
    std::vector<TemplateSpec> grown;
    for (const auto& v : out)
      for (const auto& type : spec.participants[j].types()) {
        grown.push_back(v);
        grown.back().participants[j].type = type;
      }
    out = std::move(grown);
  }
  return out;
}

std::string templates_text(const std::vector<TemplateSpec>& specs) {
  std::string out;
  for (const auto& spec : specs) {
    out += (out.empty() ? "" : ", ") + spec.name + " (";
    for (std::size_t j = 0; j < spec.participants.size(); ++j) {
      const auto types = spec.participants[j].types();
      for (std::size_t k = 0; k < types.size(); ++k) out += (k == 0 ? (j == 0 ? "" : ", ") : " or ") + types[k];
    }
    out += ")";
  }
  return out.empty() ? "none" : out;
}

}  // namespace itplan::templates
