// Simulation ▸ Pause at…: asks the simulated time at which the run is to pause.
#pragma once

#include <optional>

class QWidget;

namespace smarm::ui {

/// Asks for a time in seconds (the dialog is named "pause_at"), suggesting a whole second
/// ten seconds after `now_s`; nothing when cancelled. The window checks that it is after the
/// run's time.
std::optional<double> ask_pause_time(QWidget* parent, double now_s);

}  // namespace smarm::ui
