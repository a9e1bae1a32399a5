// smarm-workbench: the desktop application. Everything but main() lives in ui/.
#include <QApplication>
#include <QBuffer>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QImage>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <memory>

#include "core/file_io.hpp"
#include "core/presets.hpp"
#include "core/scenario.hpp"
#include "smarm_version.hpp"
#include "ui/main_window.hpp"

namespace {

// The command line, shared by the text-only path (--help, --version) and the window.
struct Options {
  QCommandLineOption preset{
      {"p", "preset"}, "Open a built-in preset (default paper-tracking)", "NAME", "paper-tracking"};
  QCommandLineOption screenshot{"screenshot", "Run to --at, save the window as a PNG and exit",
                                "OUT.png"};
  QCommandLineOption at{"at", "Simulated time for --screenshot, in seconds (default 60)", "SECONDS",
                        "60"};
  QCommandLineOption paused{"paused", "Open paused instead of running"};
  QCommandLineOption speed{"speed", "Start at this speed factor, 0.1 … 100 (default 1)", "FACTOR",
                           "1"};
  QCommandLineOption quit_after{"quit-after",
                                "Quit after this many wall-clock seconds and print the frame rate "
                                "and the speed achieved (for scripted demos and measurements)",
                                "SECONDS"};
  QCommandLineOption plot_window{"plot-window", "Seconds of history the plots show (default 60)",
                                 "SECONDS", "60"};

  void add_to(QCommandLineParser& cli) const {
    cli.setApplicationDescription(
        "SMArm Workbench: simulate, teach and tune the adaptive control of an SMA-actuated arm.\n\n"
        "Examples:\n"
        "  smarm-workbench\n"
        "  smarm-workbench --preset paper-hysteresis\n"
        "  smarm-workbench my-scenario.json --speed 10\n"
        "  smarm-workbench --preset paper-tracking --screenshot out.png --at 90");
    cli.addHelpOption();
    cli.addVersionOption();
    cli.addPositionalArgument("scenario", "A scenario JSON file to open (instead of a preset)",
                              "[FILE]");
    cli.addOptions({preset, screenshot, at, paused, speed, quit_after, plot_window});
  }
};

bool asks_for_text_only(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const QString a = QString::fromLocal8Bit(argv[i]);
    if (a == "-h" || a == "--help" || a == "--help-all" || a == "-v" || a == "--version")
      return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const Options opts;
  if (asks_for_text_only(argc, argv)) {
    // Help and version need no display.
    QCoreApplication core(argc, argv);
    QCoreApplication::setApplicationName("smarm-workbench");
    QCoreApplication::setApplicationVersion(smarm::kVersionString);
    QCommandLineParser cli;
    opts.add_to(cli);
    cli.process(core);
    return 0;
  }
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
      qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    std::fprintf(
        stderr,
        "smarm-workbench: error: no display (DISPLAY is not set); on a machine without one, "
        "run it under xvfb-run -a -s '-screen 0 1600x1000x24'\n");
    return 2;
  }
  // Debian's OpenSceneGraph is built for the compatibility profile: keep Qt's default format.
  QApplication app(argc, argv);
  Q_INIT_RESOURCE(resources);  // the icon, compiled into the static ui library
  QApplication::setApplicationName("smarm-workbench");
  QApplication::setOrganizationName("SMArm");
  QApplication::setApplicationVersion(smarm::kVersionString);
  QApplication::setWindowIcon(QIcon(":/icons/smarm.svg"));

  QCommandLineParser cli;
  opts.add_to(cli);
  cli.process(app);
  const auto& [preset, screenshot, at, paused, speed, quit_after, plot_window] = opts;

  smarm::Scenario scenario;
  try {
    const QStringList files = cli.positionalArguments();
    if (files.size() > 1)
      throw smarm::ScenarioError("command line", "", "give at most one scenario file");
    scenario = files.isEmpty() ? smarm::load_preset(cli.value(preset).toStdString())
                               : smarm::load_scenario_file(files.front().toStdString());
  } catch (const smarm::ScenarioError& e) {
    std::fprintf(stderr, "smarm-workbench: error: %s\n", e.what());
    return 2;
  }

