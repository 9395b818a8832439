#include <itplan/io/TemplateDiagnostic.hpp>

namespace itplan::io {

Diagnostic template_diagnostic(const LoadedScenario& loaded, const templates::TemplateError& error) {
  const std::string path =
      "templates." + error.template_name() + ".participants[" + std::to_string(error.participant()) + "]";
  return loaded.source.error(path, error.what());
}

}  // namespace itplan::io
