// CSV logs of runs: the columns of kSampleColumns with a header row, one sample a row.
#pragma once

#include <filesystem>
#include <ostream>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/sample.hpp"

namespace smarm {

/// Writes the header and the samples.
void write_csv(std::ostream& out, std::span<const Sample> samples);

/// A run read back from a CSV log.
struct CsvLog {
  std::vector<Sample> samples;
  std::vector<std::string> columns;  ///< The header as written.
  bool has_column(std::string_view name) const;
};

/// Reads a log this project wrote, or any CSV with at least `t_s` and `theta_deg` columns
/// (others of kSampleColumns are used when present, missing ones read as NaN; unknown ones
/// are ignored). '#' lines are comments. Times must increase. Throws std::runtime_error
/// naming the line and column on bad input.
CsvLog read_csv_log(std::istream& in);
CsvLog read_csv_log_file(const std::filesystem::path& path);

/// An output file written whole or not at all: the data go to a temporary file beside the
/// target, renamed over it on commit(); destroyed uncommitted, it removes the temporary.
class AtomicFile {
 public:
  /// Opens the temporary file; throws std::runtime_error naming the path if it cannot.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream();
  /// Flushes, closes and renames onto the target; throws std::runtime_error on failure.
  void commit();
  const std::filesystem::path& target() const { return target_; }
  /// Where the data go until commit() (the target itself for a device or pipe).
  const std::filesystem::path& temp_path() const { return temp_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::filesystem::path rename_to_;
  bool direct_ = false;
  struct Stream;
  std::unique_ptr<Stream> out_;
  bool committed_ = false;
};

}  // namespace smarm
