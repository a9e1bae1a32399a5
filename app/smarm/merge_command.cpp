#include "app/smarm/merge_command.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "app/smarm/exit_status.hpp"
#include "app/smarm/output_file.hpp"
#include "core/study/sweep_shard.hpp"

namespace smarm::cli {

CLI::App* add_merge_command(CLI::App& app, MergeOptions& opt) {
  CLI::App* cmd = app.add_subcommand(
      "merge", "Join the CSVs of a sweep's shards into the CSV the whole sweep writes");
  cmd->add_option("out", opt.out, "The merged CSV (- for standard output)")
      ->required()
      ->type_name("OUT.csv");
  cmd->add_option("shards", opt.shards, "The shards' CSVs, in any order")
      ->required()
      ->type_name("SHARD.csv...");
  return cmd;
}

int merge_command(const MergeOptions& opt) {
  std::vector<std::filesystem::path> paths(opt.shards.begin(), opt.shards.end());
  OutputFile out = open_output("merge", opt.out);
  try {
    merge_sweep_shards(paths, out.file->stream());
  } catch (const std::runtime_error& e) {  // FileError too: each names its file
    throw BadInput(std::string("merge: ") + e.what());
  }
  commit(out);
  if (!out.file->is_standard_output()) {
    std::fprintf(stderr, "merge: %zu shards, wrote %s\n", paths.size(), opt.out.c_str());
  }
  return 0;
}

}  // namespace smarm::cli
