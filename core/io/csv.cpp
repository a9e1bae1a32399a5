#include "core/io/csv.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "core/base/file_io.hpp"
#include "core/base/text.hpp"
#include "core/control/controller_registry.hpp"

namespace smarm {

std::vector<std::string_view> controller_state_columns(std::span<const Sample> samples) {
  std::vector<std::string_view> columns;
  std::vector<bool> seen(controller_kinds().size(), false);
  for (const Sample& s : samples) {
    if (s.controller_kind < 0 || seen[static_cast<std::size_t>(s.controller_kind)]) continue;
    seen[static_cast<std::size_t>(s.controller_kind)] = true;
    for (const auto name : controller_kinds()[static_cast<std::size_t>(s.controller_kind)].states) {
      if (std::find(columns.begin(), columns.end(), name) == columns.end()) {
        columns.push_back(name);
      }
    }
  }
  return columns;
}

std::vector<std::string_view> controller_state_columns(std::string_view controller_type) {
  const ControllerKind* kind = find_controller_kind(controller_type);
  if (!kind) return {};
  return {kind->states.begin(), kind->states.end()};
}

CsvWriter::CsvWriter(std::ostream& out, std::vector<std::string_view> state_columns)
    : out_(out),
      states_(std::move(state_columns)),
      slot_(controller_kinds().size(), std::vector<int>(states_.size(), -1)) {
  for (std::size_t k = 0; k < controller_kinds().size(); ++k) {
    const auto& names = controller_kinds()[k].states;
    for (std::size_t c = 0; c < states_.size(); ++c) {
      const auto it = std::find(names.begin(), names.end(), states_[c]);
      if (it != names.end()) slot_[k][c] = static_cast<int>(it - names.begin());
    }
  }
  for (std::size_t i = 0; i < kNumSampleFields; ++i) {
    out_ << (i ? "," : "") << kSampleFields[i].column;
  }
  for (const auto name : states_) out_ << ',' << name;
  out_ << '\n';
}

void CsvWriter::write(const Sample& s) {
  const auto v = values(s);
  write_csv_time(out_, v[0]);
  for (std::size_t i = 1; i < v.size(); ++i) write_csv_cell(out_, v[i]);
  for (std::size_t c = 0; c < states_.size(); ++c) {
    const int j =
        s.controller_kind < 0 ? -1 : slot_[static_cast<std::size_t>(s.controller_kind)][c];
    write_csv_cell(out_, j < 0 ? std::numeric_limits<double>::quiet_NaN()
                               : s.controller_state[static_cast<std::size_t>(j)]);
  }
  out_ << '\n';
}

void write_csv(std::ostream& out, std::span<const Sample> samples) {
  CsvWriter writer(out, controller_state_columns(samples));
  for (const Sample& s : samples) writer.write(s);
}

void write_csv_time(std::ostream& out, double t_s) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, t_s);
  out.write(buf, ec == std::errc() ? end - buf : 0);
}

void write_csv_cell(std::ostream& out, double value) {
  if (std::isnan(value)) {
    out << ",nan";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  out << ',' << buf;
}

bool CsvLog::has_column(std::string_view name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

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

// std::getline with a bound: a file with no line breaks (a sparse file, a binary) fails at
// its first line instead of being read whole into one string.
bool read_line(std::istream& in, std::string& line, long line_no) {
  line.clear();
  std::streambuf* buf = in.rdbuf();
  while (true) {
    const auto c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) return !line.empty();
    if (c == '\n') return true;
    if (c == '\0') {
      throw std::runtime_error("line " + std::to_string(line_no) +
                               ": holds a NUL byte: not a CSV text file");
    }
    line.push_back(static_cast<char>(c));
    if (line.size() > kMaxCsvLineBytes) {
      throw std::runtime_error("line " + std::to_string(line_no) + " is longer than " +
                               std::to_string(kMaxCsvLineBytes) + " bytes: not a CSV log");
    }
  }
}

}  // namespace

