// A sweep's shards: the CSV one shard writes, read back strictly, and the shards of one sweep
// joined into the CSV the whole sweep writes. A shard's CSV is
//
//   # smarm sweep shard 2/4: runs [100, 200) of 400
//   # sweep identity 0123456789abcdef, format 2
//   run,controller.K,…,error
//   100,5,…,
//
// the shard's place in the split, the sweep's identity (core/study/sweep_identity.hpp), the
// whole sweep's header after a `run` column, and each run's row (write_sweep_csv's) after
// its number; a verified sweep's (--verify) with its spread columns and verdict. Merging checks
// that every shard is of the same sweep and split, holds each of its runs exactly once and in
// order, whole, and refuses anything else with one line naming the file and the line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "core/study/sweep.hpp"

namespace smarm {

/// Which part of which sweep a shard is.
struct ShardHead {
  std::size_t index = 1;  ///< K of K/N, 1-based.
  std::size_t count = 1;  ///< N.
  std::size_t begin = 0;  ///< Its runs [begin, end): shard_range(index, count, total).
  std::size_t end = 0;
  std::size_t total = 0;       ///< The whole sweep's runs.
  std::uint64_t identity = 0;  ///< sweep_identity() of the whole sweep.
  bool operator==(const ShardHead&) const = default;
};

/// One row of a shard: the run's number and its row as the whole sweep writes it (no line
/// break).
struct ShardRow {
  std::size_t run = 0;
  std::string text;
  bool operator==(const ShardRow&) const = default;
};

/// A shard's CSV, parsed.
struct ShardFile {
  ShardHead head;
  std::string header;  ///< The whole sweep's header line (without the `run` column).
  std::vector<ShardRow> rows;
  bool operator==(const ShardFile&) const = default;
};

/// Shard `index` of `count` (1 ≤ index ≤ count) of `sweep`: its runs and the sweep's
/// identity.
ShardHead shard_head(const Sweep& sweep, std::size_t index, std::size_t count);

/// The shard's finished rows of `rows` (Sweep::run's), in run order: all of them unless the
/// sweep was stopped.
ShardFile shard_file(const Sweep& sweep, const std::vector<SweepRow>& rows, const ShardHead& head);

/// The first line of a shard's CSV: "# smarm sweep shard 2/4: runs [100, 200) of 400".
std::string shard_comment(std::size_t index, std::size_t count, std::size_t begin, std::size_t end,
                          std::size_t total);

/// Writes the shard's CSV (the layout above).
void write_shard_csv(std::ostream& out, const ShardFile& shard);

/// Reads a shard's CSV; `where` (its file name) starts every error. Lines may end in CRLF and
/// blank lines may follow the rows. Throws std::runtime_error "WHERE:LINE: reason" for
/// anything else that is not a whole shard as write_shard_csv writes it: another layout or
/// format, a place in the split that is not shard_range()'s, a row cut short, with another
/// number of cells, a cell that is not a number, a run out of order, twice or outside the
/// shard, or runs missing (an interrupted shard).
ShardFile read_shard(std::string_view text, const std::string& where);

/// Joins shard CSVs (in any order) into the CSV the whole sweep writes: the header once, the
/// rows in run order. Throws std::runtime_error naming the file (and the line): a shard that
/// read_shard() refuses, missing, given twice, of another split or of another sweep (another
/// identity).
void merge_sweep_shards(const std::vector<std::filesystem::path>& shards, std::ostream& out);

}  // namespace smarm
