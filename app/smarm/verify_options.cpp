#include "app/smarm/verify_options.hpp"

#include <limits>

#include <CLI/CLI.hpp>

#include "app/smarm/exit_status.hpp"
#include "app/smarm/option_values.hpp"

namespace smarm::cli {

void add_verify_options(CLI::App& cmd, VerifyOptions& opt) {
  // A flag with an optional value: --verify is --verify=4; `--verify 8` leaves 8 to the
  // command (a file name), so the number goes after '='.
  cmd.add_flag("--verify{" + std::to_string(kDefaultPerturbations) + "}", opt.count,
               "Recompute under N perturbations (default 4): tighter tolerances, the other step "
               "rule, a 1e-6 jitter of every plant parameter and gain; print each metric's "
               "spread and whether the result is robust")
      ->type_name("[=N]");
  cmd.add_option("--verify-seed", opt.seed, "Seed of --verify's jitter (default 1)")
      ->type_name("S");
}

std::optional<VerifySettings> verify_settings(const VerifyOptions& opt) {
  if (opt.count.empty()) {
    if (opt.seed != "1") throw BadInput("--verify-seed " + opt.seed + ": needs --verify");
    return std::nullopt;
  }
  VerifySettings v;
  v.perturbations =
      static_cast<int>(parse_count("--verify", opt.count, 0, kMaxPerturbations,
                                   "0 … " + std::to_string(kMaxPerturbations) + " perturbations"));
  v.seed = parse_count("--verify-seed", opt.seed, 0, std::numeric_limits<std::uint64_t>::max(),
                       "a whole number");
  return v;
}

}  // namespace smarm::cli
