// A fit's result for people and for programs (`smarm fit`, its --json, the window's table).
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/fit/fit_problem.hpp"
#include "core/fit/fit_result.hpp"

namespace smarm {

/// "24.03 ± 0.12": a value and its interval to the interval's second significant digit.
std::string value_with_interval(const FitEstimate& e);

/// The result as text: each value with its interval and range, each output's residual RMS
/// and noise, the correlation matrix, the warnings and what the fit cost.
std::string fit_report_text(const FitProblem& problem, const FitResult& result,
                            const std::string& log_name);

/// The same as one JSON object (NaN as null).
nlohmann::json fit_report_json(const FitProblem& problem, const FitResult& result,
                               const std::string& log_name);

}  // namespace smarm
