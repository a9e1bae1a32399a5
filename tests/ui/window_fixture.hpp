// The set-ups the window's suites share (tests/ui/*_test.cpp, each function its own ctest
// under its own X server): a window on a preset or a scenario, paused at t = 0 unless asked
// to run, at a size, shown; waits on what the simulation thread reports; and the main() of a
// window suite, whose settings are its own.
//
//   smarm::test::TestWindow w("paper-tracking");                    // paused, shown
//   smarm::test::TestWindow w(scenario, {.running = true});
//   smarm::test::TestWindow w("step", {.size = QSize(1280, 720)});
//   QVERIFY(w.exposed());  // before grabbing pixels or typing into it
//   w.run_until(20.0);     // MainWindow's own: as fast as it can, then paused
//   const int before = w.applied_changes();
//   …
//   QVERIFY(w.applied_since(before));
#pragma once

#include <QSize>
#include <QTemporaryDir>
#include <QtTest/QtTest>
#include <optional>
#include <string_view>

#include "core/scenario/scenario.hpp"
#include "ui/window/main_window.hpp"

namespace smarm::test {

/// How a TestWindow opens.
struct Opening {
  bool running = false;         ///< Running from the start (else paused at t = 0).
  std::optional<QSize> size{};  ///< Resized to this before it is shown (else its own size).
  bool shown = true;            ///< Shown (a window only asked to open or save may stay hidden).
};

/// The workbench's window as a test opens it: MainWindow on the scenario (or the preset),
/// resized, then shown. Everything MainWindow has is there (`w.run_until(t)`, `w.history()`);
/// the waits below return false when the time runs out, for QVERIFY to report.
class TestWindow : public ui::MainWindow {
 public:
  explicit TestWindow(const Scenario& scenario, Opening opening = {});
  explicit TestWindow(std::string_view preset, Opening opening = {});

  /// Waits (up to 5 s) until the window is on screen: grabbing its pixels, typing into it or
  /// measuring its layout needs it.
  [[nodiscard]] bool exposed();
  /// Waits until the simulation has applied a change after the `before`th
  /// (`before = applied_changes()` taken before the change was made).
  [[nodiscard]] bool applied_since(int before, int timeout_ms = 5000);
  /// Waits until the live run has a sample at t_s or later.
  [[nodiscard]] bool reached(double t_s, int timeout_ms = 5000);
};

/// The settings (QSettings: the presentation, Run past the end, recent files, the recording
/// dialog's) in an empty folder of the process's own, removed at the end: a test run beside
/// another (ctest -j) or beside the user's workbench changes neither's settings.
class OwnSettings {
 public:
  OwnSettings();
  OwnSettings(const OwnSettings&) = delete;
  OwnSettings& operator=(const OwnSettings&) = delete;

 private:
  QTemporaryDir dir_;
};

}  // namespace smarm::test

/// QTEST_MAIN of a window suite, with its own settings (OwnSettings): every test function
/// runs in a process of its own (tests/CMakeLists.txt), so each starts from the defaults.
#define SMARM_WINDOW_TEST_MAIN(TestObject)       \
  int main(int argc, char* argv[]) {             \
    const smarm::test::OwnSettings own_settings; \
    QTEST_MAIN_IMPL(TestObject)                  \
  }
