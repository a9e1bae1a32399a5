#include "core/scenario/scenario_error.hpp"

#include "core/base/text.hpp"

namespace smarm {
namespace {

// The longest key a message quotes, characters: every key the project defines fits
// ("steps[12].scenario.compare[3].voltage.start_frequency_Hz"); a stranger's is cut.
constexpr std::size_t kMaxQuotedKey = 64;

}  // namespace

ScenarioError::ScenarioError(std::string where, std::string key, std::string reason)
    : std::runtime_error(printable(where) + ": " +
                         (key.empty() ? "" : excerpt(key, kMaxQuotedKey) + ": ") +
                         printable(reason)),
      where_(std::move(where)),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

}  // namespace smarm
