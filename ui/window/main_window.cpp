#include "ui/window/main_window.hpp"

#include <QAbstractSpinBox>
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/scenario/presets.hpp"
#include "core/study/compare.hpp"
#include "ui/panels/compare_dock.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/panels/export_dialog.hpp"
#include "ui/panels/lesson_panel.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/widgets/parameter_editor.hpp"
#include "ui/window/run_export.hpp"

namespace smarm::ui {
namespace {

constexpr int kFrameInterval_ms = 16;  // redraw at up to 60 fps
constexpr double kStep_s = 0.1;        // what Step advances while paused

double speed_of(int pos) { return 0.1 * std::pow(1000.0, pos / 100.0); }
int pos_of(double speed) {
  return static_cast<int>(std::lround(100.0 * std::log10(speed / 0.1) / 3.0));
}

QString speed_text(double s) {
  return s < 1.0 ? QString("%1×").arg(s, 0, 'f', 2) : QString("%1×").arg(s, 0, 'f', s < 10 ? 1 : 0);
}

// Runs `f`, which returns what to tell in the status bar (for `shown_ms`) or throws with the
// reason, into `error`.
template <typename F>
bool reported(QStatusBar* bar, int shown_ms, QString* error, F&& f) {
  try {
    bar->showMessage(f(), shown_ms);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

}  // namespace

MainWindow::MainWindow(const Scenario& scenario, bool start_running, QWidget* parent)
    : QMainWindow(parent), scenario_(scenario), sim_(scenario), runs_(sim_) {
  base_point_size_ = QApplication::font().pointSizeF();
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
  SimulationWorker* worker = sim_.worker();
  connect(worker, &SimulationWorker::status, this, &MainWindow::on_status);
  connect(worker, &SimulationWorker::restarted, this, &MainWindow::on_restarted);
  connect(worker, &SimulationWorker::applied, this, &MainWindow::on_applied);
  connect(worker, &SimulationWorker::failed, this, &MainWindow::on_failed);
  connect(worker, &SimulationWorker::rejected, this, &MainWindow::on_rejected);
  connect(worker, &SimulationWorker::stopped_at, this, [this](double t_s) {
    set_running(false);
    statusBar()->showMessage(
        QString("Paused at t = %1 s, where the lesson's step ends").arg(t_s, 0, 'g', 6), 8000);
  });
  connect(worker, &SimulationWorker::reached_end, this, [this](double t_s) {
    set_running(false);
    statusBar()->showMessage(
        QString("The run has reached its duration, %1 s: Reset to run it again, or tick "
                "Simulation ▸ Run past the end")
            .arg(t_s, 0, 'g', 6),
        10000);
  });
  sim_.start();
  // A scenario with a compare list opens in Compare mode.
  if (!scenario.compare.empty())
    sim_.post([scenario](SimulationWorker& w) { w.load_scenario(scenario); });
  metrics_clock_.start();

  recording_ = new RecordingControl(
      {this, [this](RecordPart part) { return shows(part); },
       [this](RecordPart part) { return render_part(part); },
       [this] {
         const QString base = QFileInfo(file_->path()).completeBaseName();
         return (base.isEmpty() ? QString::fromStdString(scenario_.name) : base) + ".mp4";
       }},
      this);
  connect(recording_, &RecordingControl::failed, this, &MainWindow::show_error);
  connect(recording_, &RecordingControl::saved, this,
          [this](const QString& message) { statusBar()->showMessage(message, 10000); });
  build_layout();
  build_actions();
  compare_->set_metrics_from_silently(scenario_.metrics_from_s);
  show_scenario(scenario_);
  const QScreen* screen = QGuiApplication::primaryScreen();
  fit_to(screen ? screen->availableGeometry() : QRect(0, 0, 1440, 880));

  qApp->installEventFilter(this);
  frame_timer_ = new QTimer(this);
  connect(frame_timer_, &QTimer::timeout, this, &MainWindow::on_frame);
  frame_timer_->start(kFrameInterval_ms);
  fps_clock_.start();
  set_running(start_running);
}

MainWindow::~MainWindow() {
  frame_timer_->stop();
  plots_->close_pop_outs();  // their plots go back, to be deleted with the window
}

void MainWindow::build_layout() {
  arm_ = new ArmView;
  plots_ = new PlotPanel(&runs_.own());
  auto* left = new QSplitter(Qt::Vertical);
  scene_side_ = left;
  left->addWidget(arm_);
  left->addWidget(plots_->xy_widget());
  left->setStretchFactor(0, 3);
  left->setStretchFactor(1, 2);
  // The plots with the history scrubber under them.
  auto* right = new QWidget;
  plot_side_ = right;
  auto* rl = new QVBoxLayout(right);
  rl->setContentsMargins(0, 0, 0, 0);
  rl->setSpacing(2);
  rl->addWidget(plots_, 1);
  auto* scrub_row = new QHBoxLayout;
  play_button_ = new QPushButton("▶ Play");
  play_button_->setToolTip(
      "Replay: play the log through the 3D view and the plots at the set speed");
  play_button_->setCheckable(true);
  play_button_->setVisible(false);
  scrub_row->addWidget(play_button_);
  scrub_row->addWidget(new QLabel("History"));
  scrubber_ = new QSlider(Qt::Horizontal);
  scrubber_->setRange(0, 10000);
  scrubber_->setValue(10000);
  scrubber_->setToolTip(
      "Drag to look back through the run: the 3D view shows the arm then and the "
      "plots mark the time");
  scrub_row->addWidget(scrubber_, 1);
  scrub_label_ = new QLabel("live");
  scrub_label_->setMinimumWidth(90);
  scrub_row->addWidget(scrub_label_);
  live_button_ = new QPushButton("Back to live");
  live_button_->setToolTip("Stop looking back: the view and plots follow the simulation again");
  live_button_->setEnabled(false);
  scrub_row->addWidget(live_button_);
  rl->addLayout(scrub_row);
  connect(scrubber_, &QSlider::sliderMoved, this, [this](int pos) {
    const auto& s = runs_.own().samples();
    if (s.empty()) return;
    scrub_to(s.front().t_s + (s.back().t_s - s.front().t_s) * pos / 10000.0);
  });
  connect(live_button_, &QPushButton::clicked, this, &MainWindow::resume_live);
  connect(play_button_, &QPushButton::toggled, this, &MainWindow::set_replay_playing);

  auto* centre = new QSplitter(Qt::Horizontal);
  centre->addWidget(left);
  centre->addWidget(right);
  centre->setStretchFactor(0, 4);
  centre->setStretchFactor(1, 5);
  centre->setChildrenCollapsible(false);
  setCentralWidget(centre);

  controls_ = new ControlDock;
  parameters_ = new ParameterEditor;
  auto* scroll = new QScrollArea;
  scroll->setWidget(controls_);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  compare_ = new CompareDock;
  auto* compare_scroll = new QScrollArea;
  compare_scroll->setWidget(compare_);
  compare_scroll->setWidgetResizable(true);
  compare_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* tabs = new QTabWidget;
  settings_tabs_ = tabs;
  tabs->addTab(scroll, "Controls");
  tabs->addTab(parameters_, "Plant parameters");
  tabs->addTab(compare_scroll, "Compare");
  tabs->setTabToolTip(2, "Two to four controllers side by side, with their metrics");
  auto* dock = new QDockWidget("Settings", this);
  dock->setObjectName("settings");
  dock->setWidget(tabs);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  settings_dock_ = dock;
  export_ = std::make_unique<RunExport>(runs_, *plots_);
  fit_dock_width();

  lesson_panel_ = new LessonPanel;
  lesson_dock_ = new QDockWidget("Lesson", this);
  lesson_dock_->setObjectName("lesson");
  lesson_dock_->setWidget(lesson_panel_);
  lesson_dock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                            QDockWidget::DockWidgetClosable);
  addDockWidget(Qt::LeftDockWidgetArea, lesson_dock_);
  lesson_dock_->hide();
  lessons_ = new LessonRunner(sim_, scenario_, lesson_panel_, lesson_dock_, this);
  connect(lesson_panel_, &LessonPanel::next_requested, lessons_, &LessonRunner::next);
  connect(lesson_panel_, &LessonPanel::back_requested, lessons_, &LessonRunner::back);
  connect(lesson_panel_, &LessonPanel::close_requested, lessons_, &LessonRunner::close);
  connect(lessons_, &LessonRunner::step_started, this, [this] {
    set_running(false);
    statusBar()->clearMessage();  // "Paused at …" belonged to the step before
  });
  connect(lessons_, &LessonRunner::run_requested, this, [this] { set_running(true); });
  connect(lessons_, &LessonRunner::highlight_requested, this,
          [this](const std::optional<std::string>& key) {
            controls_->highlight(key.value_or(""));
            if (key) settings_tabs_->setCurrentIndex(0);
          });
  connect(lessons_, &LessonRunner::refused, this, &MainWindow::on_rejected);
  addDockWidget(Qt::LeftDockWidgetArea, dock);

  connect(controls_, &ControlDock::actuator_changed, this, [this](const ActuatorSettings& a) {
    sim_.post([a](SimulationWorker& w) { w.set_actuator(a); });
  });
  connect(controls_, &ControlDock::controller_changed, this, [this](const ControllerSettings& c) {
    sim_.post([c](SimulationWorker& w) { w.set_controller(c); });
  });
  connect(controls_, &ControlDock::reference_changed, this, [this](const SignalSpec& r) {
    sim_.post([r](SimulationWorker& w) { w.set_reference(r); });
  });
  connect(controls_, &ControlDock::ambient_changed, this, [this](double T) {
    PlantParameters p = scenario_.plant;
    p.T_amb_C = T;
    send_plant(p);
  });
  connect(controls_, &ControlDock::latent_heat_changed, this, [this](bool on) {
    PlantParameters p = scenario_.plant;
    p.latent_heat = on;
    send_plant(p);
  });
  connect(controls_, &ControlDock::branch_rule_changed, this, [this](BranchRule rule) {
    PlantParameters p = scenario_.plant;
    p.branch_rule = rule;
    send_plant(p);
  });
  connect(controls_, &ControlDock::safety_changed, this, [this](const SafetyLimits& l) {
    plots_->set_safety_limits(l);
    arm_->set_safety_limits(l.max_temperature_C, l.max_stress_MPa);
  });
  connect(parameters_, &ParameterEditor::parameters_changed, this, &MainWindow::send_plant);
  connect(
      compare_, &CompareDock::controller_changed, this,
      [this](int index, const ControllerSettings& c) {
        if (index == 0) {
          sim_.post([c](SimulationWorker& w) { w.set_controller(c); });
        } else {
          sim_.post([index, c](SimulationWorker& w) { w.set_compared_controller(index - 1, c); });
        }
      });
  connect(compare_, &CompareDock::comparison_requested, this, &MainWindow::set_comparison);
  connect(compare_, &CompareDock::metrics_from_changed, this, [this] { update_compare_metrics(); });
  connect(compare_, &CompareDock::refused, this, &MainWindow::on_rejected);

  status_time_ = new QLabel;
  status_factor_ = new QLabel;
  status_steps_ = new QLabel;
  status_fps_ = new QLabel;
  status_fps_->setObjectName("frame_rate");
  for (QLabel* l : {status_time_, status_factor_, status_steps_, status_fps_}) {
    l->setMinimumWidth(150);
    statusBar()->addPermanentWidget(l);
  }
  statusBar()->addPermanentWidget(recording_->status_label());
}

void MainWindow::build_actions() {
  auto* bar = addToolBar("Run");
  bar->setObjectName("run");
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  run_ = bar->addAction(style()->standardIcon(QStyle::SP_MediaPlay), "Run");
  run_->setCheckable(true);
  run_->setShortcut(Qt::Key_Space);
  run_->setToolTip("Run or pause the simulation (Space)");
  connect(run_, &QAction::toggled, this, &MainWindow::set_running);
  step_ = bar->addAction(style()->standardIcon(QStyle::SP_MediaSeekForward), "Step");
  step_->setShortcut(Qt::Key_S);
  step_->setToolTip(QString("Advance %1 s while paused (S)").arg(kStep_s));
  connect(step_, &QAction::triggered, this, [this] {
    if (!status_.running) sim_.post([](SimulationWorker& w) { w.step_once(kStep_s); });
  });
  reset_ = bar->addAction(style()->standardIcon(QStyle::SP_MediaSkipBackward), "Reset");
  reset_->setShortcut(QKeySequence("Ctrl+R"));
  reset_->setToolTip("Back to t = 0 with the current settings (Ctrl+R)");
  connect(reset_, &QAction::triggered, this, &MainWindow::reset_run);
  bar->addAction(recording_->action());
  bar->addSeparator();

  bar->addWidget(new QLabel(" Speed "));
  speed_ = new QSlider(Qt::Horizontal);
  speed_->setRange(0, 100);
  speed_->setFixedWidth(150);
  speed_->setValue(pos_of(1.0));
  speed_->setToolTip("Simulated seconds per real second, 0.1× … 100×");
  bar->addWidget(speed_);
  speed_label_ = new QLabel(speed_text(1.0));
  speed_label_->setMinimumWidth(48);
  bar->addWidget(speed_label_);
  connect(speed_, &QSlider::valueChanged, this, [this](int pos) {
    const double s = speed_of(pos);
    speed_label_->setText(speed_text(s));
    sim_.post([s](SimulationWorker& w) { w.set_speed(s); });
  });
  bar->addSeparator();

  bar->addWidget(new QLabel(" Plot window "));
  window_s_ = new QDoubleSpinBox;
  window_s_->setRange(5.0, 3600.0);
  window_s_->setDecimals(0);
  window_s_->setSuffix(" s");
  window_s_->setValue(plots_->window_s());
  window_s_->setKeyboardTracking(false);
  window_s_->setToolTip("The plots scroll over the last this many seconds");
  bar->addWidget(window_s_);
  connect(window_s_, qOverload<double>(&QDoubleSpinBox::valueChanged), plots_,
          &PlotPanel::set_window_s);
  whole_run_ = new QCheckBox("Whole run");
  whole_run_->setToolTip("Show the run from t = 0 instead of a scrolling window");
  bar->addWidget(whole_run_);
  connect(whole_run_, &QCheckBox::toggled, plots_, &PlotPanel::set_whole_run);
  live_ = bar->addAction("Follow live");
  live_->setCheckable(true);
  live_->setChecked(true);
  live_->setToolTip(
      "Unchecked (or after a zoom or pan) the plots stop scrolling so you can inspect");
  connect(live_, &QAction::toggled, this, [this](bool on) { plots_->set_scrolling_paused(!on); });
  connect(plots_, &PlotPanel::scrolling_paused_changed, this, [this](bool paused) {
    live_->blockSignals(true);
    live_->setChecked(!paused);
    live_->blockSignals(false);
  });
  bar->addSeparator();
  QAction* reset_view = bar->addAction("Reset view");
  reset_view->setToolTip("Back to the front view of the arm (or double-click it)");
  connect(reset_view, &QAction::triggered, arm_, &ArmView::reset_view);

  // Menus.
  QMenu* file = menuBar()->addMenu("&File");
  QAction* open = file->addAction("&Open scenario…");
  open->setShortcut(QKeySequence::Open);
  connect(open, &QAction::triggered, this, [this] {
    if (!settle_unsaved("opening another")) return;
    const QString path =
        QFileDialog::getOpenFileName(this, "Open scenario", QFileInfo(file_->path()).path(),
                                     "Scenarios (*.json);;All files (*)");
    if (path.isEmpty()) return;
    QString error;
    if (!open_scenario(path, &error)) show_error("Cannot open the scenario", error);
  });
  recent_menu_ = file->addMenu("Open &recent");
  rebuild_recent_menu();
  connect(file_, &ScenarioFile::recent_changed, this, &MainWindow::rebuild_recent_menu);
  QAction* save = file->addAction("&Save scenario");
  save->setShortcut(QKeySequence::Save);
  QAction* save_as = file->addAction("Save scenario &as…");
  save_as->setShortcut(QKeySequence::SaveAs);
  auto save_to = [this](bool ask) {
    QString path = file_->path();
    if (ask || path.isEmpty()) {
      const QString suggestion =
          path.isEmpty() ? QString::fromStdString(scenario_.name) + ".json" : path;
      path = QFileDialog::getSaveFileName(this, "Save scenario", suggestion, "Scenarios (*.json)");
      if (path.isEmpty()) return;
      if (QFileInfo(path).suffix().isEmpty()) path += ".json";
    }
    QString error;
    if (!save_scenario(path, &error)) show_error("Cannot save the scenario", error);
  };
  connect(save, &QAction::triggered, this, [save_to] { save_to(false); });
  connect(save_as, &QAction::triggered, this, [save_to] { save_to(true); });
  file->addSeparator();
  auto add_csv_export = [this, file](const QString& text, bool visible_only) {
    QAction* a = file->addAction(text);
    connect(a, &QAction::triggered, this, [this, visible_only] {
      QString path = QFileDialog::getSaveFileName(
          this, "Export CSV", QString::fromStdString(scenario_.name) + ".csv", "CSV (*.csv)");
      if (path.isEmpty()) return;
      if (QFileInfo(path).suffix().isEmpty()) path += ".csv";
      QString error;
      if (!export_csv(path, visible_only, &error)) show_error("Cannot export the CSV log", error);
    });
    return a;
  };
  add_csv_export("Export CSV: &whole run…", false)->setShortcut(QKeySequence("Ctrl+E"));
  add_csv_export("Export CSV: &visible range…", true);
  QAction* figure = file->addAction("Export &figure (PNG, SVG, PDF)…");
  figure->setShortcut(QKeySequence("Ctrl+Shift+E"));
  connect(figure, &QAction::triggered, this, [this] {
    const auto e = ask_figure_export(this, QString::fromStdString(scenario_.name) + ".png");
    if (!e) return;
    QString error;
    const bool ok = e->whole_run ? export_run_figure(e->path, e->options, &error)
                                 : export_figure(e->path, e->options, &error);
    if (!ok) show_error("Cannot export the figure", error);
  });
  QAction* copy = file->addAction("&Copy plots to clipboard");
  copy->setShortcut(QKeySequence::Copy);
  connect(copy, &QAction::triggered, this, [this] {
    FigureOptions o;
    o.width_px = std::max(400, plots_->width());
    o.height_px = std::max(400, plots_->height());
    o.dpi = 96;
    QApplication::clipboard()->setImage(
        render_panel_image(*plots_, QString::fromStdString(scenario_.name), o));
    statusBar()->showMessage("Copied the plots as an image", 4000);
  });
  file->addAction(recording_->action());  // "Record video…" from the toolbar
  file->addSeparator();
  QAction* replay = file->addAction("&Replay a CSV log…");
  connect(replay, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Replay a CSV log", QString(),
                                                      "CSV logs (*.csv);;All files (*)");
    if (path.isEmpty()) return;
    QString error;
    if (!open_replay(path, &error)) show_error("Cannot replay the log", error);
  });
  file->addSeparator();
  QAction* quit = file->addAction("&Quit");
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);
  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = undo_->stack()->createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  undo->setToolTip(
      "Back to the settings before the last change (or before the last preset or file opened)");
  edit->addAction(undo);
  QAction* redo = undo_->stack()->createRedoAction(this, "&Redo");
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(redo);
  QMenu* sim = menuBar()->addMenu("&Simulation");
  sim->addAction(run_);
  sim->addAction(step_);
  sim->addAction(reset_);
  sim->addSeparator();
  run_past_end_ = sim->addAction("Run past the &end");
  run_past_end_->setCheckable(true);
  run_past_end_->setToolTip(
      "Off: the run pauses at the scenario's duration (duration_s). On: it goes on until "
      "paused");
  connect(run_past_end_, &QAction::toggled, this, [this](bool on) {
    QSettings().setValue("run_past_end", on);
    sim_.post([on](SimulationWorker& w) { w.set_run_past_end(on); });
  });
  run_past_end_->setChecked(QSettings().value("run_past_end", false).toBool());
  QMenu* presets_menu = menuBar()->addMenu("&Presets");
  for (const Preset& p : presets()) {
    const QString name = QString::fromUtf8(p.name.data(), static_cast<int>(p.name.size()));
    QString description;
    try {
      description = QString::fromStdString(smarm::load_preset(p.name).description);
    } catch (const ScenarioError&) {
    }
    QAction* a = presets_menu->addAction(name);
    a->setToolTip(description);
    a->setStatusTip(description);
    connect(a, &QAction::triggered, this, [this, name] {
      if (settle_unsaved("loading the preset " + name)) load_preset(name);
    });
  }
  presets_menu->setToolTipsVisible(true);
  QMenu* compare = menuBar()->addMenu("&Compare");
  QAction* pin = compare->addAction("&Pin this run as an overlay");
  pin->setShortcut(QKeySequence("Ctrl+P"));
  pin->setToolTip(
      "Keep the run so far as a faded trace (and a grey arm), then change gains and run again");
  connect(pin, &QAction::triggered, this, &MainWindow::pin_overlay);
  QAction* clear = compare->addAction("&Clear overlays");
  connect(clear, &QAction::triggered, this, &MainWindow::clear_overlays);
  compare->addSeparator();
  compare_action_ = compare->addAction("Compare &controllers");
  compare_action_->setCheckable(true);
  compare_action_->setShortcut(QKeySequence("Ctrl+K"));
  compare_action_->setToolTip(
      "Run up to four controllers side by side on identical plants with the same reference, "
      "from t = 0 (the Compare tab edits them and shows their metrics)");
  connect(compare_action_, &QAction::triggered, this, [this](bool on) {
    // The check mark follows what runs (show_scenario), not the click.
    compare_action_->setChecked(comparing());
    if (on == comparing()) return;
    set_comparison(
        on ? std::vector<ControllerSettings>{CompareDock::next_controller({scenario_.controller})}
           : std::vector<ControllerSettings>{});
  });
  QMenu* view = menuBar()->addMenu("&View");
  view->addAction(reset_view);
  view->addAction(live_);
  QAction* labels = view->addAction("&Label the parts");
  labels->setCheckable(true);
  labels->setToolTip(
      "Name the wire, the spring, the couplers, the end stop and θ_d in the 3D view");
  connect(labels, &QAction::toggled, this, [this](bool on) {
    QSettings().setValue("part_labels", on);
    arm_->set_part_labels(on);
  });
  labels->setChecked(QSettings().value("part_labels", true).toBool());
  arm_->set_part_labels(labels->isChecked());
  // Presentation: for the back of a lecture hall.
  view->addSeparator();
  QAction* full = view->addAction("&Full screen");
  full->setCheckable(true);
  full->setShortcut(QKeySequence(Qt::Key_F11));
  connect(full, &QAction::toggled, this, [this](bool on) { on ? showFullScreen() : showNormal(); });
  QMenu* show = view->addMenu("&Show");
  auto* shown = new QActionGroup(this);
  for (const auto& [text, key] :
       {std::pair{"Plots and 3D view", "both"}, std::pair{"Plots only", "plots"},
        std::pair{"3D view only", "scene"}}) {
    QAction* a = show->addAction(text);
    a->setCheckable(true);
    a->setData(QString(key));
    shown->addAction(a);
  }
  connect(shown, &QActionGroup::triggered, this,
          [this](QAction* a) { set_presentation(a->data().toString(), text_scale()); });
  QMenu* sizes = view->addMenu("&Text and line size");
  auto* sized = new QActionGroup(this);
  for (const double f : {1.0, 1.5, 2.0, 2.5}) {
    QAction* a = sizes->addAction(QString("%1 %").arg(f * 100.0, 0, 'f', 0));
    a->setCheckable(true);
    a->setData(f);
    sized->addAction(a);
  }
  connect(sized, &QActionGroup::triggered, this,
          [this](QAction* a) { set_presentation(shown_parts_, a->data().toDouble()); });
  // One plot large (double-click a plot does the same), or in a window of its own.
  QMenu* enlarge = view->addMenu("&Enlarge a plot");
  auto* enlarged = new QActionGroup(this);
  const auto& specs = time_plot_specs();
  for (int i = -1; i < static_cast<int>(specs.size()); ++i) {
    QAction* a = enlarge->addAction(i < 0 ? QString("All the plots")
                                          : specs[static_cast<std::size_t>(i)].name);
    a->setCheckable(true);
    a->setChecked(i < 0);
    a->setData(i);
    a->setShortcut(QKeySequence(QString("Ctrl+%1").arg(i + 1)));
    enlarged->addAction(a);
  }
  connect(enlarged, &QActionGroup::triggered, this, [this](QAction* a) {
    const int i = a->data().toInt();
    plots_->set_enlarged(i < 0 ? std::nullopt : std::optional<std::size_t>(i));
  });
  connect(plots_, &PlotPanel::enlarged_changed, this, [enlarged](std::optional<std::size_t> index) {
    const int i = index ? static_cast<int>(*index) : -1;
    for (QAction* a : enlarged->actions()) a->setChecked(a->data().toInt() == i);
  });
  QMenu* pop = view->addMenu("&Pop out a plot");
  for (int i = 0; i <= static_cast<int>(specs.size()); ++i) {
    const bool xy = i == static_cast<int>(specs.size());
    QAction* a =
        pop->addAction(xy ? QString("Hysteresis (X–Y)") : specs[static_cast<std::size_t>(i)].name);
    a->setToolTip(
        "Into a window of its own, to enlarge or move to another screen; closing "
        "it puts the plot back");
    connect(a, &QAction::triggered, this,
            [this, i, xy] { plots_->pop_out(xy ? PlotPanel::kXYPlot : i); });
  }
  pop->setToolTipsVisible(true);
  presentation_actions_ = {shown, sized};
  set_presentation(QSettings().value("presentation/show", "both").toString(),
                   QSettings().value("presentation/text_scale", 1.0).toDouble());
  QMenu* help = menuBar()->addMenu("&Help");
  QAction* quick = help->addAction("&Quick start");
  quick->setShortcut(QKeySequence::HelpContents);
  connect(quick, &QAction::triggered, this,
          [this] { show_help(this, "Quick start", quick_start_text()); });
  QAction* keys = help->addAction("&Keyboard shortcuts");
  connect(keys, &QAction::triggered, this,
          [this] { show_help(this, "Keyboard shortcuts", shortcuts_text()); });
  QMenu* lessons = help->addMenu("&Lessons");
  for (const Lesson& l : builtin_lessons()) {
    QAction* a = lessons->addAction(QString::fromStdString(l.title));
    a->setToolTip(QString::fromStdString(l.summary));
    connect(a, &QAction::triggered, this, [this, l] {
      if (settle_unsaved("starting the lesson")) open_lesson(l);
    });
  }
  lessons->setToolTipsVisible(true);
  lessons->addSeparator();
  QAction* lesson_file = lessons->addAction("Open a lesson &file…");
  connect(lesson_file, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open a lesson", QString(),
                                                      "Lessons (*.json *.md);;All files (*)");
    if (path.isEmpty()) return;
    try {
      const Lesson l = load_lesson_file(path.toStdString());
      if (settle_unsaved("starting the lesson")) open_lesson(l);
    } catch (const std::exception& e) {
      show_error("Cannot open the lesson", QString::fromUtf8(e.what()));
    }
  });
  help->addSeparator();
  QAction* about = help->addAction("&About SMArm Workbench");
  connect(about, &QAction::triggered, this,
          [this] { QMessageBox::about(this, "About SMArm Workbench", about_text()); });
}

