// Files in and out, safely (docs/model.md §8, "Files").
//
// Inputs: only regular files are read, up to a stated size, so a device (/dev/zero), a pipe
// or a huge file fails at once with a message instead of filling the memory.
//
// Outputs: whole or not at all. The data go to a temporary file created exclusively (a
// random name beside the target, never through a link), checked on close and renamed over
// the target, which keeps its permission bits. A failure at any point leaves the old file
// and no temporary; so does a signal, through remove_temporaries_now().
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace smarm {

/// A file could not be read or written; the message names the path and the reason.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Size limits for what the programs read, bytes.
inline constexpr std::size_t kMaxScenarioBytes = 16u << 20;  ///< A scenario (tables inline).
inline constexpr std::size_t kMaxTableBytes = 64u << 20;     ///< A table signal's CSV.
inline constexpr std::size_t kMaxLogBytes = 4ull << 30;      ///< A CSV log to replay.

/// Reads a whole regular file of at most `max_bytes`. Throws FileError ("PATH: is not a
/// regular file", "PATH: is larger than 16 MiB", "PATH: cannot open (reason)").
std::string read_file(const std::filesystem::path& path, std::size_t max_bytes);

/// Opens a regular file of at most `max_bytes` for reading as a stream (for large logs read
/// line by line). Same errors as read_file().
std::unique_ptr<std::istream> open_input(const std::filesystem::path& path, std::size_t max_bytes);

/// Where the scenario of a CSV log is saved: `OUT.csv` → `OUT.scenario.json`.
std::filesystem::path scenario_sidecar_path(const std::filesystem::path& csv_path);

/// An output file written whole or not at all. "-" is standard output. A device or a pipe
/// is written directly (it cannot be replaced). A link is followed: the data replace the
/// file it points to, the link stays.
class AtomicFile {
 public:
  /// Creates the temporary file; throws FileError naming the path when it cannot (no such
  /// folder, a folder in the way, no permission, an empty name).
  explicit AtomicFile(const std::filesystem::path& target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream();
  void write(std::string_view bytes) { stream().write(bytes.data(), std::ssize(bytes)); }
  /// Flushes, syncs, closes and renames onto the target; throws FileError on any failure
  /// (disk full, I/O error), leaving the old file and no temporary.
  void commit();
  /// Drops what was written: the temporary goes, the target stays as it was.
  void discard();

  const std::filesystem::path& target() const { return target_; }
  /// Where the data go until commit() (the target itself for a device or pipe).
  const std::filesystem::path& temp_path() const { return temp_; }
  bool is_standard_output() const { return standard_output_; }

 private:
  class Buffer;
  std::filesystem::path target_;
  std::filesystem::path final_;  ///< The target with links resolved: what rename() replaces.
  std::filesystem::path temp_;
  int fd_ = -1;
  int registry_slot_ = -1;
  bool direct_ = false;
  bool standard_output_ = false;
  bool done_ = false;
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
};

/// Removes every temporary file an AtomicFile has open, using only async-signal-safe calls:
/// for a signal handler that is about to end the process.
void remove_temporaries_now() noexcept;

/// Makes Ctrl-C, kill, a closed terminal or pipe (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE)
/// remove every temporary an AtomicFile has open before the process dies of the signal as it
/// would have: the old file stays and nothing half-written is left beside it. A signal the
/// process was started ignoring (nohup, a script's background job) stays ignored. Both
/// programs call it first thing.
void remove_temporaries_on_signals();

/// Checks that standard output took everything written to it (std::cout and stdio):
/// throws FileError("standard output: …") when a write failed (a full disk, a closed pipe).
void check_standard_output();

}  // namespace smarm
