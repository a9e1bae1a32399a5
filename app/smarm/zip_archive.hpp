// A ZIP archive made in memory (PKWARE's APPNOTE, the subset every unzip reads: no ZIP64,
// deflated or stored entries, no timestamps beyond 1980-01-01 so that the same files make
// the same bytes). What an FMU is (FMI 2.0 §2.3).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace smarm::cli {

class ZipArchive {
 public:
  /// Adds a file `name` (a relative path with '/', UTF-8) holding `data`, deflated with zlib
  /// where that makes it smaller. Throws std::length_error beyond ZIP's 4 GiB limits.
  void add(std::string_view name, std::string_view data);
  /// The whole archive: the entries, the central directory, its end record.
  std::string bytes() const;
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::string name;
    std::uint32_t crc = 0;
    std::uint32_t size = 0;
    std::uint32_t offset = 0;  ///< Of its local header in data_.
    std::uint16_t method = 0;  ///< 0 stored, 8 deflated.
    std::uint32_t compressed = 0;
  };
  std::vector<Entry> entries_;
  std::string data_;  ///< The local headers and the entries' data.
};

}  // namespace smarm::cli