QString MainWindow::shortcuts_text() const { return keyboard_shortcuts_text(*menuBar()); }

bool MainWindow::eventFilter(QObject* watched, QEvent* e) {
  // Space runs and pauses even while a number box has the focus (a number never has a
  // space); Esc leaves the box, dropping what was typed.
  if (e->type() == QEvent::KeyPress) {
    auto* key = static_cast<QKeyEvent*>(e);
    QAbstractSpinBox* box = nullptr;  // the key's receiver (the focus widget) or its box
    for (QWidget* w = qobject_cast<QWidget*>(watched); w && !box; w = w->parentWidget()) {
      box = qobject_cast<QAbstractSpinBox*>(w);
    }
    if (box && isAncestorOf(box) && key->modifiers() == Qt::NoModifier) {
      if (key->key() == Qt::Key_Space) {
        run_->toggle();
        return true;
      }
      if (key->key() == Qt::Key_Escape) {
        if (auto* d = qobject_cast<QDoubleSpinBox*>(box)) {
          const QSignalBlocker block(d);
          d->setValue(d->value());  // the text back to the value it has
        }
        box->clearFocus();
        return true;
      }
    }
  }
  return QMainWindow::eventFilter(watched, e);
}

std::vector<Lesson> MainWindow::builtin_lessons() { return LessonRunner::builtin(); }
void MainWindow::open_lesson(const Lesson& lesson) { lessons_->open(lesson); }
void MainWindow::lesson_next() { lessons_->next(); }
void MainWindow::lesson_back() { lessons_->back(); }
void MainWindow::close_lesson() { lessons_->close(); }

