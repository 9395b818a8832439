// Where the source tree and the built itplan command are. Only Paths.cpp is
// compiled with these absolute paths, so that every other test file's
// compile command is the same in any clone and ccache can reuse it.
#pragma once

namespace itplan::test {

const char* source_dir();  // the project's source folder
const char* itplan_exe();  // the itplan command under test

}  // namespace itplan::test
