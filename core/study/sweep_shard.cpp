#include "core/study/sweep_shard.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <tuple>

#include "core/base/file_io.hpp"
#include "core/base/text.hpp"
#include "core/sim/metrics.hpp"
#include "core/study/sweep_identity.hpp"
#include "core/study/sweep_plan.hpp"

namespace smarm {
namespace {

constexpr std::string_view kIdentityPrefix = "# sweep identity ";
// The most shards a sweep splits into (--shard N ≤ 10⁶) and the most runs it has.
constexpr std::size_t kMaxCount = 1000000;

std::string identity_line(std::uint64_t identity) {
  return std::string(kIdentityPrefix) + identity_text(identity) + ", format " +
         std::to_string(kSweepFormat);
}

std::string shard_name(const ShardHead& h) {
  return "shard " + std::to_string(h.index) + "/" + std::to_string(h.count);
}

// At most a few dozen characters of a file's text, safe to print.
std::string quoted(std::string_view text) {
  constexpr std::size_t kMax = 32;
  return "\"" + printable(text.substr(0, kMax)) + (text.size() > kMax ? "…" : "") + "\"";
}

// Drops `literal` from the front of `s`, if it is there.
bool take(std::string_view& s, std::string_view literal) {
  if (!s.starts_with(literal)) return false;
  s.remove_prefix(literal.size());
  return true;
}

// Drops a whole number from the front of `s`, written as std::to_string writes it (digits,
// no sign, no leading zero), if one is there and fits.
bool take_number(std::string_view& s, std::size_t& out) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  const auto n = static_cast<std::size_t>(ptr - s.data());
  if (ec != std::errc() || n == 0 || (n > 1 && s.front() == '0')) return false;
  s.remove_prefix(n);
  return true;
}

bool take_hex16(std::string_view& s, std::uint64_t& out) {
  if (s.size() < 16) return false;
  for (std::size_t i = 0; i < 16; ++i) {
    const char c = s[i];
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  std::from_chars(s.data(), s.data() + 16, out, 16);
  s.remove_prefix(16);
  return true;
}

// The cells of a row as the sweep writes them: a cell without quotes and commas, or one in
// quotes with "" for a quote inside. Nothing when a quote is misplaced or not closed.
std::optional<std::vector<std::string_view>> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t i = 0;
  while (true) {
    const std::size_t start = i;
    if (i < line.size() && line[i] == '"') {
      for (++i;; ++i) {
        if (i >= line.size()) return std::nullopt;
        if (line[i] != '"') continue;
        if (i + 1 < line.size() && line[i + 1] == '"') {
          ++i;
          continue;
        }
        ++i;  // past the closing quote
        break;
      }
      if (i < line.size() && line[i] != ',') return std::nullopt;
    } else {
      while (i < line.size() && line[i] != ',') {
        if (line[i] == '"') return std::nullopt;
        ++i;
      }
    }
    cells.push_back(line.substr(start, i - start));
    if (i == line.size()) return cells;
    ++i;  // the comma
  }
}

bool is_number(std::string_view cell, double& v) {
  const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  return !cell.empty() && ec == std::errc() && ptr == cell.data() + cell.size();
}

// A metric's cell: a number, "nan" (undefined for the run) or empty (the run failed).
bool is_metric_cell(std::string_view cell) {
  double v = 0.0;
  return cell.empty() || cell == "nan" || is_number(cell, v);
}

// A key's cell: a finite number.
bool is_key_cell(std::string_view cell) {
  double v = 0.0;
  return is_number(cell, v) && std::isfinite(v);
}

// The end of every sweep's header: the metrics this smarm writes, with --verify their
// spreads and the verdict, then the error.
std::string metric_columns(bool verified) {
  std::string columns;
  for (const MetricInfo& m : kMetrics)
    if (m.reproducible) columns.append(",").append(m.name);
  if (verified) {
    for (const MetricInfo& m : kMetrics)
      if (m.reproducible && m.verified) columns.append(",").append(m.name).append("_spread");
    columns.append(",robust");
  }
  return columns + ",error";
}

// The lines of a text, each without its line end (LF or CRLF), numbered from 1.
class Lines {
 public:
  explicit Lines(std::string_view text) : rest_(text) {}
  /// The next line; `ended` tells whether it had a line end. False at the end of the text.
  bool next(std::string_view& line, bool& ended) {
    if (rest_.empty()) return false;
    const auto nl = rest_.find('\n');
    ended = nl != std::string_view::npos;
    line = rest_.substr(0, nl);
    rest_ = ended ? rest_.substr(nl + 1) : std::string_view{};
    if (line.ends_with('\r')) line.remove_suffix(1);
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }
  /// Whether only blank lines are left.
  bool only_blank_left() const { return rest_.find_first_not_of("\r\n") == std::string_view::npos; }