void MainWindow::fit_to(const QRect& available) {
  // 1440×880 where there is room; else the screen's available area, on it, with room for the
  // window manager's frame and title bar (not known before the window is shown).
  const QSize frame(16, 40);
  const QSize size(std::min(1440, available.width() - frame.width()),
                   std::min(880, available.height() - frame.height()));
  setMinimumSize(std::min(minimumSizeHint().width(), size.width()),
                 std::min(minimumSizeHint().height(), size.height()));
  resize(size);
  move(available.topLeft() +
       QPoint((available.width() - size.width()) / 2, (available.height() - size.height()) / 2));
}

void MainWindow::fit_dock_width() {
  // Never narrower than its controls: a spin box is never clipped (the tabs scroll down).
  const int scrollbar = style()->pixelMetric(QStyle::PM_ScrollBarExtent);
  settings_dock_->setMinimumWidth(
      std::max({330, controls_->minimumSizeHint().width() + scrollbar + 8,
                compare_->minimumSizeHint().width() + scrollbar + 8}));
}

void MainWindow::set_presentation(const QString& parts, double text_scale) {
  shown_parts_ = parts == "plots" || parts == "scene" ? parts : QString("both");
  const double scale = std::clamp(text_scale, 1.0, 2.5);
  scene_side_->setVisible(shown_parts_ != "plots");
  plot_side_->setVisible(shown_parts_ != "scene");
  arm_->set_text_scale(scale);
  plots_->set_text_scale(scale);
  // The menus and the dock too: the base font of the window, scaled.
  QFont f = QApplication::font();
  f.setPointSizeF(base_point_size_ * scale);
  setFont(f);
  fit_dock_width();
  QSettings().setValue("presentation/show", shown_parts_);
  QSettings().setValue("presentation/text_scale", scale);
  for (QActionGroup* g : presentation_actions_) {
    for (QAction* a : g->actions()) {
      a->setChecked(a->data().type() == QVariant::String ? a->data().toString() == shown_parts_
                                                         : a->data().toDouble() == scale);
    }
  }
}

