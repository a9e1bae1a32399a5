#include "ui/window/main_window.hpp"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/scenario/presets.hpp"
#include "ui/panels/compare_dock.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/panels/lesson_panel.hpp"
#include "ui/panels/model_view.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/widgets/eliding_status_bar.hpp"
#include "ui/widgets/parameter_editor.hpp"
#include "ui/window/compare_view.hpp"
#include "ui/window/error_box.hpp"
#include "ui/window/file_commands.hpp"
#include "ui/window/history_scrubber.hpp"
#include "ui/window/number_box_keys.hpp"
#include "ui/window/presentation.hpp"
#include "ui/window/replay_view.hpp"
#include "ui/window/rig_control.hpp"
#include "ui/window/run_export.hpp"
#include "ui/window/run_state.hpp"
#include "ui/window/settings_requests.hpp"
#include "ui/window/widget_picture.hpp"
#include "ui/window/window_layout.hpp"

namespace smarm::ui {
namespace {

constexpr int kFrameInterval_ms = 16;  // redraw at up to 60 fps

ArmState arm_state_of(const Sample& s) {
  ArmState a;
  a.theta_deg = s.theta_deg;
  a.theta_ref_deg = s.theta_ref_deg;
  a.temperature_C = s.temperature_C;
  a.stress_MPa = s.stress_MPa;
  a.voltage_V = s.voltage_V;
  a.command_V = s.command_V;
  a.t_s = s.t_s;
  return a;
}

}  // namespace

MainWindow::MainWindow(const Scenario& scenario, bool start_running, QWidget* parent)
    : MainWindow(scenario, StartUp{.running = start_running}, parent) {}

MainWindow::MainWindow(const Scenario& scenario, StartUp start_up, QWidget* parent)
    : QMainWindow(parent),
      scenario_(scenario),
      sim_(scenario),
      runs_(sim_),
      remembered_layout_(start_up.remembered_layout) {
  setStatusBar(new ElidingStatusBar);  // before anything writes to it
  file_ = new ScenarioFile(scenario, this);
  undo_ = new SettingsUndo(
      [this](const Scenario& s, bool restart) {
        if (restart) {
          sim_.post([s](SimulationWorker& w) { w.load_scenario(s); });
        } else {
          sim_.post([s](SimulationWorker& w) { w.apply_settings(s); });
        }
      },
      this);
  recording_ = new RecordingControl(
      {.widget = this,
       .shows = [this](RecordPart part) { return shows(part); },
       .render = [this](RecordPart part) { return render_part(part); },
       .suggested_name =
           [this] {
             const QString base = QFileInfo(file_->path()).completeBaseName();
             return (base.isEmpty() ? QString::fromStdString(scenario_.name) : base) + ".mp4";
           }},
      this);
  connect(
      recording_, &RecordingControl::failed, this,
      [this](const QString& title, const QString& message) { show_error(this, title, message); });
  connect(recording_, &RecordingControl::saved, this,
          [this](const QString& message) { statusBar()->showMessage(message, 10000); });
  build_layout();
  build_bars();
  wire_settings();
  settings_->compare()->set_metrics_from_silently(scenario_.metrics_from_s);
  show_scenario(scenario_);
  const QScreen* screen = QGuiApplication::primaryScreen();
  fit_to(screen ? screen->availableGeometry() : QRect(0, 0, 1440, 880));
  if (remembered_layout_) {
    restore_window_layout(*this, {centre_, static_cast<QSplitter*>(scene_side_)});
  }
  // The layout remembers where the lesson dock goes, not a lesson: none is open yet.
  if (auto* lesson_dock = findChild<QDockWidget*>("lesson")) lesson_dock->hide();

  wire_simulation();
  sim_.start();
  // A scenario with a compare list opens in Compare mode.
  if (!scenario.compare.empty()) {
    sim_.post([scenario](SimulationWorker& w) { w.load_scenario(scenario); });
  }
  frame_timer_ = new QTimer(this);
  connect(frame_timer_, &QTimer::timeout, this, &MainWindow::on_frame);
  frame_timer_->start(kFrameInterval_ms);
  set_running(start_up.running);
}

MainWindow::~MainWindow() {
  frame_timer_->stop();
  if (remembered_layout_)
    save_window_layout(*this, {centre_, static_cast<QSplitter*>(scene_side_)});
  plots_->close_pop_outs();  // their plots go back, to be deleted with the window
}

void MainWindow::build_layout() {
  arm_ = new ArmView;
  plots_ = new PlotPanel(&runs_.own());
  auto* left = new QSplitter(Qt::Vertical);
  left->setObjectName("scene_side");
  scene_side_ = left;
  left->addWidget(arm_);
  left->addWidget(plots_->xy_widget());
  left->setStretchFactor(0, 3);
  left->setStretchFactor(1, 2);
  // The plots with the history scrubber under them.
  plot_side_ = new QWidget;
  auto* right = new QVBoxLayout(plot_side_);
  right->setContentsMargins(0, 0, 0, 0);
  right->setSpacing(2);
  right->addWidget(plots_, 1);
  scrubber_ = new HistoryScrubber(runs_.own());
  right->addWidget(scrubber_);
  connect(scrubber_, &HistoryScrubber::scrubbed, this, &MainWindow::scrub_to);
  connect(scrubber_, &HistoryScrubber::live_requested, this, &MainWindow::resume_live);
  connect(scrubber_, &HistoryScrubber::play_toggled, this, &MainWindow::set_replay_playing);
  auto* centre = new QSplitter(Qt::Horizontal);
  centre->setObjectName("centre");
  centre_ = centre;
  centre->addWidget(left);
  centre->addWidget(plot_side_);
  centre->setStretchFactor(0, 4);
  centre->setStretchFactor(1, 5);
  centre->setChildrenCollapsible(false);
  setCentralWidget(centre);

  settings_ = new SettingsDock(this);
  presentation_ = new Presentation({this, settings_, arm_, plots_, {centre, left}});
  lesson_panel_ = new LessonPanel;
  auto* lesson_dock = new QDockWidget("Lesson", this);
  lesson_dock->setObjectName("lesson");
  lesson_dock->setWidget(lesson_panel_);
  lesson_dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                           QDockWidget::DockWidgetClosable);
  addDockWidget(Qt::LeftDockWidgetArea, lesson_dock);
  lesson_dock->hide();
  addDockWidget(Qt::LeftDockWidgetArea, settings_);