 private:
  std::string_view rest_;
  std::size_t number_ = 0;
};

ShardHead read_place(std::string_view line, const std::string& where) {
  const auto fail = [&](const std::string& why) {
    return std::runtime_error(where + ":1: " + why);
  };
  ShardHead h;
  std::string_view s = line;
  if (!(take(s, "# smarm sweep shard ") && take_number(s, h.index) && take(s, "/") &&
        take_number(s, h.count) && take(s, ": runs [") && take_number(s, h.begin) &&
        take(s, ", ") && take_number(s, h.end) && take(s, ") of ") && take_number(s, h.total) &&
        s.empty())) {
    throw fail(
        "not a shard of a sweep (its first line should read \"# smarm sweep shard K/N: runs [A, "
        "B) of TOTAL\"; run smarm sweep --shard K/N)");
  }
  if (h.index < 1 || h.index > h.count || h.count > kMaxCount ||
      static_cast<double>(h.total) > kMaxSweepRuns) {
    throw fail(shard_name(h) + " of " + std::to_string(h.total) +
               " runs: not a place in a split (1 ≤ K ≤ N ≤ 10^6, at most 10^6 runs)");
  }
  const auto [begin, end] = shard_range(h.index, h.count, h.total);
  if (h.begin != begin || h.end != end) {
    throw fail(shard_name(h) + " of " + std::to_string(h.total) + " runs holds runs [" +
               std::to_string(begin) + ", " + std::to_string(end) + "), not [" +
               std::to_string(h.begin) + ", " + std::to_string(h.end) + ")");
  }
  return h;
}

void read_identity(std::string_view line, const std::string& where, ShardHead& h) {
  const auto fail = [&](const std::string& why) {
    return std::runtime_error(where + ":2: " + why);
  };
  std::string_view s = line;
  if (!take(s, kIdentityPrefix)) {
    throw fail(
        "no sweep identity (a shard of a smarm older than shard format 2, or not a shard): run "
        "the shard again with this smarm");
  }
  std::size_t format = 0;
  if (!(take_hex16(s, h.identity) && take(s, ", format ") && take_number(s, format) && s.empty())) {
    throw fail("expected \"# sweep identity HEX, format " + std::to_string(kSweepFormat) +
               "\" (16 hexadecimal digits), got " + quoted(line));
  }
  if (format != static_cast<std::size_t>(kSweepFormat)) {
    throw fail("shard format " + std::to_string(format) + "; this smarm reads format " +
               std::to_string(kSweepFormat) + " (run the shard again with this smarm)");
  }
}

}  // namespace

ShardHead shard_head(const Sweep& sweep, std::size_t index, std::size_t count) {
  ShardHead h;
  h.index = index;
  h.count = count;
  h.total = sweep.size();
  std::tie(h.begin, h.end) = shard_range(index, count, h.total);
  h.identity = sweep.identity();
  return h;
}

ShardFile shard_file(const Sweep& sweep, const std::vector<SweepRow>& rows, const ShardHead& head) {
  ShardFile f{head, sweep_csv_header(sweep), {}};
  for (std::size_t i = head.begin; i < head.end && i < rows.size(); ++i) {
    if (rows[i].finished) f.rows.push_back({i, sweep_csv_row(rows[i], sweep.verify().has_value())});
  }
  return f;
}

std::string shard_comment(std::size_t index, std::size_t count, std::size_t begin, std::size_t end,
                          std::size_t total) {
  return "# smarm sweep shard " + std::to_string(index) + "/" + std::to_string(count) + ": runs [" +
         std::to_string(begin) + ", " + std::to_string(end) + ") of " + std::to_string(total);
}

void write_shard_csv(std::ostream& out, const ShardFile& shard) {
  const ShardHead& h = shard.head;
  out << shard_comment(h.index, h.count, h.begin, h.end, h.total) << '\n'
      << identity_line(h.identity) << '\n'
      << "run," << shard.header << '\n';
  for (const ShardRow& r : shard.rows) out << r.run << ',' << r.text << '\n';
}