double MainWindow::text_scale() const { return arm_->text_scale(); }

void MainWindow::set_running(bool running) {
  if (running && replaying()) leave_replay();  // back to the run the replay interrupted
  run_->blockSignals(true);
  run_->setChecked(running);
  run_->setText(running ? "Pause" : "Run");
  run_->setIcon(style()->standardIcon(running ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  run_->blockSignals(false);
  step_->setEnabled(!running);
  status_.running = running;
  sim_.post([running](SimulationWorker& w) { w.set_running(running); });
}

void MainWindow::set_speed(double factor) {
  speed_->setValue(pos_of(std::clamp(factor, 0.1, 100.0)));
}

void MainWindow::set_plot_window(double seconds) { window_s_->setValue(seconds); }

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

void MainWindow::send_plant(const PlantParameters& p) {
  if (const auto errors = validate(p); !errors.empty()) {
    on_rejected(QString::fromStdString(errors.front().field + ": " + errors.front().message));
    show_scenario(scenario_);
    return;
  }
  sim_.post([p](SimulationWorker& w) { w.set_plant_parameters(p); });
}

void MainWindow::set_comparison(const std::vector<ControllerSettings>& others) {
  if (replay_) {
    on_rejected("leave the replay first (Run goes back to the simulation)");
    return;
  }
  sim_.post([others](SimulationWorker& w) { w.set_comparison(others); });
}

void MainWindow::show_scenario(const Scenario& s) {
  controls_->set_scenario_silently(s);
  compare_->set_comparison_silently(
      s.compare.empty() ? std::vector<ControllerSettings>{s.controller} : s.compare);
  if (compare_action_) compare_action_->setChecked(s.compare.size() >= kMinCompared);
  parameters_->set_parameters_silently(s.plant);
  plots_->set_scenario(s);
  arm_->set_plant(s.plant);
  update_compared_plots();
  update_title();
}

void MainWindow::update_compared_plots() {
  const std::vector<std::string> labels =
      comparing() && !replay_ ? comparison_labels(scenario_.compare) : std::vector<std::string>{};
  if (labels == plotted_labels_) return;
  // Entering Compare mode shows its tab: the controllers and their metrics.
  if (plotted_labels_.empty() && !labels.empty()) settings_tabs_->setCurrentIndex(2);
  plotted_labels_ = labels;
  std::vector<PlotPanel::ComparedTrace> others;
  for (std::size_t i = 1; i < labels.size(); ++i) {
    others.push_back(
        {runs_.shared_companion(i - 1), QString::fromStdString(labels[i]), comparison_colour(i)});
  }
  plots_->set_compared(labels.empty() ? QString() : QString::fromStdString(labels.front()),
                       comparison_colour(0), std::move(others));
  update_compare_metrics();
}

void MainWindow::update_compare_metrics() {
  metrics_clock_.restart();
  if (!comparing()) return;
  const double from = compare_->metrics_from_s();
  const double whole_from = runs_.whole_from_s(scenario_);
  auto metrics_of = [from, whole_from](const RunHistory& h) -> std::optional<RunMetrics> {
    try {
      // Over whole samples only: the thinned older part is no uniform grid to integrate on.
      return compute_metrics(h.whole_samples(), std::max(from, whole_from));
    } catch (const std::invalid_argument&) {  // no sample in the window yet
      return std::nullopt;
    }
  };
  std::vector<std::optional<RunMetrics>> m{metrics_of(runs_.own())};
  for (std::size_t i = 0; i + 1 < scenario_.compare.size(); ++i) {
    m.push_back(metrics_of(runs_.companion(i)));
  }
  compare_->set_metrics(m);
}

void MainWindow::update_title() {
  QString title = QString::fromStdString(scenario_.name);
  if (replay_) title = "replay of " + QFileInfo(replay_->path).fileName();
  setWindowTitle(QString("SMArm Workbench — %1%2").arg(title, modified() && !replay_ ? " *" : ""));
}

bool MainWindow::modified() const { return file_->modified(scenario_); }

const QString& MainWindow::current_file() const { return file_->path(); }

void MainWindow::on_status(const WorkerStatus& st) {
  status_ = st;
  status_time_->setText(QString("t = %1 s").arg(st.sim_time_s, 0, 'f', 2));
  status_factor_->setText(
      st.running ? QString("speed %1 (asked %2)")
                       .arg(speed_text(st.achieved_factor), speed_text(st.requested_factor))
                 : QString("paused"));
  status_steps_->setText(QString("solver steps %1").arg(st.solver_steps));
}

void MainWindow::on_restarted(const Scenario& s) {
  leave_replay();  // first: the run it brings back is the one to replace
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
  compare_->set_metrics_from_silently(s.metrics_from_s);
  show_scenario(s);
  if (runs_.own().empty()) {
    // Paused at t = 0: the arm, its readouts and its banners show the new run's start, not
    // the old run's end.
    try {
      Scenario own = s;
      own.compare.clear();
      arm_->set_state(arm_state_of(Simulator(own).current_sample()));
    } catch (const std::exception&) {  // the worker accepted it: this does not happen
    }
  }
  plots_->set_scrolling_paused(false);
  plots_->refresh();
}

void MainWindow::on_applied(const Scenario& s, double t_s) {
  if (changes_.record(scenario_, s, t_s) && !replay_) plots_->set_markers(changes_.markers());
  undo_->applied(scenario_, s);
  scenario_ = s;
  show_scenario(s);
  ++applied_changes_;
}

void MainWindow::on_failed(const QString& message) {
  failure_ = message;
  set_running(false);
  statusBar()->showMessage(message);
  auto* box =
      new QMessageBox(QMessageBox::Warning, "Simulation paused", message, QMessageBox::Ok, this);
  box->setInformativeText("Change a setting and press Run to go on, or Reset to start again.");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::on_rejected(const QString& message) {
  statusBar()->showMessage("Not applied: " + message, 8000);
  show_scenario(scenario_);
}

void MainWindow::drain_samples() {
  if (runs_.drain()) {
    statusBar()->showMessage(
        QString("The history keeps its last %1 samples whole; older ones are thinned to "
                "their extremes for the plots (export CSV before if you need them all)")
            .arg(runs_.own().whole_capacity()),
        15000);
  }
  if (!replay_ && comparing() && metrics_clock_.elapsed() > 500) update_compare_metrics();
  if (!runs_.own().empty()) controls_->set_live_reference(runs_.own().latest().theta_ref_deg);
  update_arm();
  plots_->refresh();
  update_scrubber();
}

ArmState MainWindow::arm_state_of(const Sample& s) {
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

void MainWindow::update_arm() {
  if (runs_.own().empty()) return;
  const auto& samples = runs_.own().samples();
  std::size_t i = samples.size() - 1;
  if (cursor_) i = std::min(i, runs_.own().lower_index(*cursor_ - 1e-9));
  const Sample& s = samples[i];
  ArmState a = arm_state_of(s);
  a.bar_top_C = runs_.peak_temperature_C();
  a.overlay_theta_deg = pinned_.latest_theta_at(s.t_s);
  if (comparing() && !replay_ && plotted_labels_.size() == scenario_.compare.size()) {
    a.own_colour = comparison_colour(0);
    a.own_label = QString::fromStdString(plotted_labels_.front());
    // Each compared arm where its run was at the same time (or its last, if it is behind).
    for (std::size_t k = 0; k + 1 < scenario_.compare.size(); ++k) {
      const RunHistory& h = runs_.companion(k);
      if (h.empty()) continue;
      const std::size_t j = std::min(h.size() - 1, h.lower_index(s.t_s - 1e-9));
      a.compared.push_back({h.samples()[j].theta_deg, comparison_colour(k + 1),
                            QString::fromStdString(plotted_labels_.at(k + 1))});
    }
  }
  arm_->set_state(a);
}

void MainWindow::update_scrubber() {
  const auto& s = runs_.own().samples();
  if (scrubber_->isSliderDown()) return;
  scrubber_->blockSignals(true);
  if (s.empty() || !cursor_) {
    scrubber_->setValue(10000);
  } else {
    const double span = std::max(1e-9, s.back().t_s - s.front().t_s);
    scrubber_->setValue(static_cast<int>(std::lround((*cursor_ - s.front().t_s) / span * 10000.0)));
  }
  scrubber_->blockSignals(false);
  scrub_label_->setText(cursor_ ? QString("t = %1 s").arg(*cursor_, 0, 'f', 2) : QString("live"));
  live_button_->setEnabled(cursor_.has_value() && !replay_);
}

void MainWindow::scrub_to(double t_s) {
  if (runs_.own().empty()) return;
  cursor_ = std::clamp(t_s, runs_.own().samples().front().t_s, runs_.own().samples().back().t_s);
  plots_->set_cursor(cursor_);
  update_arm();
  update_scrubber();
}

void MainWindow::resume_live() {
  if (replay_) return;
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
  return replay_ ? replay_->markers : changes_.markers();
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
    return export_->run_figure(path, options, scenario_, replay_ ? replay_->scenario : scenario_,
                               shown_changes());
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
  set_running(false);
  // The run goes aside while the log plays, and comes back when the replay ends.
  runs_.show_log(log.samples);
  plots_->set_scenario(log.scenario);
  arm_->set_plant(log.scenario.plant);
  play_button_->setVisible(true);
  const std::size_t n = log.samples.size();
  const double start = log.samples.front().t_s;
  replay_ = std::move(log);
  plots_->set_markers(replay_->markers);
  update_compared_plots();  // a log is one run: the compared ones step aside
  scrub_to(start);
  update_title();
  statusBar()->showMessage(
      QString("Replaying %1 (%2 samples): press Play; Run goes back to the simulation")
          .arg(csv_path)
          .arg(n));
  return true;
}

void MainWindow::set_replay_playing(bool playing) {
  if (!replay_) return;
  replay_clock_.set_playing(playing);
  play_button_->blockSignals(true);
  play_button_->setChecked(playing);
  play_button_->setText(playing ? "❚❚ Pause" : "▶ Play");
  play_button_->blockSignals(false);
}

void MainWindow::leave_replay() {
  if (!replay_) return;
  replay_.reset();
  runs_.show_run();
  replay_clock_.set_playing(false);
  play_button_->setVisible(false);
  play_button_->setChecked(false);
  cursor_.reset();
  plots_->set_cursor(std::nullopt);
  plots_->set_scenario(scenario_);
  plots_->set_markers(changes_.markers());
  arm_->set_plant(scenario_.plant);
  update_compared_plots();
  update_title();
}

void MainWindow::rebuild_recent_menu() {
  recent_menu_->clear();
  const QStringList recent = file_->recent();
  for (const QString& path : recent) {
    QAction* a = recent_menu_->addAction(QFileInfo(path).fileName());
    a->setToolTip(path);
    connect(a, &QAction::triggered, this, [this, path] {
      if (!settle_unsaved("opening another")) return;
      QString error;
      if (!open_scenario(path, &error)) show_error("Cannot open the scenario", error);
    });
  }
  recent_menu_->setEnabled(!recent.isEmpty());
}

void MainWindow::show_error(const QString& title, const QString& message) {
  statusBar()->showMessage(message, 10000);
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setInformativeText("Nothing was changed.");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

bool MainWindow::settle_unsaved(const QString& what) {
  if (!modified() || replay_) return true;
  QMessageBox box(QMessageBox::Question, "Unsaved changes",
                  QString("The scenario “%1” has changes that are not saved. Save them before %2?")
                      .arg(QString::fromStdString(scenario_.name), what),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setObjectName("unsaved_changes");
  box.setDefaultButton(QMessageBox::Save);
  const int answer = box.exec();
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) {
    QString path = file_->path();
    if (path.isEmpty()) {
      path = QFileDialog::getSaveFileName(this, "Save scenario",
                                          QString::fromStdString(scenario_.name) + ".json",
                                          "Scenarios (*.json)");
    }
    QString error;
    if (path.isEmpty() || !save_scenario(path, &error)) {
      if (!error.isEmpty()) show_error("Cannot save the scenario", error);
      return false;
    }
  }
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (recording_->active()) {
    // Closing ends the recording as pressing Record again would: the video is saved.
    QString error;
    if (!stop_recording(&error)) {
      show_error("Cannot save the recording", error);
      e->ignore();
      return;
    }
  }
  if (settle_unsaved("closing")) {
    e->accept();
  } else {
    e->ignore();
  }
}

void MainWindow::on_frame() {
  if (replay_ && replay_clock_.playing() && cursor_ && !runs_.own().empty()) {
    cursor_ = replay_clock_.advance(*cursor_, runs_.own().samples().back().t_s,
                                    speed_of(speed_->value()));
    plots_->set_cursor(cursor_);
    if (!replay_clock_.playing()) set_replay_playing(false);
  }
  drain_samples();
  ++frames_;
  const double elapsed = fps_clock_.elapsed() / 1000.0;
  if (elapsed >= 1.0) {
    fps_ = frames_ / elapsed;
    frames_ = 0;
    fps_clock_.restart();
    // How smoothly the run animates: shown while it runs (paused, the window only redraws).
    status_fps_->setText(status_.running ? QString("%1 fps").arg(fps_, 0, 'f', 0) : QString());
  }
}

void MainWindow::run_until(double t_s) {
  set_running(false);
  // In pieces of half what a sample buffer holds, each drained into the history: the
  // history then has the whole run (thinned where long), not only the buffer's last samples.
  const double piece_s =
      0.5 * static_cast<double>(SimulationThread::kBufferSamples) / scenario_.output_rate_hz;
  double next = t_s;
  do {
    next = std::min(t_s, status_.sim_time_s + piece_s);
    sim_.run_until(next);
    QApplication::processEvents();  // the worker's status, and a failure if one came
    drain_samples();
  } while (next < t_s && status_.sim_time_s >= next - 1e-9 * std::max(1.0, next));
}

QImage MainWindow::render_window() { return render_widget(this); }

QImage MainWindow::render_widget(QWidget* widget) {
  // No event loop here: a recording grabs from a timer, and an event handled inside the grab
  // (the Stop click) would change the recording under it. Headless callers settle first.
  const qreal ratio = widget->devicePixelRatioF();
  QImage image(widget->size() * ratio, QImage::Format_ARGB32_Premultiplied);
  image.setDevicePixelRatio(ratio);
  image.fill(widget->palette().window().color());
  // The widgets without the 3D view, which is drawn once, from its framebuffer: painted as a
  // widget it would render its scene a second time and still lack the QPainter overlay.
  const bool gl = arm_->isVisible() && (widget == arm_ || widget->isAncestorOf(arm_));
  const QRect gl_rect(gl ? arm_->mapTo(widget, QPoint(0, 0)) : QPoint(), arm_->size());
  QRegion region(widget->rect());
  if (gl) region -= gl_rect;
  if (!region.isEmpty()) widget->render(&image, QPoint(), region);
  if (gl) {
    QPainter p(&image);
    p.drawImage(gl_rect, arm_->grabFramebuffer());
  }
  return image;
}

QImage MainWindow::render_part(RecordPart part) {
  switch (part) {
    case RecordPart::scene:
      return render_widget(scene_side_);
    case RecordPart::plots:
      return render_widget(plots_);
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
