#include "ui/window/window_menus.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QUndoStack>

#include "core/scenario/presets.hpp"
#include "ui/panels/compare_dock.hpp"
#include "ui/plots/figure.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/plots/plot_specs.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/session/scenario_file.hpp"
#include "ui/session/simulation_thread.hpp"
#include "ui/window/error_box.hpp"
#include "ui/window/file_commands.hpp"
#include "ui/window/help_text.hpp"
#include "ui/window/main_window.hpp"
#include "ui/window/pause_at_dialog.hpp"
#include "ui/window/run_toolbar.hpp"

namespace smarm::ui {

WindowMenus::WindowMenus(MainWindow& window, const Parts& parts)
    : QObject(&window), window_(window), parts_(parts) {
  add_menus(window.menuBar(), table());
  rebuild_recent();
  connect(parts.file, &ScenarioFile::recent_changed, this, &WindowMenus::rebuild_recent);
  connect(window.plot_panel(), &PlotPanel::enlarged_changed, this,
          [this](std::optional<std::size_t> index) {
            const int i = index ? static_cast<int>(*index) : -1;
            for (QAction* a : enlarged_->actions()) a->setChecked(a->data().toInt() == i);
          });
}

std::vector<MenuItem> WindowMenus::table() {
  FileCommands* files = parts_.files;
  RunToolbar& bar = *parts_.toolbar;
  QAction* undo = parts_.undo->createUndoAction(this, "&Undo");
  QAction* redo = parts_.undo->createRedoAction(this, "&Redo");
  return {
      {.text = "&File",
       .items = {{.text = "&Open scenario…",
                  .shortcut = QKeySequence::Open,
                  .triggered = [files] { files->open(); }},
                 {.text = "Open &recent", .keep_menu = &recent_},
                 {.text = "&Save scenario",
                  .shortcut = QKeySequence::Save,
                  .triggered = [files] { files->save(false); }},
                 {.text = "Save scenario &as…",
                  .shortcut = QKeySequence::SaveAs,
                  .triggered = [files] { files->save(true); }},
                 {},
                 {.text = "Open sess&ion…",
                  .tip = "A saved session: the run re-simulated to where it was saved, paused, "
                         "as it was shown; Run continues it",
                  .triggered = [files] { files->open_session(); }},
                 {.text = "Save sessio&n…",
                  .tip = "The scenario and the run so far (its changes, markers, compared and "
                         "pinned runs, view) in one file, to continue later exactly",
                  .triggered = [files] { files->save_session(); }},
                 {},
                 {.text = "Export CSV: &whole run…",
                  .shortcut = QKeySequence("Ctrl+E"),
                  .triggered = [files] { files->export_csv(false); }},
                 {.text = "Export CSV: &visible range…",
                  .triggered = [files] { files->export_csv(true); }},
                 {.text = "Export &figure (PNG, SVG, PDF)…",
                  .shortcut = QKeySequence("Ctrl+Shift+E"),
                  .triggered = [files] { files->export_figure(); }},
                 {.text = "&Copy plots to clipboard",
                  .shortcut = QKeySequence::Copy,
                  .triggered = [this] { copy_plots(); }},
                 {.shared = parts_.record},  // "Record video…" from the toolbar
                 {},
                 {.text = "&Replay a CSV log…", .triggered = [files] { files->replay(); }},
                 {.text = "Fit to a lo&g…",
                  .tip = "Fit plant parameters so the model matches a measured log, each value "
                         "with its 95 % interval (docs/identification.md)",
                  .triggered = [files] { files->fit_to_log(); }},
                 {},
                 {.text = "&Quit",
                  .shortcut = QKeySequence::Quit,
                  .triggered = [this] { window_.close(); }}}},
      {.text = "&Edit",
       .items = {{.shortcut = QKeySequence::Undo,
                  .tip = "Back to the settings before the last change (or before the last "
                         "preset or file opened)",
                  .shared = undo},
                 {.shortcut = QKeySequence::Redo, .shared = redo}}},
      {.text = "&Simulation",
       .items = {{.shared = bar.run()},
                 {.shared = bar.step()},
                 {.shared = bar.reset()},
                 {.text = "Pause &at…",
                  .tip = "Pause the run at a simulated time you give (its sample there is the "
                         "last drawn)",
                  .triggered = [this] { pause_at(); }},
                 {},
                 {.text = "Run past the &end",
                  .tip = "Off: the run pauses at the scenario's duration (duration_s). On: it "
                         "goes on until paused",
                  .remembered = "run_past_end",
                  .toggled =
                      [sim = parts_.sim](bool on) {
                        sim->post([on](SimulationWorker& w) { w.set_run_past_end(on); });
                      },
                  .keep = &run_past_end_}}},
      {.text = "&Presets", .items = preset_items(), .tips_shown = true},
      {.text = "&Compare",
       .items = {{.text = "&Pin this run as an overlay",
                  .shortcut = QKeySequence("Ctrl+P"),
                  .tip = "Keep the run so far as a faded trace (and a grey arm), then change "
                         "gains and run again",
                  .triggered = [this] { window_.pin_overlay(); }},
                 {.text = "&Clear overlays", .triggered = [this] { window_.clear_overlays(); }},
                 {},
                 {.text = "Compare &controllers",
                  .shortcut = QKeySequence("Ctrl+K"),
                  .tip = "Run up to four controllers side by side on identical plants with the "
                         "same reference, from t = 0 (the Compare tab edits them and shows "
                         "their metrics)",
                  .checkable = true,
                  .triggered =
                      [this] {
                        // The check mark follows what runs (show_scenario), not the click.
                        const bool on = compare_->isChecked();
                        compare_->setChecked(window_.comparing());
                        if (on == window_.comparing()) return;
                        window_.set_comparison(
                            on ? std::vector<ControllerSettings>{CompareDock::next_controller(
                                     {window_.scenario().controller})}
                               : std::vector<ControllerSettings>{});
                      },
                  .keep = &compare_}}},
      {.text = "&Rig",
       .items = {{.shared = parts_.rig_connect}, {.shared = parts_.rig_disconnect}}},
      {.text = "&View", .items = view_items()},
      {.text = "&Help",
       .items = {
           {.text = "&Quick start",
            .shortcut = QKeySequence::HelpContents,
            .triggered = [this] { show_help(&window_, "Quick start", quick_start_text()); }},
           {.text = "&Keyboard shortcuts",
            .triggered =
                [this] { show_help(&window_, "Keyboard shortcuts", window_.shortcuts_text()); }},
           {.text = "&Lessons", .items = lesson_items(), .tips_shown = true},
           {.text = "&Model",
            .shortcut = QKeySequence("Ctrl+M"),
            .tip = "The equations the core integrates, each symbol with its unit and present value",
            .triggered = [this] { window_.show_model(); },
            .keep = &model_},
           {},
           {.text = "&About SMArm Workbench", .triggered = [this] {
              QMessageBox::about(&window_, "About SMArm Workbench", about_text());
            }}}}};
}

std::vector<MenuItem> WindowMenus::preset_items() {
  std::vector<MenuItem> items;
  for (const Preset& p : presets()) {
    const QString name = QString::fromUtf8(p.name.data(), static_cast<int>(p.name.size()));
    QString description;
    try {
      description = QString::fromStdString(smarm::load_preset(p.name).description);
    } catch (const ScenarioError&) {
    }
    items.push_back(
        {.text = name, .tip = description, .status_tip = description, .triggered = [this, name] {
           if (parts_.files->settle_unsaved("loading the preset " + name)) {
             window_.load_preset(name);
           }
         }});
  }
  return items;
}

std::vector<MenuItem> WindowMenus::view_items() {
  RunToolbar& bar = *parts_.toolbar;
  PlotPanel* plots = window_.plot_panel();
  // Presentation, for the back of a lecture hall: what is shown, and how large.
  std::vector<MenuItem> shown;
  for (const auto& [text, key] :
       {std::pair{"Plots and 3D view", "both"}, std::pair{"Plots only", "plots"},
        std::pair{"3D view only", "scene"}}) {
    shown.push_back({.text = text,
                     .checkable = true,
                     .data = QString(key),
                     .triggered = [this, k = QString(key)] {
                       window_.set_presentation(k, window_.text_scale());
                     }});
  }
  std::vector<MenuItem> sizes;
  for (const double f : {1.0, 1.5, 2.0, 2.5}) {
    sizes.push_back(
        {.text = QString("%1 %").arg(f * 100.0, 0, 'f', 0),
         .checkable = true,
         .data = f,
         .triggered = [this, f] { window_.set_presentation(window_.shown_parts(), f); }});
  }
  // One plot large (double-clicking a plot does the same), or in a window of its own.
  const auto& specs = time_plot_specs();
  std::vector<MenuItem> enlarge;
  std::vector<MenuItem> pop;
  for (int i = -1; i < static_cast<int>(specs.size()); ++i) {
    enlarge.push_back(
        {.text = i < 0 ? QString("All the plots") : specs[static_cast<std::size_t>(i)].name,
         .shortcut = QKeySequence(QString("Ctrl+%1").arg(i + 1)),
         .checkable = true,
         .checked = i < 0,
         .data = i,
         .triggered = [plots, i] {
           plots->set_enlarged(i < 0 ? std::nullopt : std::optional<std::size_t>(i));
         }});
  }
  for (int i = 0; i <= static_cast<int>(specs.size()); ++i) {
    const bool xy = i == static_cast<int>(specs.size());
    pop.push_back(
        {.text = xy ? QString("Hysteresis (X–Y)") : specs[static_cast<std::size_t>(i)].name,
         .tip = "Into a window of its own, to enlarge or move to another screen; "
                "closing it puts the plot back",
         .triggered = [plots, i, xy] { plots->pop_out(xy ? PlotPanel::kXYPlot : i); }});
  }
  return {{.shared = bar.reset_view()},
          {.shared = bar.follow_live()},
          {.text = "&Label the parts",
           .tip = "Name the wire, the spring, the couplers, the end stop and θ_d in the 3D view",
           .checked = true,
           .remembered = "part_labels",
           .toggled = [arm = window_.arm_view()](bool on) { arm->set_part_labels(on); }},
          {},
          {.text = "&Full screen",
           .shortcut = QKeySequence(Qt::Key_F11),
           .toggled = [this](bool on) { on ? window_.showFullScreen() : window_.showNormal(); }},
          {.text = "&Show", .items = shown, .choice = &shown_},
          {.shortcut = QKeySequence(Qt::Key_F9), .shared = window_.show_settings_action()},
          {.text = "&Text and line size", .items = sizes, .choice = &sized_},
          {.text = "&Enlarge a plot", .items = enlarge, .choice = &enlarged_},
          {.text = "&Pop out a plot", .items = pop, .tips_shown = true}};
}

std::vector<MenuItem> WindowMenus::lesson_items() {
  std::vector<MenuItem> items;
  for (const Lesson& l : MainWindow::builtin_lessons()) {
    items.push_back({.text = QString::fromStdString(l.title),
                     .tip = QString::fromStdString(l.summary),
                     .triggered = [this, l] {
                       if (parts_.files->settle_unsaved("starting the lesson")) {
                         window_.open_lesson(l);
                       }
                     }});
  }
  items.push_back({});
  items.push_back(
      {.text = "Open a lesson &file…", .triggered = [this] { parts_.files->open_lesson_file(); }});
  return items;
}

void WindowMenus::show_presentation(const QString& parts, double text_scale) {
  for (QAction* a : shown_->actions()) a->setChecked(a->data().toString() == parts);
  for (QAction* a : sized_->actions()) a->setChecked(a->data().toDouble() == text_scale);
}

void WindowMenus::rebuild_recent() {
  recent_->clear();
  const QStringList recent = parts_.file->recent();
  for (const QString& path : recent) {
    QAction* a = recent_->addAction(QFileInfo(path).fileName());
    a->setToolTip(path);
    connect(a, &QAction::triggered, this, [this, path] { parts_.files->open_recent(path); });
  }
  recent_->setEnabled(!recent.isEmpty());
}

void WindowMenus::pause_at() {
  const auto t = ask_pause_time(&window_, window_.status().sim_time_s);
  QString error;
  if (t && !window_.pause_at(*t, &error)) show_error(&window_, "Cannot pause there", error);
}

void WindowMenus::copy_plots() {
  FigureOptions o;
  o.width_px = std::max(400, window_.plot_panel()->width());
  o.height_px = std::max(400, window_.plot_panel()->height());
  o.dpi = 96;
  QApplication::clipboard()->setImage(render_panel_image(
      *window_.plot_panel(), QString::fromStdString(window_.scenario().name), o));
  window_.statusBar()->showMessage("Copied the plots as an image", 4000);
}

}  // namespace smarm::ui