  lessons_ = new LessonRunner(
      sim_, scenario_, *file_,
      [this]() -> const RunHistory& {
        drain_samples();
        return runs_.own();
      },
      lesson_panel_, lesson_dock, this);
  connect(lessons_, &LessonRunner::step_started, this, [this] {
    set_running(false);
    statusBar()->clearMessage();  // "Paused at …" belonged to the step before
  });
  connect(lessons_, &LessonRunner::run_requested, this, [this] { set_running(true); });
  connect(lessons_, &LessonRunner::highlight_requested, this,
          [this](const std::optional<std::string>& key) {
            QWidget* marked = control_dock()->highlight(key.value_or(""));
            if (key) settings_->show_tab(SettingsDock::Tab::controls);
            settings_->scroll_to(marked);
          });
  connect(lessons_, &LessonRunner::pin_requested, this, [this] {
    drain_samples();
    clear_overlays();
    pin_overlay();
  });
  connect(lessons_, &LessonRunner::unpin_requested, this, &MainWindow::clear_overlays);
  connect(lessons_, &LessonRunner::refused, this, &MainWindow::on_rejected);
  connect(lessons_, &LessonRunner::open_requested, this, [this](const std::string& window) {
    if (window == "model") show_model();
  });
  model_view_ = new ModelView({.scenario = [this]() -> const Scenario& {
                                 return replaying() ? replay_->log().scenario : scenario_;
                               },
                               .history = [this]() -> const RunHistory& { return runs_.own(); },
                               .cursor = [this] { return cursor_; }},
                              this);

