// Sessions (docs/sessions.md), Simulation ▸ Pause at…, and what the window remembers between
// launches: a live run saved as a session and opened in another window continues as the run
// that never stopped; a run paused at a time stops exactly there; the layout, the text size
// and each file dialog's folder come back in the next window.
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QMenuBar>
#include <QSplitter>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <bit>
#include <cmath>
#include <fstream>
#include <functional>

#include "core/base/file_io.hpp"
#include "core/control/controller_registry.hpp"
#include "core/io/session_file.hpp"
#include "core/scenario/presets.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/session/last_folders.hpp"
#include "ui/widgets/labeled_slider.hpp"

using smarm::Sample;
using smarm::test::TestWindow;

namespace {

// The menu action whose text is `text` (with its & mnemonic).
QAction* action(QMainWindow& w, const QString& text) {
  for (QAction* a : w.findChildren<QAction*>()) {
    if (a->text() == text) return a;
  }
  return nullptr;
}

// The first difference of two runs' samples in (from, to], bit for bit, or "".
QString difference(const std::vector<Sample>& a, const std::vector<Sample>& b, double from,
                   double to, double tolerance = 0.0) {
  auto in = [&](const std::vector<Sample>& v) {
    std::vector<Sample> out;
    for (const Sample& s : v)
      if (s.t_s > from && s.t_s <= to) out.push_back(s);
    return out;
  };
  const auto x = in(a);
  const auto y = in(b);
  if (x.size() != y.size()) return QString("%1 samples vs %2").arg(x.size()).arg(y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i].t_s != y[i].t_s) return QString("t %1 vs %2").arg(x[i].t_s).arg(y[i].t_s);
    for (const smarm::SampleField& f : smarm::kSampleFields) {
      const double p = x[i].*f.member;
      const double q = y[i].*f.member;
      const bool same = tolerance > 0.0
                            ? std::abs(p - q) <= tolerance || (p != p && q != q)
                            : std::bit_cast<std::uint64_t>(p) == std::bit_cast<std::uint64_t>(q);
      if (!same) {
        return QString("%1 at t = %2: %3 vs %4")
            .arg(QString::fromUtf8(f.column.data(), static_cast<int>(f.column.size())))
            .arg(x[i].t_s, 0, 'g', 17)
            .arg(p, 0, 'g', 17)
            .arg(q, 0, 'g', 17);
      }
    }
  }
  return "";
}

// Does `f` with the next modal dialog of type D once it is up (polled, so it works whatever
// the dialog's own event loop does first).
template <typename D>
void when_dialog(std::function<void(D*)> f) {
  auto* timer = new QTimer;
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, [timer, f] {
    if (auto* d = qobject_cast<D*>(QApplication::activeModalWidget())) {
      timer->stop();
      timer->deleteLater();
      f(d);
    }
  });
  timer->start();
}

// Answers the next file dialog with `path`; `folder`, if given, gets where it opened.
void answer_file_dialog(const QString& path, QString* folder = nullptr) {
  when_dialog<QFileDialog>([path, folder](QFileDialog* d) {
    if (folder) *folder = d->directory().absolutePath();
    if (path.isEmpty()) {
      d->reject();
    } else {
      d->selectFile(path);
      static_cast<QDialog*>(d)->accept();
    }
  });
}

std::vector<Sample> samples_of(const smarm::RunHistory& h) {
  return {h.samples().begin(), h.samples().end()};
}

void write_text(const QString& path, const std::string& text) {
  std::ofstream(path.toStdString(), std::ios::binary) << text;
}

std::string read_text(const QString& path) {
  return smarm::read_file(path.toStdString(), 1u << 30);
}

}  // namespace

class SessionsTest : public QObject {
  Q_OBJECT

