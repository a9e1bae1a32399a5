#include "core/io/changes.hpp"

#include <charconv>
#include <stdexcept>

#include "core/io/csv.hpp"

namespace smarm {

std::filesystem::path changes_sidecar_path(const std::filesystem::path& csv) {
  std::filesystem::path p = csv;
  if (p.extension() == ".csv") p.replace_extension();
  p += ".changes.csv";
  return p;
}

void write_changes_csv(std::ostream& out, const std::vector<ChangeMarker>& markers) {
  out << "t_s,change\n";
  for (const ChangeMarker& m : markers) {
    write_csv_time(out, m.t_s);
    out << ",\"";
    for (const char c : m.label) {
      if (c == '"') out << '"';
      out << (c == '\n' || c == '\r' ? ' ' : c);
    }
    out << "\"\n";
  }
}

std::vector<ChangeMarker> read_changes_csv(std::istream& in, const std::string& source) {
  std::vector<ChangeMarker> out;
  std::string line;
  int n = 0;
  auto fail = [&](const std::string& why) {
    throw std::runtime_error(source + ":" + std::to_string(n) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1) {
      if (line != "t_s,change") fail("expected the header t_s,change");
      continue;
    }
    if (line.empty()) continue;
    const auto comma = line.find(',');
    if (comma == std::string::npos) fail("expected t_s,change");
    ChangeMarker m;
    const char* end = line.data() + comma;
    const auto [ptr, ec] = std::from_chars(line.data(), end, m.t_s);
    if (ec != std::errc() || ptr != end) fail("t_s is not a number");
    std::string rest = line.substr(comma + 1);
    if (rest.size() < 2 || rest.front() != '"' || rest.back() != '"') {
      fail("the change must be quoted");
    }
    for (std::size_t i = 1; i + 1 < rest.size(); ++i) {
      if (rest[i] == '"') {
        if (i + 2 < rest.size() && rest[i + 1] == '"') {
          ++i;
        } else {
          fail("a quote inside the change must be doubled");
        }
      }
      m.label += rest[i];
    }
    out.push_back(std::move(m));
  }
  if (n == 0) fail("empty file");
  return out;
}

}  // namespace smarm