  export_ = std::make_unique<RunExport>(runs_, *plots_);
  replay_ = std::make_unique<ReplayView>(runs_, *plots_, *arm_, *scrubber_);
  compare_view_ = std::make_unique<CompareView>(scenario_, runs_, *plots_, *compare_dock());
}

void MainWindow::build_bars() {
  toolbar_ = new RunToolbar(recording_->action(), plots_, arm_, this);
  addToolBar(toolbar_);
  connect(toolbar_, &RunToolbar::running_toggled, this, &MainWindow::set_running);
  connect(toolbar_, &RunToolbar::step_requested, this, [this](double dt_s) {
    // Not behind a rig's run: the simulation it hides would step unseen.
    if (!run_->running() && !showing_rig())
      sim_.post([dt_s](SimulationWorker& w) { w.step_once(dt_s); });
  });
  connect(toolbar_, &RunToolbar::reset_requested, this, &MainWindow::reset_run);
  connect(toolbar_, &RunToolbar::speed_changed, this,
          [this](double s) { sim_.post([s](SimulationWorker& w) { w.set_speed(s); }); });
  new NumberBoxKeys(this, toolbar_->run());

  files_ = std::make_unique<FileCommands>(*this);
  build_rig();
  menus_ = new WindowMenus(*this, {.files = files_.get(),
                                   .toolbar = toolbar_,
                                   .record = recording_->action(),
                                   .undo = undo_->stack(),
                                   .file = file_,
                                   .sim = &sim_,
                                   .rig_connect = rig_->connect_action(),
                                   .rig_disconnect = rig_->disconnect_action()});
  if (remembered_layout_) {
    set_presentation(QSettings().value("presentation/show", "both").toString(),
                     QSettings().value("presentation/text_scale", 1.0).toDouble());
  } else {
    set_presentation("both", 1.0);
  }

  readouts_ = std::make_unique<RunReadouts>(statusBar());
  run_ = std::make_unique<RunState>(RunState::Parts{
      .sim = sim_, .toolbar = *toolbar_, .readouts = *readouts_, .status_bar = *statusBar()});
  statusBar()->addPermanentWidget(rig_->status_label());
  statusBar()->addPermanentWidget(recording_->status_label());
}

void MainWindow::wire_settings() {
  auto* requests = new SettingsRequests(*settings_, sim_, scenario_, this);
  connect(requests, &SettingsRequests::refused, this, &MainWindow::on_rejected);
  connect(control_dock(), &ControlDock::safety_changed, this, [this](const SafetyLimits& l) {
    plots_->set_safety_limits(l);
    arm_->set_safety_limits(l.max_temperature_C, l.max_stress_MPa);
  });
  CompareDock* compare = compare_dock();
  connect(compare, &CompareDock::comparison_requested, this, &MainWindow::set_comparison);
  connect(compare, &CompareDock::metrics_from_changed, this,
          [this] { compare_view_->update_metrics(); });
  connect(compare, &CompareDock::refused, this, &MainWindow::on_rejected);
}

void MainWindow::wire_simulation() {
  SimulationWorker* worker = sim_.worker();
  connect(worker, &SimulationWorker::restarted, this, &MainWindow::on_restarted);
  connect(worker, &SimulationWorker::applied, this, &MainWindow::on_applied);
  connect(worker, &SimulationWorker::failed, this, &MainWindow::on_failed);
  connect(worker, &SimulationWorker::rejected, this, &MainWindow::on_rejected);
  connect(worker, &SimulationWorker::grazed, this, [this](const std::vector<double>& times_s) {
    grazings_ = times_s;
    if (!replaying()) plots_->set_grazings(times_s);
  });
  connect(run_.get(), &RunState::stopped_at, lessons_, &LessonRunner::reached);
}

