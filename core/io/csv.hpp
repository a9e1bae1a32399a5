// CSV logs of runs: the columns of kSampleFields and the controller's states, with a header
// row, one sample a row.
#pragma once

#include <filesystem>
#include <ostream>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/sim/sample.hpp"

namespace smarm {

/// The longest line a CSV log may have, bytes (a row of every column takes about 200).
inline constexpr std::size_t kMaxCsvLineBytes = 4096;

/// Writes the header and the samples: the columns of kSampleFields, then one column per
/// state of the controllers that ran (named by their kinds: beta_hat for the adaptive law),
/// in the order they first ran; a row leaves the columns of a law that was not running then
/// as nan. A run under one law has its states' columns only.
void write_csv(std::ostream& out, std::span<const Sample> samples);

/// A CSV log written a sample at a time (a run streamed to its file in constant memory):
/// the header at construction, with the controller-state columns given, then a row per
/// sample, as write_csv() writes them.
class CsvWriter {
 public:
  CsvWriter(std::ostream& out, std::vector<std::string_view> state_columns);
  void write(const Sample& s);

 private:
  std::ostream& out_;
  std::vector<std::string_view> states_;
  std::vector<std::vector<int>> slot_;  ///< Per kind, per state column: its state (−1: none).
};

/// The controller-state columns of a run under one law (its kind's states).
std::vector<std::string_view> controller_state_columns(std::string_view controller_type);

/// A row's cells as write_csv() writes them: the time exactly (the shortest text that reads
/// back as the same double, so two samples a rounding error apart stay two distinct,
/// increasing times), then ",VALUE" to 10 significant digits, or ",nan".
void write_csv_time(std::ostream& out, double t_s);
void write_csv_cell(std::ostream& out, double value);

/// The controller-state columns write_csv() gives these samples.
std::vector<std::string_view> controller_state_columns(std::span<const Sample> samples);

/// A run read back from a CSV log.
struct CsvLog {
  std::vector<Sample> samples;
  std::vector<long> lines;           ///< The file's line of each sample (from 1), for messages.
  std::vector<std::string> columns;  ///< The header as written.
  /// The controller-state columns found (names some kind's `states` has). A row is given
  /// the first kind all of whose states it has numbers for.
  std::vector<std::string> state_columns;
  bool has_column(std::string_view name) const;
};

/// Reads a log this project wrote, or any CSV with at least `t_s` and `theta_deg` columns
/// (others of kSampleFields are used when present, missing ones read as NaN; unknown ones
/// are ignored). '#' lines are comments. Times must increase. Throws std::runtime_error
/// naming the line and column on bad input; a message never quotes more than 30 bytes of
/// a cell, and no other content of the file.
CsvLog read_csv_log(std::istream& in);
/// The same from a file: a regular file of at most kMaxLogBytes (FileError otherwise).
CsvLog read_csv_log_file(const std::filesystem::path& path);

}  // namespace smarm
