// `smarm paper --verify`: the paper's figures (summary.json's numbers,
// core/study/paper_captions.hpp) measured again from each perturbation of its two runs
// (core/study/verify.hpp), each number with its spread.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "core/scenario/scenario.hpp"
#include "core/study/verify.hpp"

namespace smarm {

/// summary.json's figures (paper_summary()) of the runs of `hysteresis` and `tracking`.
nlohmann::json measure_paper(const Scenario& hysteresis, const Scenario& tracking);

/// The verdict on `base` (measure_paper() of the two scenarios): every number of it
/// measured again under each perturbation of both runs, on up to `threads` threads. A
/// perturbation whose runs fail, or whose figures cannot be measured, is a failure.
Verdict verify_paper(const Scenario& hysteresis, const Scenario& tracking,
                     const nlohmann::json& base, const VerifySettings& v, int threads);

}  // namespace smarm
