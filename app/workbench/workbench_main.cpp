// smarm-workbench: the desktop application. Everything but main() lives in ui/.
#include <QApplication>
#include <QBuffer>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QImage>
#include <QSurfaceFormat>
#include <QTimer>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "core/base/file_io.hpp"
#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "core/solve/cvode_integrator.hpp"
#include "smarm_version.hpp"
#include "ui/media/video_encoder.hpp"
#include "ui/window/main_window.hpp"
#include "ui/window/rig_control.hpp"

namespace {

// --version: the release, and the numerical libraries linked (which CVODE: cmake/Cvode.cmake).
QString version_text() {
  return QString::fromUtf8(smarm::kVersionString) + "\n" +
         QString::fromStdString(smarm::numerics_description());
}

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
  QCommandLineOption record{"record",
                            "Record a video (.mp4 H.264, .webm VP9 or .gif) of the run from "
                            "--from to --to at --fps, --speed simulated seconds per second of "
                            "video, and exit",
                            "OUT"};
  QCommandLineOption from{"from", "Simulated time the recording starts, seconds (default 0)",
                          "SECONDS", "0"};
  QCommandLineOption to{"to", "Simulated time the recording ends, seconds (default 60)", "SECONDS",
                        "60"};
  QCommandLineOption fps{"fps", "Frames per second of the recording, 1 … 60 (default 30)", "N",
                         "30"};
  QCommandLineOption part{"record-part",
                          "What the recording shows: window, scene (the 3D view and the X–Y "
                          "plot) or plots (default window)",
                          "PART", "window"};
  QCommandLineOption size{"size",
                          "The window's size for --screenshot and --record, WIDTHxHEIGHT pixels "
                          "(default: fitted to the screen), e.g. 1280x720 for a projector",
                          "WxH"};
  QCommandLineOption text_size{"text-size",
                               "Text and line size for --screenshot and --record, 100 … 250 %, as "
                               "View ▸ Text and line size (default 100)",
                               "PERCENT", "100"};
  QCommandLineOption rig{"rig",
                         "Connect to the rig on this serial device at start, as Rig ▸ Connect… "
                         "does (docs/rig.md): the controller drives it, the model beside it",
                         "DEVICE"};