QString MainWindow::shortcuts_text() const { return keyboard_shortcuts_text(*menuBar()); }

void MainWindow::show_model() {
  model_view_->show();
  model_view_->raise();
  model_view_->activateWindow();
}

std::vector<Lesson> MainWindow::builtin_lessons() { return LessonRunner::builtin(); }
void MainWindow::open_lesson(const Lesson& lesson) { lessons_->open(lesson); }
void MainWindow::lesson_next() { lessons_->next(); }
void MainWindow::lesson_back() { lessons_->back(); }
void MainWindow::close_lesson() { lessons_->close(); }

void MainWindow::fit_to(const QRect& available) { fit_window(*this, available); }

void MainWindow::set_presentation(const QString& parts, double text_scale) {
  shown_parts_ = parts == "plots" || parts == "scene" ? parts : QString("both");
  scene_side_->setVisible(shown_parts_ != "plots");
  plot_side_->setVisible(shown_parts_ != "scene");
  presentation_->set_text_scale(text_scale);
  if (remembered_layout_) {
    QSettings().setValue("presentation/show", shown_parts_);
    QSettings().setValue("presentation/text_scale", presentation_->text_scale());
  }
  menus_->show_presentation(shown_parts_, presentation_->text_scale());
}

double MainWindow::text_scale() const { return presentation_->text_scale(); }
QAction* MainWindow::show_settings_action() const { return presentation_->show_settings(); }

void MainWindow::set_running(bool running) {
  if (rig_->connected()) {  // Run and Pause drive the rig; the simulation waits
    const QString why = rig_->set_running(running);
    toolbar_->show_running(rig_->running());
    if (!why.isEmpty()) statusBar()->showMessage("Rig: " + why, 10000);
    return;
  }
  if (running && showing_rig()) leave_rig();   // back to the simulation's run
  if (running && replaying()) leave_replay();  // back to the run the replay interrupted
  run_->set_running(running);
}

void MainWindow::set_speed(double factor) { toolbar_->set_speed(factor); }

bool MainWindow::pause_at(double t_s, QString* error) {
  return run_->pause_at(t_s, scenario_.output_rate_hz, error);
}

void MainWindow::show_as_running(double factor) { run_->show_as_running(factor); }

void MainWindow::set_plot_window(double seconds) { toolbar_->set_plot_window(seconds); }

void MainWindow::reset_run() {
  sim_.post([](SimulationWorker& w) { w.reset(); });
}

void MainWindow::load_preset(const QString& name) {
  try {
    const Scenario s = smarm::load_preset(name.toStdString());
    file_->opened_preset(s);  // a preset is not a file: Save asks where to put it
    sim_.post([s](SimulationWorker& w) { w.load_scenario(s); });
    statusBar()->showMessage(QString("Loaded preset %1").arg(name), 5000);
  } catch (const ScenarioError& e) {
    on_rejected(QString::fromUtf8(e.what()));
  }
}

void MainWindow::set_comparison(const std::vector<ControllerSettings>& others,
                                const std::vector<int>& colours) {
  if (showing_rig()) {
    on_rejected("one controller drives a rig: Rig ▸ Disconnect, then Run, first");
    return;
  }
  if (replaying()) {
    on_rejected("leave the replay first (Run goes back to the simulation)");
    return;
  }
  sim_.post([others, colours](SimulationWorker& w) { w.set_comparison(others, colours); });
}

void MainWindow::show_scenario(const Scenario& s) {
  control_dock()->set_scenario_silently(s);
  compare_dock()->set_comparison_silently(
      s.compare.empty() ? std::vector<ControllerSettings>{s.controller} : s.compare,
      compare_colours_of(s));
  menus_->compare()->setChecked(s.compare.size() >= kMinCompared);
  settings_->fit_width();  // room for the Compare tab's columns
  parameter_editor()->set_parameters_silently(s.plant);
  plots_->set_scenario(showing_rig() ? rig_->rig_scenario() : s);  // the rig's v_max too
  arm_->set_plant(s.plant);
  update_compared_plots();
  update_title();
}

