#include "ui/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QScrollArea>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <algorithm>
#include <cmath>

#include "core/presets.hpp"
#include "ui/arm_view.hpp"
#include "ui/control_dock.hpp"
#include "ui/parameter_editor.hpp"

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

}  // namespace

MainWindow::MainWindow(const Scenario& scenario, bool start_running, QWidget* parent)
    : QMainWindow(parent), scenario_(scenario) {
  worker_ = new SimulationWorker(scenario, &buffer_);
  worker_->moveToThread(&thread_);
  connect(worker_, &SimulationWorker::status, this, &MainWindow::on_status);
  connect(worker_, &SimulationWorker::restarted, this, &MainWindow::on_restarted);
  connect(worker_, &SimulationWorker::applied, this, &MainWindow::on_applied);
  connect(worker_, &SimulationWorker::failed, this, &MainWindow::on_failed);
  connect(worker_, &SimulationWorker::rejected, this, &MainWindow::on_rejected);
  thread_.setObjectName("simulation");
  thread_.start();
  post([](SimulationWorker& w) { w.start_timer(); });

  build_layout();
  build_actions();
  show_scenario(scenario_);
  resize(1440, 880);

  frame_timer_ = new QTimer(this);
  connect(frame_timer_, &QTimer::timeout, this, &MainWindow::on_frame);
  frame_timer_->start(kFrameInterval_ms);
  fps_clock_.start();
  set_running(start_running);
}

MainWindow::~MainWindow() {
  frame_timer_->stop();
  // The worker and its timer belong to the simulation thread: delete them there.
  SimulationWorker* w = worker_;
  QMetaObject::invokeMethod(
      w, [w] { delete w; }, Qt::BlockingQueuedConnection);
  worker_ = nullptr;
  thread_.quit();
  thread_.wait();
}

template <typename F>
void MainWindow::post(F&& f) {
  SimulationWorker* w = worker_;
  QMetaObject::invokeMethod(
      w, [w, f = std::forward<F>(f)]() mutable { f(*w); }, Qt::QueuedConnection);
}

void MainWindow::build_layout() {
  arm_ = new ArmView;
  plots_ = new PlotPanel(&history_);
  auto* left = new QSplitter(Qt::Vertical);
  left->addWidget(arm_);
  left->addWidget(plots_->xy_widget());
  left->setStretchFactor(0, 3);
  left->setStretchFactor(1, 2);
  auto* centre = new QSplitter(Qt::Horizontal);
  centre->addWidget(left);
  centre->addWidget(plots_);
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
  auto* tabs = new QTabWidget;
  tabs->addTab(scroll, "Controls");
  tabs->addTab(parameters_, "Plant parameters");
  auto* dock = new QDockWidget("Settings", this);
  dock->setObjectName("settings");
  dock->setWidget(tabs);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  dock->setMinimumWidth(330);
  addDockWidget(Qt::LeftDockWidgetArea, dock);

  connect(controls_, &ControlDock::gains_changed, this, [this](const ControllerParameters& g) {
    post([g](SimulationWorker& w) { w.set_controller_parameters(g); });
  });
  connect(controls_, &ControlDock::controller_changed, this, [this](const ControllerSettings& c) {
    post([c](SimulationWorker& w) { w.set_controller(c); });
  });
  connect(controls_, &ControlDock::reference_changed, this,
          [this](const SignalSpec& r) { post([r](SimulationWorker& w) { w.set_reference(r); }); });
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
  connect(controls_, &ControlDock::safety_changed, this, [this](const SafetyLimits& l) {
    plots_->set_safety_limits(l);
    arm_->set_safety_limits(l.max_temperature_C, l.max_stress_MPa);
  });
  connect(parameters_, &ParameterEditor::parameters_changed, this, &MainWindow::send_plant);

  status_time_ = new QLabel;
  status_factor_ = new QLabel;
  status_steps_ = new QLabel;
  status_fps_ = new QLabel;
  for (QLabel* l : {status_time_, status_factor_, status_steps_, status_fps_}) {
    l->setMinimumWidth(150);
    statusBar()->addPermanentWidget(l);
  }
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
    if (!status_.running) post([](SimulationWorker& w) { w.step_once(kStep_s); });
  });
  reset_ = bar->addAction(style()->standardIcon(QStyle::SP_MediaSkipBackward), "Reset");
  reset_->setShortcut(QKeySequence("Ctrl+R"));
  reset_->setToolTip("Back to t = 0 with the current settings (Ctrl+R)");
  connect(reset_, &QAction::triggered, this, &MainWindow::reset_run);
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
    post([s](SimulationWorker& w) { w.set_speed(s); });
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
  QAction* quit = file->addAction("&Quit");
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);
  QMenu* sim = menuBar()->addMenu("&Simulation");
  sim->addAction(run_);
  sim->addAction(step_);
  sim->addAction(reset_);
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
    connect(a, &QAction::triggered, this, [this, name] { load_preset(name); });
  }
  presets_menu->setToolTipsVisible(true);
  QMenu* view = menuBar()->addMenu("&View");
  view->addAction(reset_view);
  view->addAction(live_);
  QMenu* help = menuBar()->addMenu("&Help");
  QAction* about = help->addAction("&About SMArm Workbench");
  connect(about, &QAction::triggered, this, [this] {
    QMessageBox::about(this, "About SMArm Workbench",
                       QString("<b>SMArm Workbench %1</b><p>A one-joint arm pulled by a "
                               "shape-memory-alloy wire, and the adaptive controller of "
                               "“Adaptive Control of Robotic arm with Hysteretic Joint”.</p>"
                               "<p>3D view: left drag orbits, right drag zooms, middle drag pans, "
                               "double-click resets. Plots: drag a box to zoom, right-click to "
                               "zoom out, middle drag pans, the wheel zooms.</p>")
                           .arg(SMARM_VERSION));
  });
}

