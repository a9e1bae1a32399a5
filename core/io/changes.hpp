// The live changes of a run (docs/model.md §8): when a setting changed and what changed,
// "K 10 → 5". The workbench marks them on its plots and figures and writes them beside an
// exported log as LOG.changes.csv (two columns, t_s and change), which a replay reads back.
#pragma once

#include <filesystem>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace smarm {

struct ChangeMarker {
  double t_s = 0.0;
  std::string label;  ///< UTF-8, one line.
  bool operator==(const ChangeMarker&) const = default;
};

/// LOG.csv → LOG.changes.csv (and any other name → NAME.changes.csv).
std::filesystem::path changes_sidecar_path(const std::filesystem::path& csv);

/// `t_s,change` then a row per marker: the time exactly, the label quoted ("" doubled).
void write_changes_csv(std::ostream& out, const std::vector<ChangeMarker>& markers);
/// Reads what write_changes_csv() writes; throws std::runtime_error naming the line.
std::vector<ChangeMarker> read_changes_csv(std::istream& in, const std::string& source);

}  // namespace smarm