void MainWindow::update_compared_plots() {
  // Entering Compare mode shows its tab: the controllers and their metrics.
  if (compare_view_->update_plots()) settings_->show_tab(SettingsDock::Tab::compare);
}

void MainWindow::update_title() {
  QString title = QString::fromStdString(scenario_.name);
  if (showing_rig()) {
    title = QString("%1 on the rig%2").arg(title, rig_->connected() ? " " + rig_->device() : "");
  } else if (replaying()) {
    const ReplayLog& log = replay_->log();
    title = log.title.isEmpty() ? "replay of " + QFileInfo(log.path).fileName() : log.title;
  }
  setWindowTitle(
      QString("SMArm Workbench — %1%2").arg(title, modified() && !replaying() ? " *" : ""));
}

bool MainWindow::modified() const { return file_->modified(scenario_); }

const QString& MainWindow::current_file() const { return file_->path(); }

void MainWindow::on_restarted(const Scenario& s) {
  if (rig_->connected()) rig_->disconnect("disconnected: the simulation started again");
  leave_rig();
  leave_replay();     // first: the run it brings back is the one to replace
  run_->restarted();  // a line saying the old run ended or paused is stale
  // The worker has started a new run in the buffer. Samples of it may already be in the
  // history (drained before this signal arrived): clear only what belongs to the old run.
  runs_.restarted();
  failure_.clear();
  changes_.clear();
  plots_->set_markers({});
  ++restarts_;
  undo_->restarted(scenario_, s);  // an opened file or preset replaced these settings
  cursor_.reset();
  plots_->set_cursor(std::nullopt);
  scenario_ = s;
  compare_dock()->set_metrics_from_silently(s.metrics_from_s);
  show_scenario(s);
  if (runs_.own().empty()) {
    // Paused at t = 0: the arm, its readouts and its banners show the new run's start, not
    // the old run's end.
    try {
      Scenario own = s;
      own.compare.clear();
      own.compare_colours.clear();
      arm_->set_state(arm_state_of(Simulator(own).current_sample()));
    } catch (const std::exception&) {  // the worker accepted it: this does not happen
    }
  }
  plots_->set_scrolling_paused(false);
  plots_->refresh();
}

void MainWindow::on_applied(const Scenario& s, double t_s) {
  if (changes_.record(scenario_, s, t_s) && !replaying()) plots_->set_markers(changes_.markers());
  undo_->applied(scenario_, s);
  scenario_ = s;
  show_scenario(s);
  ++applied_changes_;
  if (rig_->running()) {
    const QString note = rig_->apply(s);  // the gains go to the run on the rig too
    if (!note.isEmpty()) statusBar()->showMessage(note, 10000);
  }
}

void MainWindow::on_failed(const QString& message) {
  failure_ = message;
  set_running(false);
  statusBar()->showMessage(message);
  show_warning(this, "Simulation paused", message,
               "Change a setting and press Run to go on, or Reset to start again.");
}

void MainWindow::on_rejected(const QString& message) {
  statusBar()->showMessage("Not applied: " + message, 8000);
  show_scenario(scenario_);
}

void MainWindow::drain_samples() {
  if (showing_rig()) rig_->drain_into(runs_);
  if (runs_.drain()) {
    statusBar()->showMessage(
        QString("The history keeps its last %1 samples whole; older ones are thinned to "
                "their extremes for the plots (export CSV before if you need them all)")
            .arg(runs_.own().whole_capacity()),
        15000);
  }
  compare_view_->refresh_metrics();
  if (!runs_.own().empty()) control_dock()->set_live_reference(runs_.own().latest().theta_ref_deg);
  update_arm();
  plots_->refresh();
  update_scrubber();
}

