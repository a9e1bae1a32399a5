// --verify[=N] and --verify-seed S, shared by run, sweep, compare and paper: each result
// recomputed under N perturbations (core/study/verify.hpp), each figure with its spread.
#pragma once

#include <optional>
#include <string>

#include "core/study/verify.hpp"

namespace CLI {
class App;
}

namespace smarm::cli {

/// The options as given (read strictly by verify_settings()).
struct VerifyOptions {
  std::string count;  ///< Empty: no --verify; "4" for --verify alone.
  std::string seed = "1";
};

/// Declares --verify[=N] and --verify-seed on a command.
void add_verify_options(CLI::App& cmd, VerifyOptions& opt);

/// The settings, or nothing without --verify. Throws BadInput for an N outside 0 …
/// kMaxPerturbations or a seed that is not a whole number, and for --verify-seed without
/// --verify.
std::optional<VerifySettings> verify_settings(const VerifyOptions& opt);

}  // namespace smarm::cli
