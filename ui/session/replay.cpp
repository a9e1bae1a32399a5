#include "ui/session/replay.hpp"

#include <QFileInfo>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/base/file_io.hpp"
#include "core/io/csv.hpp"

namespace smarm::ui {

ReplayLog load_replay(const QString& csv_path) {
  ReplayLog log;
  log.path = csv_path;
  log.samples = read_csv_log_file(csv_path.toStdString()).samples;
  const std::filesystem::path sidecar = scenario_sidecar_path(csv_path.toStdString());
  std::error_code ec;
  if (std::filesystem::exists(sidecar, ec)) {
    log.scenario = load_scenario_file(sidecar);
  } else {
    log.scenario.name = QFileInfo(csv_path).completeBaseName().toStdString();
  }
  const std::filesystem::path changes = changes_sidecar_path(csv_path.toStdString());
  if (std::filesystem::exists(changes, ec)) {
    std::ifstream in(changes);
    if (!in) throw std::runtime_error(changes.string() + ": cannot be read");
    log.markers = read_changes_csv(in, changes.string());
  }
  return log;
}

void ReplayClock::set_playing(bool playing) {
  playing_ = playing;
  clock_.restart();
}

double ReplayClock::advance(double cursor, double end, double speed) {
  const double dt = clock_.isValid() ? clock_.restart() / 1000.0 : 0.0;
  if (!playing_) return cursor;
  const double next = std::min(end, cursor + dt * speed);
  if (next >= end) playing_ = false;
  return next;
}

}  // namespace smarm::ui