void MainWindow::update_arm() {
  const RunHistory& h = runs_.own();
  if (h.empty()) return;
  std::size_t i = h.size() - 1;
  if (cursor_) i = std::min(i, h.lower_index(*cursor_ - 1e-9));
  const Sample& s = h.samples()[i];
  ArmState a = arm_state_of(s);
  a.bar_top_C = runs_.peak_temperature_C();
  a.overlay_theta_deg = pinned_.latest_theta_at(s.t_s);
  compare_view_->add_arms(a, s.t_s);
  if (showing_rig()) {
    // A rig measures θ (and perhaps T): the wire's colour and the stress are the model's.
    const RunHistory& model = *runs_.fitted();
    if (!model.empty()) {
      const Sample& m = model.samples()[std::min(model.size() - 1, i)];
      if (!std::isfinite(a.temperature_C)) a.temperature_C = m.temperature_C;
      a.stress_MPa = m.stress_MPa;
    }
    // A rig reports the voltage applied since its last sample, the command is the one sent
    // after it: a saturation note only when the command is beyond the limits that apply.
    const ActuatorSettings limits = rig_->rig_scenario().actuator;
    if (a.command_V >= limits.v_min_V && a.command_V <= limits.v_max_V) a.command_V = a.voltage_V;
    if (!rig_->alert().isEmpty()) a.alerts << rig_->alert();
  }
  arm_->set_state(a);
}

void MainWindow::update_scrubber() { scrubber_->show_cursor(cursor_, !replaying()); }

void MainWindow::scrub_to(double t_s) {
  if (runs_.own().empty()) return;
  cursor_ = std::clamp(t_s, runs_.own().samples().front().t_s, runs_.own().samples().back().t_s);
  plots_->set_cursor(cursor_);
  update_arm();
  update_scrubber();
}

void MainWindow::resume_live() {
  if (replaying()) return;
  cursor_.reset();
  plots_->set_cursor(std::nullopt);
  plots_->set_scrolling_paused(false);
  update_arm();
  update_scrubber();
}

void MainWindow::undo() {
  if (!undo_->can_undo()) return;
  undo_->undo();
  statusBar()->showMessage("Undone", 3000);
}

void MainWindow::redo() {
  if (!undo_->can_redo()) return;
  undo_->redo();
  statusBar()->showMessage("Redone", 3000);
}

bool MainWindow::can_undo() const { return undo_->can_undo(); }

void MainWindow::pin_overlay() {
  if (runs_.own().empty()) return;
  const QString label = pinned_.pin(runs_.own(), scenario_);
  plots_->add_overlay(pinned_.latest(), label);
  statusBar()->showMessage("Pinned " + label + " as an overlay; Reset and run again to compare",
                           6000);
  update_arm();
}

void MainWindow::clear_overlays() {
  pinned_.clear();
  plots_->clear_overlays();
  update_arm();
}

bool MainWindow::open_scenario(const QString& path, QString* error) {
  return reported(statusBar(), 5000, error, [&] {
    const Scenario s = file_->open(path);
    sim_.post([s](SimulationWorker& w) { w.load_scenario(s); });
    return "Opened " + path;
  });
}

bool MainWindow::save_scenario(const QString& path, QString* error) {
  return reported(statusBar(), 5000, error, [&] {
    scenario_ = file_->save(path, scenario_);
    update_title();
    return "Saved " + path;
  });
}

const std::vector<ChangeMarker>& MainWindow::shown_changes() const {
  return replaying() ? replay_->log().markers : changes_.markers();
}

bool MainWindow::export_csv(const QString& path, bool visible_only, QString* error) {
  return reported(statusBar(), 6000, error,
                  [&] { return export_->csv(path, visible_only, scenario_, shown_changes()); });
}

