// The viewer's script and style sheet (io/src/viewer/viewer.js and
// viewer.css), compiled in so that plan.html needs nothing beside it.
#pragma once

namespace itplan::render::viewer {

extern const char* const kScript;
extern const char* const kStyle;

}  // namespace itplan::render::viewer
