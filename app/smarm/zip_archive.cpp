#include "app/smarm/zip_archive.hpp"

#include <limits>
#include <stdexcept>

#include <zlib.h>

namespace smarm::cli {
namespace {

constexpr std::uint16_t kVersion = 20;                       // 2.0: deflate
constexpr std::uint16_t kUtf8Names = 0x0800;                 // general purpose flag bit 11
constexpr std::uint16_t kDosDate = (0 << 9) | (1 << 5) | 1;  // 1980-01-01

void put16(std::string& s, std::uint16_t v) {
  s += static_cast<char>(v & 0xff);
  s += static_cast<char>(v >> 8);
}

void put32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
}

std::uint32_t checked32(std::size_t n, const char* what) {
  if (n > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error(std::string("zip: ") + what + " beyond 4 GiB");
  }
  return static_cast<std::uint32_t>(n);
}

// Raw deflate (no zlib header), as ZIP's method 8 stores it.
std::string deflated(std::string_view data) {
  z_stream z{};
  if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, -15, 9, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::runtime_error("zip: zlib's deflate cannot start");
  }
  std::string out(deflateBound(&z, static_cast<uLong>(data.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("zip: zlib's deflate failed");
  return out;
}

}  // namespace

void ZipArchive::add(std::string_view name, std::string_view data) {
  Entry e;
  e.name = std::string(name);
  e.size = checked32(data.size(), "a file");
  e.crc = static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0),
                                           reinterpret_cast<const Bytef*>(data.data()),
                                           static_cast<uInt>(data.size())));
  std::string packed = deflated(data);
  e.method = packed.size() < data.size() ? 8 : 0;
  if (e.method == 0) packed = std::string(data);
  e.compressed = checked32(packed.size(), "a file");
  e.offset = checked32(data_.size(), "the archive");
  put32(data_, 0x04034b50);
  put16(data_, kVersion);
  put16(data_, kUtf8Names);
  put16(data_, e.method);
  put16(data_, 0);  // time 00:00
  put16(data_, kDosDate);
  put32(data_, e.crc);
  put32(data_, e.compressed);
  put32(data_, e.size);
  put16(data_, static_cast<std::uint16_t>(e.name.size()));
  put16(data_, 0);  // no extra field
  data_ += e.name;
  data_ += packed;
  checked32(data_.size(), "the archive");
  entries_.push_back(std::move(e));
}

std::string ZipArchive::bytes() const {
  std::string out = data_;
  const std::uint32_t directory = checked32(out.size(), "the archive");
  for (const Entry& e : entries_) {
    put32(out, 0x02014b50);
    put16(out, (3 << 8) | kVersion);  // made by Unix, so the mode below counts
    put16(out, kVersion);
    put16(out, kUtf8Names);
    put16(out, e.method);
    put16(out, 0);
    put16(out, kDosDate);
    put32(out, e.crc);
    put32(out, e.compressed);
    put32(out, e.size);
    put16(out, static_cast<std::uint16_t>(e.name.size()));
    put16(out, 0);               // extra
    put16(out, 0);               // comment
    put16(out, 0);               // disk
    put16(out, 0);               // internal attributes
    put32(out, 0100644u << 16);  // -rw-r--r--
    put32(out, e.offset);
    out += e.name;
  }
  const std::uint32_t directory_size = checked32(out.size() - directory, "the directory");
  put32(out, 0x06054b50);
  put16(out, 0);
  put16(out, 0);
  put16(out, static_cast<std::uint16_t>(entries_.size()));
  put16(out, static_cast<std::uint16_t>(entries_.size()));
  put32(out, directory_size);
  put32(out, directory);
  put16(out, 0);
  return out;
}

}  // namespace smarm::cli