  void add_to(QCommandLineParser& cli) const {
    cli.setApplicationDescription(
        "SMArm Workbench: simulate, teach and tune the adaptive control of an SMA-actuated arm.\n\n"
        "Examples:\n"
        "  smarm-workbench\n"
        "  smarm-workbench --preset paper-hysteresis\n"
        "  smarm-workbench my-scenario.json --speed 10\n"
        "  smarm-workbench --preset paper-tracking --screenshot out.png --at 90\n"
        "  smarm-workbench --preset paper-tracking --record out.mp4 --from 0 --to 60 --fps 30 "
        "--speed 5\n"
        "  smarm-workbench --preset step --rig /dev/ttyACM0");
    cli.addHelpOption();
    cli.addVersionOption();
    cli.addPositionalArgument("scenario", "A scenario JSON file to open (instead of a preset)",
                              "[FILE]");
    cli.addOptions({preset, screenshot, at, paused, speed, quit_after, plot_window, record, from,
                    to, fps, part, size, text_size, rig});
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

// Lets a headless window lay out and the 3D view draw a few frames.
void settle() {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < 400) QApplication::processEvents(QEventLoop::AllEvents, 50);
}

// Parses a number option in [lo, hi]; nothing (with the message printed) when it is not.
std::optional<double> number_option(const QCommandLineParser& cli, const QCommandLineOption& o,
                                    double lo, double hi, const char* expected) {
  bool ok = false;
  const double v = cli.value(o).toDouble(&ok);
  if (ok && v >= lo && v <= hi) return v;
  std::fprintf(stderr, "smarm-workbench: error: --%s %s: expected %s\n",
               qPrintable(o.names().back()), qPrintable(cli.value(o)), expected);
  return std::nullopt;
}

// --size WxH, within what a screen can be (640x480 … 7680x4320); nothing (with the message
// printed) when it is not a size; an empty size when the option is not given.
std::optional<QSize> size_option(const QCommandLineParser& cli, const QCommandLineOption& o) {
  if (!cli.isSet(o)) return QSize();
  const QStringList parts = cli.value(o).split('x');
  bool w_ok = false;
  bool h_ok = false;
  const int w = parts.size() == 2 ? parts[0].toInt(&w_ok) : 0;
  const int h = parts.size() == 2 ? parts[1].toInt(&h_ok) : 0;
  if (w_ok && h_ok && w >= 640 && w <= 7680 && h >= 480 && h <= 4320) return QSize(w, h);
  std::fprintf(stderr,
               "smarm-workbench: error: --size %s: expected WIDTHxHEIGHT in pixels, 640x480 … "
               "7680x4320 (e.g. 1280x720)\n",
               qPrintable(cli.value(o).left(40)));
  return std::nullopt;
}

// --record: frame k shows simulated time from + k·speed/fps, so the video plays the run at
// exactly `speed` simulated seconds per second, however long each frame takes to draw.
int record_video(const smarm::Scenario& scenario, const QCommandLineParser& cli,
                 const Options& opts, double speed, double window_s) {
  const auto from = number_option(cli, opts.from, 0.0, 1e6, "seconds in [0, 1e6]");
  const auto to = number_option(cli, opts.to, 0.0, 1e6, "seconds in [0, 1e6]");
  const auto fps = number_option(cli, opts.fps, smarm::ui::kMinVideoFps, smarm::ui::kMaxVideoFps,
                                 "a frame rate of 1 … 60 fps");
  const auto size = size_option(cli, opts.size);
  const auto text = number_option(cli, opts.text_size, 100.0, 250.0, "a text size of 100 … 250 %");
  if (!from || !to || !fps || !size || !text) return 2;
  if (!(*to > *from)) {
    std::fprintf(stderr, "smarm-workbench: error: --to %s: must be after --from %s\n",
                 qPrintable(cli.value(opts.to)), qPrintable(cli.value(opts.from)));
    return 2;
  }
  const auto part = smarm::ui::record_part_of(cli.value(opts.part));
  if (!part) {
    std::fprintf(stderr,
                 "smarm-workbench: error: --record-part %s: expected window, scene or plots\n",
                 qPrintable(cli.value(opts.part)));
    return 2;
  }
  const int rate = static_cast<int>(std::lround(*fps));
  const double frames_exact = (*to - *from) * rate / speed;
  constexpr double kMaxFrames = 60.0 * 60 * 60;  // an hour at 60 fps
  if (frames_exact > kMaxFrames) {
    std::fprintf(stderr,
                 "smarm-workbench: error: --from %s --to %s at --speed %s and --fps %d is %.0f "
                 "frames, more than %.0f (raise --speed or lower --fps)\n",
                 qPrintable(cli.value(opts.from)), qPrintable(cli.value(opts.to)),
                 qPrintable(cli.value(opts.speed)), rate, frames_exact, kMaxFrames);
    return 2;
  }
  const int frames = std::max(1, static_cast<int>(std::lround(frames_exact)));
  const QString out = cli.value(opts.record);

  smarm::ui::MainWindow window(scenario, {.running = false, .remembered_layout = false});
  window.set_plot_window(window_s);
  window.set_speed(speed);
  window.show_as_running(speed);  // the frames show a running workbench, not a paused one
  window.show();
  if (!size->isEmpty()) window.resize(*size);
  window.set_presentation("both", *text / 100.0);  // reflowed for the size it has
  settle();
  try {
    // The file is checked (and its temporary made) before the run.
    auto video =
        std::make_unique<smarm::ui::VideoEncoder>(out, window.render_part(*part).size(), rate);
    for (int k = 0; k < frames; ++k) {
      const double t = *from + k * speed / rate;
      window.run_until(t);
      if (!window.last_failure().isEmpty()) {
        std::fprintf(stderr, "smarm-workbench: error: --record at t = %.2f s: %s\n", t,
                     qPrintable(window.last_failure()));
        return 3;  // the encoder's temporary goes with it: no half video
      }
      QApplication::processEvents();  // the layout and labels of the new samples
      video->add_frame(window.render_part(*part));
    }
    video->finish();
    std::fprintf(stderr,
                 "smarm-workbench: recorded %s: %d frames, %dx%d, %.1f s of video for %.1f … "
                 "%.1f s simulated (%s)\n",
                 qPrintable(out), video->frames(), video->size().width(), video->size().height(),
                 static_cast<double>(frames) / rate, *from, *from + (frames - 1) * speed / rate,
                 qPrintable(smarm::ui::video_format_name(video->format())));
  } catch (const smarm::ui::VideoError& e) {
    std::fprintf(stderr, "smarm-workbench: error: --record %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // A recording or screenshot interrupted by a signal leaves the old file and no temporary.
  smarm::remove_temporaries_on_signals();
  const Options opts;
  if (asks_for_text_only(argc, argv)) {
    // Help and version need no display.
    QCoreApplication core(argc, argv);
    QCoreApplication::setApplicationName("smarm-workbench");
    QCoreApplication::setApplicationVersion(version_text());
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
        "run it under xvfb-run -a -s '-noreset -screen 0 1600x1000x24'\n");
    return 2;
  }
  // Debian's OpenSceneGraph is built for the compatibility profile: keep Qt's default format.
  QApplication app(argc, argv);
  Q_INIT_RESOURCE(resources);  // the icon, compiled into the static ui library
  QApplication::setApplicationName("smarm-workbench");
  QApplication::setOrganizationName("SMArm");
  QApplication::setApplicationVersion(version_text());
  QApplication::setWindowIcon(QIcon(":/icons/smarm.svg"));

  QCommandLineParser cli;
  opts.add_to(cli);
  cli.process(app);
  const auto& [preset, screenshot, at, paused, speed, quit_after, plot_window, record, from, to,
               fps, part, window_size, text_size, rig] = opts;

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

  const auto window_s = number_option(cli, plot_window, 5.0, 3600.0, "5 … 3600 s");
  if (!window_s) return 2;

  if (cli.isSet(screenshot)) {
    const auto t = number_option(cli, at, 0.0, 1e6, "seconds in [0, 1e6]");
    const auto size = size_option(cli, window_size);
    const auto text = number_option(cli, text_size, 100.0, 250.0, "a text size of 100 … 250 %");
    if (!t || !size || !text) return 2;
    const QString out_path = cli.value(screenshot);
    std::unique_ptr<smarm::AtomicFile> out;
    try {
      out = std::make_unique<smarm::AtomicFile>(out_path.toStdString());  // checked first
    } catch (const smarm::FileError& e) {
      std::fprintf(stderr, "smarm-workbench: error: --screenshot %s\n", e.what());
      return 2;
    }
    smarm::ui::MainWindow window(scenario, {.running = false, .remembered_layout = false});
    window.set_plot_window(*window_s);
    window.show();
    if (!size->isEmpty()) window.resize(*size);
    window.set_presentation("both", *text / 100.0);  // reflowed for the size it has
    window.run_until(*t);
    settle();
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

  const auto factor = number_option(cli, speed, 0.1, 100.0, "a factor in [0.1, 100]");
  if (!factor) return 2;
  if (cli.isSet(record)) {
    return record_video(scenario, cli, opts, *factor, *window_s);
  }
  smarm::ui::MainWindow window(scenario, !cli.isSet(paused));
  window.set_speed(*factor);
  window.set_plot_window(*window_s);
  window.show();
  if (cli.isSet(rig)) {
    const QString device = cli.value(rig);
    QTimer::singleShot(0, &window, [&window, device] {
      const QString why = window.rig()->connect_to(device);
      if (why.isEmpty()) return;
      std::fprintf(stderr, "smarm-workbench: error: --rig %s: %s\n", qPrintable(device),
                   qPrintable(why));
      QApplication::exit(1);
    });
  }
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
