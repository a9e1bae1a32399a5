// View ▸ Text and line size, for the back of a lecture hall: every text of the program that
// many times its size (the window, its menus, the pop-ups of its boxes, dialogs, tooltips,
// the plots and the 3D view), and a layout that reflows to it. Where the settings dock would
// take more than kMaxSettingsShare of the window's width at that size, it collapses to View ▸
// Show settings (F9), so that the plots and the 3D view share the width; back at 100 % the
// layout is exactly the one left (docks, their sizes, the splitters).
#pragma once

#include <QByteArray>
#include <QFont>
#include <QObject>
#include <QSize>
#include <optional>
#include <vector>

class QAction;
class QMainWindow;
class QSplitter;

namespace smarm::ui {

class ArmView;
class PlotPanel;
class SettingsDock;

class Presentation : public QObject {
  Q_OBJECT

 public:
  /// The most of the window's width the settings dock may take at a text size above 100 %
  /// before it collapses.
  static constexpr double kMaxSettingsShare = 0.3;

  /// The parts whose text grows and whose layout reflows.
  struct Parts {
    QMainWindow* window;
    SettingsDock* settings;
    ArmView* arm;
    PlotPanel* plots;
    std::vector<QSplitter*> splitters;  ///< Restored with the docks on the way back to 100 %.
  };
  explicit Presentation(Parts parts);

  /// Every text at `scale` × its size (clamped to 1 … 2.5), and the layout reflowed.
  void set_text_scale(double scale);
  double text_scale() const { return scale_; }
  /// View ▸ Show settings (F9, checkable): shows or hides the settings dock, checked while
  /// it is shown.
  QAction* show_settings() const { return show_settings_; }
  /// The settings dock has collapsed to View ▸ Show settings at this text size.
  bool settings_collapsed() const { return collapsed_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  /// The window as it was at 100 %, to go back to.
  struct Layout {
    QByteArray state;  ///< QMainWindow::saveState: docks, their sizes, toolbar.
    std::vector<QByteArray> splitters;
    QSize size;
    int settings_minimum = 0;  ///< The settings dock's minimum width, px.
  };
  Layout layout_now() const;
  void restore(const Layout& layout);
  /// At a text size above 100 %: collapses the dock where it takes too much of the width.
  void reflow();

  Parts parts_;
  QFont base_font_;  ///< The application's font at 100 %.
  double scale_ = 1.0;
  std::optional<Layout> original_;  ///< The layout left at 100 %.
  QAction* show_settings_ = nullptr;
  bool collapsed_ = false;
  bool user_chose_ = false;  ///< Show settings was used since the text size was set.
};

}  // namespace smarm::ui
