// The Settings dock: the Controls, Plant parameters and Compare tabs, each scrolling down
// rather than clipping a box.
#pragma once

#include <QDockWidget>
#include <QPointer>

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
  /// Scrolls the tab that holds `control` so that the control is in view, and keeps it there
  /// while the tab's size settles (a dock resized after a lesson step), until the user scrolls
  /// or another control is asked for. A null `control` lets go of the one kept.
  void scroll_to(QWidget* control);
  /// Never narrower than its controls, at the font it has now (a spin box is never clipped).
  void fit_width();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void bring_into_view();

  ControlDock* controls_;
  ParameterEditor* parameters_;
  CompareDock* compare_;
  QTabWidget* tabs_;
  QPointer<QWidget> kept_in_view_;  ///< The control scroll_to() keeps in view, if any.
  bool scroll_pending_ = false;     ///< A scroll after a resize is queued.
};

}  // namespace smarm::ui