  if (cli.isSet(screenshot)) {
    bool ok = false;
    const double t = cli.value(at).toDouble(&ok);
    if (!ok || !(t >= 0.0) || t > 1e6) {
      std::fprintf(stderr, "smarm-workbench: error: --at %s: expected seconds in [0, 1e6]\n",
                   qPrintable(cli.value(at)));
      return 2;
    }
    const QString out_path = cli.value(screenshot);
    std::unique_ptr<smarm::AtomicFile> out;
    try {
      out = std::make_unique<smarm::AtomicFile>(out_path.toStdString());  // checked first
    } catch (const smarm::FileError& e) {
      std::fprintf(stderr, "smarm-workbench: error: --screenshot %s\n", e.what());
      return 2;
    }
    smarm::ui::MainWindow window(scenario, /*start_running=*/false);
    window.show();
    window.run_until(t);
    // Let the window lay out and the 3D view draw a few frames.
    QElapsedTimer settle;
    settle.start();
    while (settle.elapsed() < 400) QApplication::processEvents(QEventLoop::AllEvents, 50);
    if (!window.last_failure().isEmpty()) {
      // A picture of a failed run (empty plots) is not what was asked for.
      std::fprintf(stderr, "smarm-workbench: error: --at %s: %s\n", qPrintable(cli.value(at)),
                   qPrintable(window.last_failure()));
      return 3;
    }
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (!window.render_window().save(&buffer, "PNG")) {
      std::fprintf(stderr, "smarm-workbench: error: --screenshot %s: cannot encode the image\n",
                   qPrintable(out_path));
      return 2;
    }
    try {
      out->write(std::string_view(png.constData(), static_cast<std::size_t>(png.size())));
      out->commit();
    } catch (const smarm::FileError& e) {
      std::fprintf(stderr, "smarm-workbench: error: --screenshot %s\n", e.what());
      return 2;
    }
    return 0;
  }

  bool speed_ok = false;
  const double factor = cli.value(speed).toDouble(&speed_ok);
  if (!speed_ok || !(factor >= 0.1 && factor <= 100.0)) {
    std::fprintf(stderr, "smarm-workbench: error: --speed %s: expected a factor in [0.1, 100]\n",
                 qPrintable(cli.value(speed)));
    return 2;
  }
  bool window_ok = false;
  const double window_s = cli.value(plot_window).toDouble(&window_ok);
  if (!window_ok || !(window_s >= 5.0 && window_s <= 3600.0)) {
    std::fprintf(stderr, "smarm-workbench: error: --plot-window %s: expected 5 … 3600 s\n",
                 qPrintable(cli.value(plot_window)));
    return 2;
  }
  smarm::ui::MainWindow window(scenario, !cli.isSet(paused));
  window.set_speed(factor);
  window.set_plot_window(window_s);
  window.show();
  if (cli.isSet(quit_after)) {
    bool ok = false;
    const double seconds = cli.value(quit_after).toDouble(&ok);
    if (!ok || !(seconds > 0.0 && seconds <= 1e6)) {
      std::fprintf(stderr,
                   "smarm-workbench: error: --quit-after %s: expected seconds in (0, 1e6]\n",
                   qPrintable(cli.value(quit_after)));
      return 2;
    }
    QTimer::singleShot(static_cast<int>(seconds * 1000), &window, [&window] {
      const auto& st = window.status();
      std::printf("t_sim_s=%.2f achieved_factor=%.2f requested_factor=%.2f fps=%.1f samples=%zu\n",
                  st.sim_time_s, st.achieved_factor, st.requested_factor,
                  window.frames_per_second(), window.history().size());
      QApplication::quit();
    });
  }
  return QApplication::exec();
}
