#include "BadInput.hpp"

#include "ExitStatus.hpp"

#include <iostream>

namespace itplan::cli {

int report_bad_input(const io::InputError& error, const std::string& file) {
  std::size_t errors = 0;
  for (const auto& d : error.diagnostics()) {
    std::cerr << d.str() << '\n';
    errors += d.severity == search::Severity::error;
  }
  std::cout << file << ": invalid, " << errors << (errors == 1 ? " error" : " errors") << '\n';
  return kBadInput;
}

}  // namespace itplan::cli
