#include "ui/panels/export_dialog.hpp"

#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>

#include "ui/plots/plot_panel.hpp"
#include "ui/plots/plot_specs.hpp"

namespace smarm::ui {

std::optional<FigureExport> ask_figure_export(QWidget* parent, const QString& suggested_name) {
  QDialog dialog(parent);
  dialog.setWindowTitle("Export figure");
  auto* form = new QFormLayout(&dialog);
  auto* what = new QComboBox;
  constexpr int kStacked = -2;
  // Whole-run layouts, coded below kStacked.
  constexpr int kWholeStacked = -10;
  constexpr int kWholeXY = -11;
  constexpr int kWholeBoth = -12;
  what->addItem("As shown: all the time plots, stacked", kStacked);
  const auto& specs = time_plot_specs();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    what->addItem("As shown: " + specs[i].name, static_cast<int>(i));
  }
  what->addItem("As shown: hysteresis (X–Y)", PlotPanel::kXYPlot);
  what->addItem("Whole run: the time plots (as smarm --layout stacked)", kWholeStacked);
  what->addItem("Whole run: the hysteresis loops (--layout xy)", kWholeXY);
  what->addItem("Whole run: both (--layout both)", kWholeBoth);
  auto spin = [](int lo, int hi, int value, const QString& suffix) {
    auto* s = new QSpinBox;
    s->setRange(lo, hi);
    s->setValue(value);
    s->setSuffix(suffix);
    return s;
  };
  auto* width = spin(200, 20000, 1600, " px");
  auto* height = spin(200, 20000, 1800, " px");
  auto* dpi = spin(50, 1200, 150, " dpi");
  form->addRow("Plot", what);
  form->addRow("Width", width);
  form->addRow("Height", height);
  form->addRow("Resolution", dpi);
  form->addRow(new QLabel("The figure shows the time range the plots show now."));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  form->addRow(buttons);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  QString path =
      QFileDialog::getSaveFileName(parent, "Export figure", suggested_name,
                                   "PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)");
  if (path.isEmpty()) return std::nullopt;
  if (QFileInfo(path).suffix().isEmpty()) path += ".png";
  FigureExport e;
  e.path = path;
  e.options.width_px = width->value();
  e.options.height_px = height->value();
  e.options.dpi = dpi->value();
  const int choice = what->currentData().toInt();
  if (choice <= kWholeStacked) {
    e.whole_run = true;
    e.options.layout = choice == kWholeXY     ? FigureLayout::xy
                       : choice == kWholeBoth ? FigureLayout::both
                                              : FigureLayout::stacked;
  } else if (choice != kStacked) {
    e.options.only = choice;
  }
  return e;
}

}  // namespace smarm::ui
