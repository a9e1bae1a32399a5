// `smarm merge`: the CSVs of a sweep's shards joined into the CSV the whole sweep writes.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace smarm::cli {

/// The arguments of `smarm merge`.
struct MergeOptions {
  std::string out;                  ///< The merged CSV ("-": standard output).
  std::vector<std::string> shards;  ///< In any order.
};

/// Declares the command and its options on `app`, to fill `opt`.
CLI::App* add_merge_command(CLI::App& app, MergeOptions& opt);

/// Merges the shards (core/study/sweep.hpp). Returns 0; throws BadInput naming the shard
/// missing, given twice, cut short or from another sweep.
int merge_command(const MergeOptions& opt);

}  // namespace smarm::cli