void MainWindow::set_running(bool running) {
  run_->blockSignals(true);
  run_->setChecked(running);
  run_->setText(running ? "Pause" : "Run");
  run_->setIcon(style()->standardIcon(running ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  run_->blockSignals(false);
  step_->setEnabled(!running);
  status_.running = running;
  post([running](SimulationWorker& w) { w.set_running(running); });
}

void MainWindow::set_speed(double factor) {
  speed_->setValue(pos_of(std::clamp(factor, 0.1, 100.0)));
}

void MainWindow::set_plot_window(double seconds) { window_s_->setValue(seconds); }

void MainWindow::reset_run() {
  post([](SimulationWorker& w) { w.reset(); });
}

void MainWindow::load_preset(const QString& name) {
  try {
    const Scenario s = smarm::load_preset(name.toStdString());
    post([s](SimulationWorker& w) { w.load_scenario(s); });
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
  post([p](SimulationWorker& w) { w.set_plant_parameters(p); });
}

void MainWindow::show_scenario(const Scenario& s) {
  controls_->set_scenario_silently(s);
  parameters_->set_parameters_silently(s.plant);
  plots_->set_scenario(s);
  arm_->set_plant(s.plant);
  update_title();
}

void MainWindow::update_title() {
  setWindowTitle(QString("SMArm Workbench — %1").arg(QString::fromStdString(scenario_.name)));
}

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
  buffer_.clear();
  history_.clear();
  scenario_ = s;
  show_scenario(s);
  plots_->set_scrolling_paused(false);
  plots_->refresh();
}

void MainWindow::on_applied(const Scenario& s) {
  scenario_ = s;
  show_scenario(s);
  ++applied_changes_;
}

void MainWindow::on_failed(const QString& message) {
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
  auto fresh = buffer_.take_all();
  if (!fresh.empty()) history_.append(fresh);
  if (!history_.empty()) {
    const Sample& s = history_.latest();
    arm_->set_state(
        {s.theta_deg, s.theta_ref_deg, s.temperature_C, s.stress_MPa, s.voltage_V, s.t_s});
  }
  plots_->refresh();
}

void MainWindow::on_frame() {
  drain_samples();
  ++frames_;
  const double elapsed = fps_clock_.elapsed() / 1000.0;
  if (elapsed >= 1.0) {
    fps_ = frames_ / elapsed;
    frames_ = 0;
    fps_clock_.restart();
    status_fps_->setText(QString("%1 fps").arg(fps_, 0, 'f', 0));
  }
}

void MainWindow::run_until(double t_s) {
  set_running(false);
  SimulationWorker* w = worker_;
  QMetaObject::invokeMethod(
      w, [w, t_s] { w->run_until(t_s); }, Qt::BlockingQueuedConnection);
  QApplication::processEvents();
  drain_samples();
}

QImage MainWindow::render_window() {
  QApplication::processEvents();
  QImage image = grab().toImage();
  // QWidget::grab() drops what paintGL() paints with QPainter; the framebuffer has it.
  const QImage gl = arm_->grabFramebuffer();
  QPainter p(&image);
  const QPoint at = arm_->mapTo(this, QPoint(0, 0));
  p.drawImage(QRect(at, arm_->size()), gl);
  return image;
}

}  // namespace smarm::ui