 private slots:
  void aSessionContinuesAsTheRunThatNeverStopped() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lecture.smarm-session");
    // A live run (the worker cuts it at wall-clock times) with a gain change and a new
    // reference, applied wherever the run was when they came.
    TestWindow a("paper-tracking", {.running = true});
    a.set_speed(10.0);
    QVERIFY(a.reached(1.5, 10000));
    int before = a.applied_changes();
    a.control_dock()->gain_slider("K")->set_value(4.0);
    QVERIFY(a.applied_since(before));
    QVERIFY(a.reached(3.0, 10000));
    before = a.applied_changes();
    a.control_dock()->manual_box()->setChecked(true);  // θ_d held where it is now
    QVERIFY(a.applied_since(before));
    before = a.applied_changes();
    a.control_dock()->manual_slider()->set_value(42.0);
    QVERIFY(a.applied_since(before));
    QVERIFY(a.reached(5.0, 10000));
    QString error;
    QVERIFY2(a.save_session(path, &error), qPrintable(error));
    a.set_running(false);
    QTRY_VERIFY(!a.status().running);
    // The saved time: the worker's when it was saved (the run went on a little after).
    const double t1 = smarm::load_session_file(path.toStdString()).time_s;
    QVERIFY(t1 >= 5.0);
    const auto markers = a.change_markers();
    QCOMPARE(markers.size(), std::size_t{3});
    const double t2 = std::ceil(a.status().sim_time_s) + 6.0;
    a.run_until(t2);  // the uninterrupted run, on to T2

