// Text as one CSV field (RFC 4180), for every CSV itplan writes (trajectories,
// arrivals): as it is, or quoted, with quotes doubled, when it holds a comma,
// a quote or a line break. Names are the user's and may hold any of them.
#pragma once

#include <string>

namespace itplan::io {

std::string csv_field(const std::string& text);

}  // namespace itplan::io
