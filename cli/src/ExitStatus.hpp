// Exit statuses of every itplan command (docs/formats.md section 4).
#pragma once

namespace itplan::cli {

enum ExitStatus : int {
  kSolved = 0,
  kInfeasible = 1,
  kBadInput = 2,
  kInternalError = 3,
  kTimeout = 4,
};

}  // namespace itplan::cli
