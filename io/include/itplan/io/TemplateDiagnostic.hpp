// A template that cannot be built (templates::TemplateError), as a problem of
// the scenario file at its participant's line and column: how `validate`,
// `plan` and the Python module all report it.
#pragma once

#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/templates/TemplateBuilder.hpp>

namespace itplan::io {

Diagnostic template_diagnostic(const LoadedScenario& loaded, const templates::TemplateError& error);

}  // namespace itplan::io
