#include "support/Paths.hpp"

namespace itplan::test {

const char* source_dir() { return ITPLAN_SOURCE_DIR; }
const char* itplan_exe() { return ITPLAN_EXE; }

}  // namespace itplan::test
