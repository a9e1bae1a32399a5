#include "core/csv.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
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

bool CsvLog::has_column(std::string_view name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char c : line) {
    if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  cells.push_back(cell);
  for (auto& c : cells) {
    while (!c.empty() && (c.front() == ' ' || c.front() == '"')) c.erase(c.begin());
    while (!c.empty() && (c.back() == ' ' || c.back() == '"')) c.pop_back();
  }
  return cells;
}

bool read_value(const std::string& cell, double& out) {
  if (cell.empty() || cell == "nan" || cell == "NaN") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const char* begin = cell.data() + (cell.front() == '+' ? 1 : 0);
  const auto [ptr, ec] = std::from_chars(begin, cell.data() + cell.size(), out);
  return ec == std::errc() && ptr == cell.data() + cell.size();
}

}  // namespace

CsvLog read_csv_log(std::istream& in) {
  CsvLog log;
  std::string line;
  int line_no = 0;
  std::vector<int> field;  // index into values(Sample) per column, or -1
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r" || line.front() == '#') continue;
    log.columns = split_csv_line(line);
    break;
  }
  if (log.columns.empty()) throw std::runtime_error("no header line");
  for (const auto& c : log.columns) {
    int index = -1;
    for (std::size_t k = 0; k < kSampleColumns.size(); ++k) {
      if (kSampleColumns[k] == c) index = static_cast<int>(k);
    }
    field.push_back(index);
  }
  for (const char* required : {"t_s", "theta_deg"}) {
    if (!log.has_column(required)) {
      throw std::runtime_error(std::string("line ") + std::to_string(line_no) + ": no '" +
                               required + "' column (a log needs at least t_s and theta_deg)");
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r" || line.front() == '#') continue;
    const auto cells = split_csv_line(line);
    if (cells.size() != log.columns.size()) {
      throw std::runtime_error("line " + std::to_string(line_no) + ": " +
                               std::to_string(cells.size()) + " values for " +
                               std::to_string(log.columns.size()) + " columns");
    }
    std::array<double, kSampleColumns.size()> v;
    v.fill(nan);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (field[k] < 0) continue;
      double x = 0.0;
      if (!read_value(cells[k], x)) {
        throw std::runtime_error("line " + std::to_string(line_no) + ", column " + log.columns[k] +
                                 ": '" + cells[k].substr(0, 30) + "' is not a number");
      }
      v[static_cast<std::size_t>(field[k])] = x;
    }
    Sample s;
    double* out[] = {&s.t_s,           &s.theta_deg,  &s.theta_ref_deg, &s.voltage_V,
                     &s.temperature_C, &s.martensite, &s.stress_MPa,    &s.omega_deg_s,
                     &s.beta_hat,      &s.error_deg,  &s.energy_J,      &s.saturated_time_s,
                     &s.command_V};
    for (std::size_t k = 0; k < v.size(); ++k) *out[k] = v[k];
    if (!std::isfinite(s.t_s) || !std::isfinite(s.theta_deg)) {
      throw std::runtime_error("line " + std::to_string(line_no) +
                               ": t_s and theta_deg must be numbers");
    }
    if (!log.samples.empty() && s.t_s <= log.samples.back().t_s) {
      throw std::runtime_error("line " + std::to_string(line_no) + ": t_s does not increase");
    }
    log.samples.push_back(s);
  }
  if (log.samples.empty()) throw std::runtime_error("no data rows");
  return log;
}

CsvLog read_csv_log_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the file for reading");
  try {
    return read_csv_log(in);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)), out_(std::make_unique<Stream>()) {
  std::error_code ec;
  if (std::filesystem::is_directory(target_, ec)) {
    throw std::runtime_error(target_.string() + ": is a directory");
  }
  // A link is followed: the data go beside the file it points to, not over the link. A
  // device or a pipe (/dev/stdout) cannot be renamed over: the data go straight in.
  std::filesystem::path real = target_;
  for (int hops = 0; hops < 8 && std::filesystem::is_symlink(real, ec); ++hops) {
    std::filesystem::path dest = std::filesystem::read_symlink(real, ec);
    if (ec) break;
    real = dest.is_relative() ? real.parent_path() / dest : dest;
  }
  const auto st = std::filesystem::status(target_, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    direct_ = true;
    temp_ = target_;
  } else {
    std::random_device rd;
    temp_ = real;
    temp_ += ".tmp-" + std::to_string(rd() % 1000000);
    rename_to_ = real;
  }
  out_->file.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_->file) {
    throw std::runtime_error(target_.string() + ": cannot write here (" +
                             std::error_code(errno, std::generic_category()).message() + ")");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !direct_) {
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
  if (direct_) {
    committed_ = true;
    return;
  }
  std::error_code ec;
  std::filesystem::rename(temp_, rename_to_, ec);
  if (ec) {
    throw std::runtime_error(target_.string() + ": cannot replace the file (" + ec.message() + ")");
  }
  committed_ = true;
}

}  // namespace smarm