    TestWindow b("step");  // another window, on another scenario
    QVERIFY2(b.open_session(path, &error), qPrintable(error));
    // The same screen, paused at the same time: the run so far, its markers, its settings.
    QVERIFY(!b.running());
    QCOMPARE(b.status().sim_time_s, t1);
    QCOMPARE(b.change_markers(), markers);
    QCOMPARE(b.scenario().controller["K"], 4.0);
    QCOMPARE(b.scenario().reference->offset, 42.0);
    QCOMPARE(b.scenario().reference->type, smarm::SignalType::constant);
    QCOMPARE(b.scenario(), a.scenario());
    QCOMPARE(difference(samples_of(a.history()), samples_of(b.history()), -1.0, t1), QString());
    QVERIFY(b.statusBar()->currentMessage().contains("paused at t ="));
    // Run continues from the exact state: (T1, T2] within 1e-9 (and in fact bit for bit).
    b.set_running(true);
    QVERIFY(b.reached(t1 + 0.5, 10000));
    b.run_until(t2);
    const auto x = samples_of(a.history());
    const auto y = samples_of(b.history());
    QCOMPARE(difference(x, y, t1, t2, 1e-9), QString());
    QCOMPARE(difference(x, y, t1, t2), QString());
    QVERIFY(y.back().t_s >= t2 - 1e-9);
  }

  void aSessionKeepsComparedAndPinnedRunsAndTheView() {
    QTemporaryDir dir;
    const QString path = dir.filePath("compare.smarm-session");
    TestWindow a("paper-tracking");
    a.run_until(3.0);
    a.pin_overlay();  // run 1, the adaptive law alone
    const int restarts = a.restarts();
    a.set_comparison({smarm::default_controller_settings("pid")});
    QTRY_VERIFY(a.restarts() > restarts && a.comparing());
    a.run_until(4.0);
    a.set_presentation("plots", 1.5);
    a.set_plot_window(120.0);
    a.plot_panel()->set_enlarged(1);
    a.scrub_to(2.5);
    QString error;
    QVERIFY2(a.save_session(path, &error), qPrintable(error));

    TestWindow b("step");
    QVERIFY2(b.open_session(path, &error), qPrintable(error));
    QVERIFY(b.comparing());
    QCOMPARE(b.scenario().compare, a.scenario().compare);
    QCOMPARE(
        difference(samples_of(a.compared_history(0)), samples_of(b.compared_history(0)), -1.0, 4.0),
        QString());
    QCOMPARE(b.pinned().size(), std::size_t{1});
    QCOMPARE(b.pinned().labels(), a.pinned().labels());
    QCOMPARE(b.pinned().runs()[0]->size(), a.pinned().runs()[0]->size());
    QCOMPARE(b.pinned().runs()[0]->latest().t_s, 3.0);
    QCOMPARE(b.shown_parts(), QString("plots"));
    QCOMPARE(b.text_scale(), 1.5);
    QCOMPARE(b.plot_panel()->window_s(), 120.0);
    QCOMPARE(b.plot_panel()->enlarged(), std::optional<std::size_t>(1));
    QCOMPARE(b.cursor(), std::optional<double>(2.5));
    // The next pin is numbered after the saved ones.
    b.pin_overlay();
    QVERIFY(b.pinned().labels().back().startsWith("run 2: "));
  }

  void aBadSessionIsRefusedInOneLineAndChangesNothing() {
    QTemporaryDir dir;
    const QString good = dir.filePath("good.smarm-session");
    {
      TestWindow a("paper-tracking");
      a.run_until(1.0);
      QVERIFY(a.save_session(good));
    }
    const std::string text = read_text(good);
    auto variant = [&](const QString& name, std::string t) {
      write_text(dir.filePath(name), t);
      return dir.filePath(name);
    };
    std::string v2 = text;
    v2.replace(v2.find("\"version\": 1"), 12, "\"version\": 2");
    std::string invalid = text;
    const auto at = invalid.find("\"v_max_V\": 10.0", invalid.find("\"scenario\": {"));
    invalid.replace(at, 15, "\"v_max_V\": -1.0");
    const struct {
      QString path;
      QString says;
    } cases[] = {
        {variant("v2.smarm-session", v2), "version: 2 is not the version this workbench reads"},
        {variant("cut.smarm-session", text.substr(0, text.size() / 3)), "is cut short"},
        {variant("invalid.smarm-session", invalid), "scenario.actuator"},
    };
    TestWindow b("step");
    b.run_until(2.0);
    const std::size_t samples = b.history().size();
    for (const auto& c : cases) {
      QString error;
      QVERIFY(!b.open_session(c.path, &error));
      QVERIFY2(error.startsWith(c.path + ": "), qPrintable(error));
      QVERIFY2(error.contains(c.says), qPrintable(error));
      QVERIFY2(!error.contains('\n'), qPrintable(error));
      QCOMPARE(QString::fromStdString(b.scenario().name), QString("step"));
      QCOMPARE(b.history().size(), samples);
    }
  }

  void pauseAtStopsTheRunExactlyThere() {
    TestWindow w("paper-tracking");
    w.set_speed(20.0);
    QVERIFY(w.pause_at(2.5));
    QCOMPARE(w.pause_requested(), std::optional<double>(2.5));
    w.set_running(true);
    // Waited on the pause's own message: !running() alone can be a status the worker sent
    // before it took the start (a loaded machine delivers it after set_running).
    QTRY_VERIFY_WITH_TIMEOUT(w.statusBar()->currentMessage().contains("Paused at"), 10000);
    QVERIFY(!w.running());
    w.drain_samples();
    QCOMPARE(w.history().latest().t_s, 2.5);  // the sample at that time is the last drawn
    QCOMPARE(w.status().sim_time_s, 2.5);
    QVERIFY2(w.statusBar()->currentMessage().contains("Paused at t = 2.5 s"),
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(!w.pause_requested());
    // It stays paused.
    QTest::qWait(200);
    QCOMPARE(w.status().sim_time_s, 2.5);
  }

  void pauseAtRefusesATimeNotAhead() {
    TestWindow w("paper-tracking");
    w.run_until(3.0);
    QString error;
    QVERIFY(!w.pause_at(2.0, &error));
    QVERIFY2(error.contains("is not after the run's time now, 3 s"), qPrintable(error));
    QVERIFY(!w.pause_at(std::nan(""), &error));
    QVERIFY(!w.pause_requested());
  }

  void pauseAtFromTheSimulationMenu() {
    TestWindow w("paper-tracking");
    QAction* pause = action(w, "Pause &at…");
    QVERIFY(pause);
    when_dialog<QInputDialog>([](QInputDialog* d) {
      QCOMPARE(d->objectName(), QString("pause_at"));
      d->setDoubleValue(1.234);  // rounded to the 100 Hz output grid: 1.23 s
      d->accept();
    });
    pause->trigger();
    QCOMPARE(w.pause_requested(), std::optional<double>(1.23));
    w.set_running(true);
    QTRY_VERIFY_WITH_TIMEOUT(w.statusBar()->currentMessage().contains("Paused at"), 10000);
    QVERIFY(!w.running());
    w.drain_samples();
    QCOMPARE(w.history().latest().t_s, 1.23);
  }

  void theLayoutTextSizeAndFoldersComeBackInTheNextWindow() {
    QTemporaryDir dir;
    QDir().mkpath(dir.filePath("scenarios"));
    QDir().mkpath(dir.filePath("logs"));
    QDir().mkpath(dir.filePath("sessions"));
    QSize size;
    int dock_width = 0;
    QList<int> centre;
    {
      TestWindow a("step", {.size = QSize(1300, 820)});
      QVERIFY(a.exposed());
      a.run_until(1.0);  // something to export
      a.set_presentation("both", 2.0);
      auto* dock = a.findChild<QDockWidget*>("settings");
      QVERIFY(dock);
      a.resizeDocks({dock}, {dock->width() + 60}, Qt::Horizontal);
      auto* splitter = a.findChild<QSplitter*>("centre");
      QVERIFY(splitter);
      const int total = splitter->sizes()[0] + splitter->sizes()[1];
      splitter->setSizes({total / 3, total - total / 3});
      QApplication::processEvents();
      dock_width = dock->width();
      centre = splitter->sizes();
      size = a.size();
      // Each dialog chooses a file in a folder of its own.
      answer_file_dialog(dir.filePath("scenarios/lecture.json"));
      action(a, "Save scenario &as…")->trigger();
      QVERIFY(QFileInfo::exists(dir.filePath("scenarios/lecture.json")));
      answer_file_dialog(dir.filePath("logs/run.csv"));
      action(a, "Export CSV: &whole run…")->trigger();
      QVERIFY(QFileInfo::exists(dir.filePath("logs/run.csv")));
      answer_file_dialog(dir.filePath("sessions/lecture.smarm-session"));
      action(a, "Save sessio&n…")->trigger();
      QVERIFY(QFileInfo::exists(dir.filePath("sessions/lecture.smarm-session")));
    }
    TestWindow b("step");
    QVERIFY(b.exposed());
    QCOMPARE(b.text_scale(), 2.0);
    QCOMPARE(b.size(), size);
    QTRY_COMPARE(b.findChild<QDockWidget*>("settings")->width(), dock_width);
    QCOMPARE(b.findChild<QSplitter*>("centre")->sizes(), centre);
    QVERIFY(!b.findChild<QDockWidget*>("lesson")->isVisible());
    // The dialogs open where they last chose a file.
    for (const auto& [menu, folder] :
         {std::pair{"&Open scenario…", "scenarios"}, std::pair{"Export CSV: &whole run…", "logs"},
          std::pair{"Open sess&ion…", "sessions"}}) {
      QString opened;
      answer_file_dialog("", &opened);
      action(b, menu)->trigger();
      QCOMPARE(opened, QDir(dir.filePath(folder)).absolutePath());
    }
    // The others too, each its own.
    smarm::ui::remember_folder(smarm::ui::FileKind::lesson, dir.filePath("logs/x.md"));
    QCOMPARE(smarm::ui::last_folder(smarm::ui::FileKind::lesson),
             QDir(dir.filePath("logs")).absolutePath());
    QCOMPARE(smarm::ui::last_folder(smarm::ui::FileKind::figure_export), QString());
  }

  // A status the worker sent before it took Run (queued while Run was pressed) does not
  // make the window think it is paused; the worker's own stop (Pause at…) is still taken.
  void aStatusSentBeforeRunDoesNotPauseTheWindow() {
    TestWindow w("step");
    QVERIFY(w.exposed());
    w.set_running(false);
    QTRY_VERIFY(!w.status().running && w.status().running_requests > 0);
    const smarm::ui::WorkerStatus stale = w.status();  // "paused", as sent before Run
    w.set_running(true);
    emit w.worker()->status(stale);  // arrives after the click, as a queued one would
    QVERIFY(w.running());
    QTRY_VERIFY(w.status().sim_time_s > stale.sim_time_s + 0.1);
    QVERIFY(w.running());
    QString error;
    QVERIFY2(w.pause_at(w.status().sim_time_s + 0.5, &error), qPrintable(error));
    QTRY_VERIFY(!w.running());  // the worker stopped itself: taken
  }

  // A headless picture (--screenshot, --record) is at 100 % whatever the last window chose,
  // and the text size it is given goes no further.
  void aWindowWithoutTheRememberedLayoutIgnoresAndKeepsTheTextSize() {
    {
      TestWindow a("step");
      QVERIFY(a.exposed());
      a.set_presentation("plots", 2.0);
    }
    {
      smarm::ui::MainWindow headless(smarm::load_preset("step"),
                                     {.running = false, .remembered_layout = false});
      headless.show();
      QCOMPARE(headless.text_scale(), 1.0);
      headless.set_presentation("both", 1.5);
      QCOMPARE(headless.text_scale(), 1.5);
    }
    TestWindow b("step");
    QVERIFY(b.exposed());
    QCOMPARE(b.text_scale(), 2.0);  // the interactive window's, not the headless one's
  }
};

SMARM_WINDOW_TEST_MAIN(SessionsTest)
#include "sessions_test.moc"