ShardFile read_shard(std::string_view text, const std::string& where) {
  Lines lines(text);
  std::string_view line;
  bool ended = false;
  const auto fail = [&](std::size_t at, const std::string& why) {
    return std::runtime_error(where + ":" + std::to_string(at) + ": " + why);
  };
  ShardFile f;
  if (!lines.next(line, ended)) throw fail(1, "empty (not a shard of a sweep)");
  f.head = read_place(line, where);
  if (!lines.next(line, ended)) throw fail(2, "no sweep identity (the shard ends after line 1)");
  read_identity(line, where, f.head);
  if (!lines.next(line, ended)) throw fail(3, "no header (the shard ends after line 2)");
  if (!ended) throw fail(3, "the header is cut short (no line end): run the shard again");
  if (line.find('\r') != std::string_view::npos) {
    throw fail(3, "a carriage return inside the header (not a header the sweep writes)");
  }
  const auto header = split_cells(line);
  const std::string metrics = metric_columns(line.ends_with(metric_columns(true)));
  const auto empty = [](std::string_view cell) { return cell.empty(); };
  if (!header || !line.starts_with("run,") || !line.ends_with(metrics) ||
      line.size() < 4 + 1 + metrics.size() || std::any_of(header->begin(), header->end(), empty)) {
    throw fail(3,
               "expected the header: run, the keys, then the metrics (and with --verify their "
               "spreads) and error as this smarm writes them; got " +
                   quoted(line));
  }
  // run, then the keys, then the metrics (their spreads, the verdict) and the error.
  const std::size_t keys =
      header->size() - 1 -
      static_cast<std::size_t>(std::count(metrics.begin(), metrics.end(), ','));
  f.header = std::string(line.substr(4));
  const ShardHead& h = f.head;
  while (lines.next(line, ended)) {
    const std::size_t at = lines.number();
    if (line.empty()) {
      if (lines.only_blank_left()) break;  // blank lines after the rows: nothing lost
      throw fail(at, "a blank line among the rows");
    }
    if (!ended) {
      throw fail(at,
                 "the last row is cut short (no line end): the shard was interrupted or "
                 "truncated; run it again");
    }
    if (line.find('\r') != std::string_view::npos) {
      throw fail(at, "a carriage return inside the row (not a row the sweep writes)");
    }
    const auto cells = split_cells(line);
    if (!cells) throw fail(at, "a quote out of place (not a row the sweep writes)");
    if (cells->size() != header->size()) {
      const std::string damaged = " (the row is damaged; run the shard again)";
      throw fail(at, std::to_string(cells->size()) + " cells where the header has " +
                         std::to_string(header->size()) + damaged);
    }
    std::size_t run = 0;
    std::string_view first = cells->front();
    if (!take_number(first, run) || !first.empty()) {
      throw fail(at, "expected the run's number first, got " + quoted(cells->front()));
    }
    if (run < h.begin || run >= h.end) {
      throw fail(at, "run " + std::to_string(run) + " is not one of " + shard_name(h) +
                         "'s runs [" + std::to_string(h.begin) + ", " + std::to_string(h.end) +
                         ")");
    }
    if (!f.rows.empty() && run <= f.rows.back().run) {
      throw fail(at, "run " + std::to_string(run) + " after run " +
                         std::to_string(f.rows.back().run) + " (rows out of order or repeated)");
    }
    for (std::size_t c = 1; c + 1 < cells->size(); ++c) {
      if (!(c <= keys ? is_key_cell((*cells)[c]) : is_metric_cell((*cells)[c]))) {
        throw fail(at, std::string((*header)[c]) + " is not " +
                           (c <= keys ? "a finite number: " : "a number: ") + quoted((*cells)[c]));
      }
    }
    f.rows.push_back({run, std::string(line.substr(cells->front().size() + 1))});
  }
  if (f.rows.size() != h.end - h.begin) {
    throw fail(lines.number() + 1, shard_name(h) + " has " + std::to_string(f.rows.size()) +
                                       " of its " + std::to_string(h.end - h.begin) +
                                       " runs (was it interrupted? run it again)");
  }
  return f;
}

void merge_sweep_shards(const std::vector<std::filesystem::path>& shards, std::ostream& out) {
  struct Part {
    std::string where;
    ShardFile file;
  };
  std::vector<Part> parts;
  for (const auto& path : shards) {
    const std::string where = path.string();
    parts.push_back({where, read_shard(read_file(path, kMaxLogBytes), where)});
  }
  if (parts.empty()) throw std::runtime_error("give the shards to merge");
  std::stable_sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) {
    return a.file.head.index < b.file.head.index;
  });
  const Part& lead = parts.front();
  const ShardHead& l = lead.file.head;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const ShardHead& p = parts[i].file.head;
    const std::string& where = parts[i].where;
    if (p.identity != l.identity || p.total != l.total) {
      throw std::runtime_error(where + ":2: from another sweep than " + lead.where +
                               " (sweep identity " + identity_text(p.identity) + ", not " +
                               identity_text(l.identity) +
                               ": the scenario, --set, grid, draws, seed or --metrics-from "
                               "differ)");
    }
    if (p.count != l.count) {
      throw std::runtime_error(where + ":1: " + shard_name(p) + " is of a split in " +
                               std::to_string(p.count) + ", " + lead.where + " of a split in " +
                               std::to_string(l.count));
    }
    if (parts[i].file.header != lead.file.header) {
      throw std::runtime_error(where + ":3: its columns differ from " + lead.where + "'s");
    }
    if (i > 0 && p.index == parts[i - 1].file.head.index) {
      throw std::runtime_error(shard_name(p) + " is given twice");
    }
    if (p.index != i + 1) {
      throw std::runtime_error("shard " + std::to_string(i + 1) + "/" + std::to_string(l.count) +
                               " is missing");
    }
  }
  if (parts.size() != l.count) {
    throw std::runtime_error("shard " + std::to_string(parts.size() + 1) + "/" +
                             std::to_string(l.count) + " is missing");
  }
  out << lead.file.header << '\n';
  for (const Part& p : parts) {
    for (const ShardRow& r : p.file.rows) out << r.text << '\n';
  }
}

}  // namespace smarm
