// The Settings dock: the Controls, Plant parameters and Compare tabs, each scrolling down
// rather than clipping a box.
#pragma once

#include <QDockWidget>

class QTabWidget;

namespace smarm::ui {

class CompareDock;
class ControlDock;
class ParameterEditor;

class SettingsDock : public QDockWidget {
  Q_OBJECT

 public:
  enum class Tab { controls = 0, plant = 1, compare = 2 };

  explicit SettingsDock(QWidget* parent = nullptr);

  ControlDock* controls() const { return controls_; }
  ParameterEditor* parameters() const { return parameters_; }
  CompareDock* compare() const { return compare_; }
  void show_tab(Tab tab);
  /// Scrolls the tab that holds `control` so that the control is in view.
  void scroll_to(QWidget* control);
  /// Never narrower than its controls, at the font it has now (a spin box is never clipped).
  void fit_width();

 private:
  ControlDock* controls_;
  ParameterEditor* parameters_;
  CompareDock* compare_;
  QTabWidget* tabs_;
};

}  // namespace smarm::ui
