#include "core/csv.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <system_error>

namespace smarm {

struct AtomicFile::Stream {
  std::ofstream file;
};

void write_csv(std::ostream& out, std::span<const Sample> samples) {
  for (std::size_t i = 0; i < kSampleColumns.size(); ++i) {
    out << (i ? "," : "") << kSampleColumns[i];
  }
  out << '\n';
  char buf[32];
  for (const Sample& s : samples) {
    const auto v = values(s);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (std::isnan(v[i])) {
        out << (i ? ",nan" : "nan");
        continue;
      }
      std::snprintf(buf, sizeof buf, "%.10g", v[i]);
      if (i) out << ',';
      out << buf;
    }
    out << '\n';
  }
}

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)), out_(std::make_unique<Stream>()) {
  std::random_device rd;
  temp_ = target_;
  temp_ += ".tmp-" + std::to_string(rd() % 1000000);
  if (std::filesystem::is_directory(target_)) {
    throw std::runtime_error(target_.string() + ": is a directory");
  }
  out_->file.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_->file) {
    throw std::runtime_error(target_.string() + ": cannot write here (" +
                             std::error_code(errno, std::generic_category()).message() + ")");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_->file.close();
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

std::ostream& AtomicFile::stream() { return out_->file; }

void AtomicFile::commit() {
  out_->file.flush();
  const bool ok = static_cast<bool>(out_->file);
  out_->file.close();
  if (!ok || out_->file.fail()) {
    throw std::runtime_error(target_.string() + ": writing failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec)
    throw std::runtime_error(target_.string() + ": cannot replace the file (" + ec.message() + ")");
  committed_ = true;
}

}  // namespace smarm