CsvLog read_csv_log(std::istream& in) {
  CsvLog log;
  std::string line;
  long line_no = 0;
  std::vector<const SampleField*> field;  // per column: the field it fills, or none
  while (read_line(in, line, line_no + 1)) {
    ++line_no;
    // A spreadsheet's "CSV UTF-8" starts with a byte order mark: it is not part of a name.
    if (line_no == 1 && line.starts_with(kUtf8Bom)) line.erase(0, kUtf8Bom.size());
    if (line.empty() || line == "\r" || line.front() == '#') continue;
    log.columns = split_csv_line(line);
    break;
  }
  if (log.columns.empty()) throw std::runtime_error("no header line");
  std::vector<bool> is_state;
  for (const auto& c : log.columns) {
    field.push_back(sample_field(c));
    is_state.push_back(!field.back() && is_controller_state_name(c) &&
                       std::find(log.state_columns.begin(), log.state_columns.end(), c) ==
                           log.state_columns.end());
    if (is_state.back()) log.state_columns.push_back(c);
  }
  // Per kind whose every state has a column: the columns, in the order of its states.
  std::vector<std::pair<int, std::vector<std::size_t>>> kinds;
  for (std::size_t k = 0; k < controller_kinds().size(); ++k) {
    const auto& names = controller_kinds()[k].states;
    if (names.empty()) continue;
    std::vector<std::size_t> cols;
    for (const auto name : names) {
      for (std::size_t c = 0; c < log.columns.size(); ++c) {
        if (is_state[c] && log.columns[c] == name) cols.push_back(c);
      }
    }
    if (cols.size() == names.size()) kinds.emplace_back(static_cast<int>(k), cols);
  }
  std::vector<double> row_state(log.columns.size());
  for (const char* required : {"t_s", "theta_deg"}) {
    if (!log.has_column(required)) {
      throw std::runtime_error(std::string("line ") + std::to_string(line_no) + ": no '" +
                               required + "' column (a log needs at least t_s and theta_deg)");
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  while (read_line(in, line, line_no + 1)) {
    ++line_no;
    if (line.empty() || line == "\r" || line.front() == '#') continue;
    const auto cells = split_csv_line(line);
    if (cells.size() != log.columns.size()) {
      throw std::runtime_error("line " + std::to_string(line_no) + ": " +
                               std::to_string(cells.size()) + " values for " +
                               std::to_string(log.columns.size()) + " columns");
    }
    Sample s;
    for (const SampleField& f : kSampleFields) s.*f.member = nan;  // missing columns
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (!field[k] && !is_state[k]) continue;
      double x = 0.0;
      if (!read_value(cells[k], x)) {
        throw std::runtime_error("line " + std::to_string(line_no) + ", column " + log.columns[k] +
                                 ": '" + printable(cells[k].substr(0, 30)) + "' is not a number");
      }
      if (field[k]) {
        s.*field[k]->member = x;
      } else {
        row_state[k] = x;
      }
    }
    for (const auto& [kind, cols] : kinds) {
      if (std::all_of(cols.begin(), cols.end(),
                      [&](std::size_t c) { return !std::isnan(row_state[c]); })) {
        s.controller_kind = kind;
        for (std::size_t j = 0; j < cols.size(); ++j) s.controller_state[j] = row_state[cols[j]];
        break;
      }
    }
    if (!std::isfinite(s.t_s) || !std::isfinite(s.theta_deg)) {
      throw std::runtime_error("line " + std::to_string(line_no) +
                               ": t_s and theta_deg must be numbers");
    }
    if (!log.samples.empty() && s.t_s <= log.samples.back().t_s) {
      throw std::runtime_error("line " + std::to_string(line_no) + ": t_s does not increase");
    }
    log.samples.push_back(s);
    log.lines.push_back(line_no);
  }
  if (log.samples.empty()) throw std::runtime_error("no data rows");
  return log;
}

CsvLog read_csv_log_file(const std::filesystem::path& path) {
  const auto in = open_input(path, kMaxLogBytes);
  try {
    return read_csv_log(*in);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

}  // namespace smarm
