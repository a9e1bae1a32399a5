// A rig in the loop, from the window (issue 29, item 2; docs/rig.md): the built `smarm rig-sim
// --pty` is the rig, its plant's ambient 10 °C warmer than the window's model. Connected
// through Rig ▸ Connect…'s dialog, the plots show the measured run and the model twin, which
// at rest differ by exactly that offset; a rig that stops streaming gets S within 200 ms
// (the simulator's --events log says when S came after its last D line) and a banner says
// why; closing the window, Pause and Rig ▸ Disconnect send S too; a missing device and a
// port that never says HELLO are refused with a line saying which.
#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QMenuBar>
#include <QProcess>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest/QtTest>
#include <cmath>

#include "tests/ui/window_fixture.hpp"
#include "ui/panels/rig_connect_dialog.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/window/rig_control.hpp"

using smarm::test::TestWindow;
using smarm::ui::RigConnectDialog;

namespace {

constexpr double kAmbientOffset_C = 10.0;

// `smarm rig-sim --pty` with the rig's plant kAmbientOffset_C warmer than the scenario's,
// its events logged to a file; the device path read from its first line.
struct RigSim {
  QTemporaryDir dir;
  QProcess process;
  QString device;
  QString events_path;

  RigSim(const smarm::Scenario& s, const QStringList& extra = {}) {
    events_path = dir.filePath("events.log");
    QStringList args{
        "rig-sim",  "--pty",
        "--preset", QString::fromStdString(s.name),
        "--offset", QString("plant.T_amb_C=%1").arg(s.plant.T_amb_C + kAmbientOffset_C),
        "--events", events_path};
    args << extra;
    process.setProcessChannelMode(QProcess::SeparateChannels);
    process.start(SMARM_CLI, args);
    if (!process.waitForStarted(5000)) return;
    QElapsedTimer clock;
    clock.start();
    while (!process.canReadLine() && clock.elapsed() < 5000) process.waitForReadyRead(100);
    device = QString::fromUtf8(process.readLine()).trimmed();
  }
  ~RigSim() {
    process.terminate();
    if (!process.waitForFinished(3000)) process.kill();
    process.waitForFinished(1000);
  }
  /// The events logged, each "rig_time wall_time what".
  QStringList events() const {
    QFile f(events_path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
  }
  /// The S lines after the connect: how long after its last D line each came, s.
  std::vector<double> stop_latencies_s() const {
    std::vector<double> out;
    for (const QString& line : events()) {
      const QStringList parts = line.split(' ');
      if (parts.size() < 4 || parts[2] != "S" || !parts[3].startsWith("last_D=")) continue;
      const QString last = parts[3].mid(7);
      if (last == "none") continue;
      out.push_back(parts[0].toDouble() - last.toDouble());
    }
    return out;
  }
};

QAction* rig_entry(QMenuBar* bar, const QString& text) {
  for (QAction* menu : bar->actions()) {
    if (menu->text() != "&Rig" || !menu->menu()) continue;
    for (QAction* a : menu->menu()->actions()) {
      if (a->text() == text) return a;
    }
  }
  return nullptr;
}

// Rig ▸ Connect…, the device typed into the dialog and Connect pressed; the dialog's error
// line when it stays open (empty: connected).
QString connect_through_dialog(TestWindow& w, const QString& device) {
  QString error = "the dialog did not open";
  QTimer::singleShot(0, [&] {
    for (QWidget* top : QApplication::topLevelWidgets()) {
      auto* d = qobject_cast<RigConnectDialog*>(top);
      if (!d) continue;
      d->set_device(device);
      error = d->try_connect();
      if (!error.isEmpty()) d->reject();
      return;
    }
  });
  QAction* connect = rig_entry(w.menuBar(), "&Connect…");
  if (!connect) return "no Rig ▸ Connect…";
  connect->trigger();
  return error;
}

// The paper's start-up heats the wire past the Controls tab's safe 150 °C, where a run on a
// rig stops: these tests allow it.
[[nodiscard]] bool allow_the_start_up(TestWindow& w) {
  auto* safe_T = w.findChild<QDoubleSpinBox*>("safe_temperature");
  if (!safe_T) return false;
  safe_T->setValue(400.0);
  return true;
}

// Waits until the rig's run shown has n samples; false, with what it has and why the rig
// stopped in `why`, when it does not within the time.
bool has_samples(TestWindow& w, std::size_t n, QString* why = nullptr, int timeout_ms = 8000) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < timeout_ms) {
    QTest::qWait(20);
    w.drain_samples();
    if (w.history().size() >= n) return true;
  }
  if (why) *why = QString("%1 samples; %2").arg(w.history().size()).arg(w.rig()->alert());
  return false;
}

}  // namespace

class RigWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void theLivePathShowsMeasuredAndModelCurves() {
    TestWindow w("paper-tracking");
    QVERIFY(allow_the_start_up(w));
    RigSim sim(w.scenario());
    QVERIFY2(sim.device.startsWith("/dev/"), qPrintable("rig-sim said: " + sim.device));
    QCOMPARE(connect_through_dialog(w, sim.device), QString());
    QVERIFY(w.rig()->running());
    QString why;
    QVERIFY2(has_samples(w, 150, &why), qPrintable(why));  // 1.5 s at 100 Hz
    QVERIFY(w.showing_rig());
    // Measured (the run shown), the model and measured − model, one of each per time.
    QCOMPARE(w.plot_panel()->compared_count(), std::size_t(2));
    const auto model = w.rig_model();
    const auto difference = w.rig_difference();
    QVERIFY(model && difference);
    w.drain_samples();
    const auto& measured = w.history().samples();
    QVERIFY(model->size() >= measured.size() - 1 && model->size() <= measured.size());
    QCOMPARE(model->samples()[10].t_s, measured[10].t_s);
    // At rest, before the wire heats: the rig's wire is at its ambient, the model's at the
    // scenario's, kAmbientOffset_C apart (D lines carry T to 0.001 °C).
    QVERIFY(std::abs(measured[0].temperature_C - w.scenario().plant.T_amb_C - kAmbientOffset_C) <
            0.01);
    QVERIFY(std::abs(model->samples()[0].temperature_C - w.scenario().plant.T_amb_C) < 0.01);
    QVERIFY(std::abs(difference->samples()[0].temperature_C - kAmbientOffset_C) < 0.01);
    // Both angles are curves of numbers; the model runs on the voltage the rig reports.
    for (std::size_t i = 0; i < 100; ++i) {
      QVERIFY(std::isfinite(measured[i].theta_deg));
      QVERIFY(std::isfinite(model->samples()[i].theta_deg));
    }
    QCOMPARE(model->samples()[50].voltage_V, measured[49].voltage_V);
    // The 3D view: the measured arm, the model as the translucent one.
    w.drain_samples();
    QCOMPARE(w.arm_view()->state().own_name, QString("measured"));
    QCOMPARE(w.arm_view()->state().compared.size(), std::size_t(1));
    QCOMPARE(w.arm_view()->state().compared[0].name, QString("model"));
    // The status line: the rig's firmware and limit from HELLO, the rate, the garbled count.
    QTest::qWait(1200);
    w.drain_samples();
    const QString status = w.rig()->status_label()->text();
    QVERIFY2(status.contains("firmware sim-1") && status.contains("0 garbled") &&
                 status.contains("100 Hz"),
             qPrintable(status));
  }

  void aRigThatStopsStreamingGetsStopWithin200ms() {
    TestWindow w("paper-tracking");
    QVERIFY(allow_the_start_up(w));
    RigSim sim(w.scenario(), {"--stall-at", "1.5"});
    QVERIFY(sim.device.startsWith("/dev/"));
    QCOMPARE(connect_through_dialog(w, sim.device), QString());
    QTRY_VERIFY_WITH_TIMEOUT(!w.rig()->running(), 8000);
    QTest::qWait(100);  // the simulator's log line
    const std::vector<double> latencies = sim.stop_latencies_s();
    QCOMPARE(latencies.size(), std::size_t(1));
    QVERIFY2(latencies[0] > 0.0 && latencies[0] <= 0.200,
             qPrintable(QString("S came %1 ms after the last D line; the simulator's events: %2")
                            .arg(1000.0 * latencies[0], 0, 'f', 0)
                            .arg(sim.events().join(" | "))));
    // Said on screen: a red banner over the 3D view and the status line.
    QTRY_VERIFY(w.rig()->alert().contains("stale"));
    w.drain_samples();
    QVERIFY(w.arm_view()->warnings().contains(w.rig()->alert()));
    QVERIFY(w.statusBar()->currentMessage().contains("no data from the rig"));
    QVERIFY(!w.run_action()->isChecked());
    // Its run stays on the plots; Run starts a new one on the rig (which has stalled again).
    QVERIFY(w.showing_rig());
  }

  void aRigThatHangsUpIsReported() {
    TestWindow w("paper-tracking");
    QVERIFY(allow_the_start_up(w));
    RigSim sim(w.scenario());
    QCOMPARE(connect_through_dialog(w, sim.device), QString());
    QString why;
    QVERIFY2(has_samples(w, 30, &why), qPrintable(why));
    sim.process.kill();  // unplugged: the pty's other end is gone
    QTRY_VERIFY_WITH_TIMEOUT(!w.rig()->alert().isEmpty(), 3000);
    // The core tells a hang-up (a port's error) or the silence after it (a pty's other end
    // gone reads as no data): either way the banner says S did not reach the rig.
    const QString alert = w.rig()->alert();
    QVERIFY2((alert.contains("disconnected") || alert.contains("stale")) &&
                 alert.contains("S could not be sent"),
             qPrintable(alert));
    QVERIFY(!w.rig()->running());
    QVERIFY(!w.run_action()->isChecked());
    w.drain_samples();
    QVERIFY(w.arm_view()->warnings().contains(w.rig()->alert()));
  }

  void closingTheWindowSendsStop() {
    auto w = std::make_unique<TestWindow>("paper-tracking");
    QVERIFY(allow_the_start_up(*w));
    RigSim sim(w->scenario());
    QVERIFY(sim.device.startsWith("/dev/"));
    QCOMPARE(connect_through_dialog(*w, sim.device), QString());
    QString why;
    QVERIFY2(has_samples(*w, 50, &why), qPrintable(why));
    QVERIFY(sim.stop_latencies_s().empty());
    QVERIFY(w->close());
    QVERIFY(!w->rig()->running());
    QTRY_COMPARE_WITH_TIMEOUT(sim.stop_latencies_s().size(), std::size_t(1), 1000);
  }

  void pauseSendsStopAndRunDrivesTheRigAgain() {
    TestWindow w("paper-tracking");
    QVERIFY(allow_the_start_up(w));
    RigSim sim(w.scenario());
    QCOMPARE(connect_through_dialog(w, sim.device), QString());
    QString why;
    QVERIFY2(has_samples(w, 30, &why), qPrintable(why));
    w.set_running(false);  // Pause
    QVERIFY(!w.rig()->running());
    QTRY_COMPARE_WITH_TIMEOUT(sim.stop_latencies_s().size(), std::size_t(1), 1000);
    QVERIFY(w.rig()->alert().isEmpty());  // asked for: no banner
    QVERIFY(w.rig()->status_label()->text().contains("held at 0 V"));
    w.set_running(true);
    QVERIFY(w.rig()->running());
    QVERIFY(w.run_action()->isChecked());
    QVERIFY2(has_samples(w, 30, &why), qPrintable(why));
    QAction* disconnect = rig_entry(w.menuBar(), "&Disconnect");
    QVERIFY(disconnect && disconnect->isEnabled());
    disconnect->trigger();
    QVERIFY(!w.rig()->connected());
    QTRY_COMPARE_WITH_TIMEOUT(sim.stop_latencies_s().size(), std::size_t(2), 1000);
    // Run now goes back to the simulation.
    w.set_running(true);
    QVERIFY(!w.showing_rig());
    QVERIFY(w.running());
  }

  void theSafeTemperatureOfTheControlsStopsTheRig() {
    TestWindow w("paper-tracking");  // safe T 150 °C, which the start-up passes in about 1 s
    RigSim sim(w.scenario());
    QCOMPARE(connect_through_dialog(w, sim.device), QString());
    QTRY_VERIFY_WITH_TIMEOUT(!w.rig()->alert().isEmpty(), 8000);
    QVERIFY(!w.rig()->running());
    QVERIFY2(w.rig()->alert().contains("safety") && w.rig()->alert().contains("150 °C"),
             qPrintable(w.rig()->alert()));
    QTRY_COMPARE_WITH_TIMEOUT(sim.stop_latencies_s().size(), std::size_t(1), 1000);
    w.drain_samples();
    // The last sample measured is over the limit, and the model beside it is not far off.
    QVERIFY(w.history().latest().temperature_C > 150.0);
  }

  void aMissingDeviceOrASilentPortIsRefused() {
    TestWindow w("paper-tracking");
    const QString missing = connect_through_dialog(w, "/dev/no-such-rig");
    QVERIFY2(missing.contains("/dev/no-such-rig") && missing.contains("No such file") &&
                 missing.contains("is the rig plugged in?"),
             qPrintable(missing));
    // A file that is no device is not opened at all.
    QTemporaryDir dir;
    const QString file = dir.filePath("not-a-port");
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.close();
    const QString not_a_port = connect_through_dialog(w, file);
    QVERIFY2(not_a_port.contains("not a serial device"), qPrintable(not_a_port));
    // A pseudo-terminal nobody answers on: no HELLO within 2 s.
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    QVERIFY(master >= 0);
    QVERIFY(::grantpt(master) == 0 && ::unlockpt(master) == 0);
    const QString slave = QString::fromLocal8Bit(::ptsname(master));
    QElapsedTimer clock;
    clock.start();
    const QString silent = connect_through_dialog(w, slave);
    ::close(master);
    QVERIFY2(silent.contains("no HELLO within 2 s"), qPrintable(silent));
    QVERIFY(clock.elapsed() >= 1900 && clock.elapsed() < 4500);
    QVERIFY(!w.rig()->connected());
    QVERIFY(!w.showing_rig());
  }
};

SMARM_WINDOW_TEST_MAIN(RigWindowTest)
#include "rig_window_test.moc"
