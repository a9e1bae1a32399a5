// A sweep's identity: a digest of everything that decides its rows, written into each of its
// shards so that `smarm merge` joins only shards of one sweep. Two sweeps that could write
// different rows have different identities; `--jobs`, `--csv` and the split do not count.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/scenario/scenario.hpp"
#include "core/study/sweep_plan.hpp"
#include "core/study/verify.hpp"

namespace smarm {

/// The version of what a sweep's rows and shards hold. 2: shards carry the sweep's identity
/// and every row's run number, key columns are written exactly, and draws are keyed by the
/// sampled key (1: none of these). A change to the rows' numbers or the shard's layout
/// raises it, so that shards of two versions never merge.
inline constexpr int kSweepFormat = 2;

/// The FNV-1a 64 digest of: kSweepFormat; the scenario `base` as JSON (after --set, every
/// key written, tables inline, keys sorted); each grid axis's key and values; each sampled
/// key's law and numbers; the number of draws and the seed; `metrics_from_s`; the CSV's
/// columns; with `verify` (`--verify`), its perturbations and seed, whose spreads and verdicts
/// the rows then carry. Numbers enter as their shortest exact text.
std::uint64_t sweep_identity(const Scenario& base, const SweepPlan& plan, double metrics_from_s,
                             const std::optional<VerifySettings>& verify = std::nullopt);

/// An identity as 16 lower-case hexadecimal digits.
std::string identity_text(std::uint64_t identity);

}  // namespace smarm
