// How every command reports a rejected input: each diagnostic on standard
// error, a one-line verdict on standard output.
#pragma once

#include <itplan/io/Diagnostic.hpp>

#include <string>

namespace itplan::cli {

// Prints the diagnostics and returns the bad-input exit status.
int report_bad_input(const io::InputError& error, const std::string& file);

}  // namespace itplan::cli
