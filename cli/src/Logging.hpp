// One spdlog sink on standard error for the whole program, quiet by default.
#pragma once

namespace itplan::cli {

// verbosity: -1 quiet (errors only), 0 default (warnings), 1 info, 2+ debug.
void setup_logging(int verbosity);

}  // namespace itplan::cli