bool MainWindow::export_figure(const QString& path, const FigureOptions& options, QString* error) {
  return reported(statusBar(), 5000, error,
                  [&] { return export_->plots_figure(path, options, scenario_); });
}

bool MainWindow::export_run_figure(const QString& path, const FigureOptions& options,
                                   QString* error) {
  return reported(statusBar(), 5000, error, [&] {
    return export_->run_figure(path, options, scenario_,
                               replaying() ? replay_->log().scenario : scenario_, shown_changes());
  });
}

bool MainWindow::open_replay(const QString& csv_path, QString* error) {
  ReplayLog log;
  try {
    log = load_replay(csv_path);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  const std::size_t n = log.samples.size();
  show_replay(std::move(log));
  statusBar()->showMessage(
      QString("Replaying %1 (%2 samples): press Play; Run goes back to the simulation")
          .arg(csv_path)
          .arg(n));
  return true;
}

void MainWindow::show_replay(ReplayLog log) {
  if (log.samples.empty()) return;
  set_running(false);
  const double start = log.samples.front().t_s;
  replay_->show(std::move(log));  // the run goes aside while the log plays
  update_compared_plots();        // a log is one run (or one and the model fitted to it)
  scrub_to(start);
  update_title();
}

void MainWindow::set_replay_playing(bool playing) { replay_->set_playing(playing); }

void MainWindow::leave_replay() {
  if (!replaying()) return;
  replay_->leave(scenario_, changes_.markers(), grazings_);
  cursor_.reset();
  update_compared_plots();
  update_title();
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (recording_->active()) {
    // Closing ends the recording as pressing Record again would: the video is saved.
    QString error;
    if (!stop_recording(&error)) {
      show_error(this, "Cannot save the recording", error);
      e->ignore();
      return;
    }
  }
  if (files_->settle_unsaved("closing")) {
    rig_->disconnect("disconnected: the window closed");  // S before the process ends
    model_view_->close();  // the equations go with the workbench they describe
    e->accept();
  } else {
    e->ignore();
  }
}

void MainWindow::on_frame() {
  if (replay_->playing() && cursor_ && !runs_.own().empty()) {
    cursor_ = replay_->advance(*cursor_, toolbar_->speed());
    plots_->set_cursor(cursor_);
  }
  drain_samples();
  readouts_->frame_drawn(run_->running());
}

void MainWindow::run_until(double t_s) {
  set_running(false);
  // In pieces of half what a sample buffer holds, each drained into the history: the
  // history then has the whole run (thinned where long), not only the buffer's last samples.
  const double piece_s =
      0.5 * static_cast<double>(SimulationThread::kBufferSamples) / scenario_.output_rate_hz;
  double next = t_s;
  do {
    next = std::min(t_s, run_->status().sim_time_s + piece_s);
    sim_.run_until(next);
    QApplication::processEvents();  // the worker's status, and a failure if one came
    drain_samples();
  } while (next < t_s && run_->status().sim_time_s >= next - 1e-9 * std::max(1.0, next));
}

QImage MainWindow::render_window() { return picture_of(this, arm_); }

QImage MainWindow::render_part(RecordPart part) {
  switch (part) {
    case RecordPart::scene:
      return picture_of(scene_side_, arm_);
    case RecordPart::plots:
      return picture_of(plots_, arm_);
    case RecordPart::window:
      break;
  }
  return render_window();
}

bool MainWindow::shows(RecordPart part) const {
  const QWidget* shown = part == RecordPart::scene   ? scene_side_
                         : part == RecordPart::plots ? static_cast<const QWidget*>(plots_)
                                                     : this;
  return shown->isVisible();
}

bool MainWindow::start_recording(const RecordingRequest& request, QString* error) {
  return recording_->start(request, error);
}

bool MainWindow::stop_recording(QString* error) { return recording_->stop(error); }

}  // namespace smarm::ui
