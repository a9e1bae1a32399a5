// What smarm's exit status says, and the error that ends a command with status 2.
#pragma once

#include <stdexcept>

namespace smarm::cli {

inline constexpr int kExitBadInput = 2;       ///< Bad input, or an output that cannot be written.
inline constexpr int kExitSolverFailed = 3;   ///< The solver failed (the message gives the time).
inline constexpr int kExitInterrupted = 130;  ///< Interrupted (Ctrl-C: 128 + SIGINT).

/// Bad input, or an output that cannot be written: one line on stderr, exit status 2. Thrown,
/// never std::exit(), so every open output file removes its temporary on the way out.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace smarm::cli
