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
#include "ui/window/error_box.hpp"
#include "ui/window/file_commands.hpp"
#include "ui/window/run_export.hpp"

namespace smarm::ui {
namespace {

constexpr int kFrameInterval_ms = 16;  // redraw at up to 60 fps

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
  connect(
      recording_, &RecordingControl::failed, this,
      [this](const QString& title, const QString& message) { show_error(this, title, message); });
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
  toolbar_ = new RunToolbar(recording_->action(), plots_, arm_, this);
  addToolBar(toolbar_);
  connect(toolbar_, &RunToolbar::running_toggled, this, &MainWindow::set_running);
  connect(toolbar_, &RunToolbar::step_requested, this, [this](double dt_s) {
    if (!status_.running) sim_.post([dt_s](SimulationWorker& w) { w.step_once(dt_s); });
  });
  connect(toolbar_, &RunToolbar::reset_requested, this, &MainWindow::reset_run);
  connect(toolbar_, &RunToolbar::speed_changed, this,
          [this](double s) { sim_.post([s](SimulationWorker& w) { w.set_speed(s); }); });
  files_ = std::make_unique<FileCommands>(*this);
  menus_ = new WindowMenus(
      *this, {files_.get(), toolbar_, recording_->action(), undo_->stack(), file_, &sim_});
  set_presentation(QSettings().value("presentation/show", "both").toString(),
                   QSettings().value("presentation/text_scale", 1.0).toDouble());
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
        toolbar_->run()->toggle();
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
  if (menus_) menus_->show_presentation(shown_parts_, scale);
}

double MainWindow::text_scale() const { return arm_->text_scale(); }

void MainWindow::set_running(bool running) {
  if (running && replaying()) leave_replay();  // back to the run the replay interrupted
  toolbar_->show_running(running);
  status_.running = running;
  sim_.post([running](SimulationWorker& w) { w.set_running(running); });
}

void MainWindow::set_speed(double factor) { toolbar_->set_speed(factor); }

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
  if (menus_) menus_->compare()->setChecked(s.compare.size() >= kMinCompared);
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
    e->accept();
  } else {
    e->ignore();
  }
}

void MainWindow::on_frame() {
  if (replay_ && replay_clock_.playing() && cursor_ && !runs_.own().empty()) {
    cursor_ = replay_clock_.advance(*cursor_, runs_.own().samples().back().t_s, toolbar_->speed());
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
