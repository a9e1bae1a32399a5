#include "ui/plots/transformation_marks.hpp"

#include <qwt_plot_marker.h>
#include <qwt_text.h>
#include <QPen>

#include "ui/plots/plot_specs.hpp"
#include "ui/plots/plot_style.hpp"

namespace smarm::ui {

TransformationMarks::TransformationMarks(QwtPlot* plot) {
  struct Line {
    const char* name;
    QColor colour;
    Qt::Alignment side;  // each pair's labels outside it: the two never overlap
  };
  const QColor austenite = mark_colour(Mark::austenite_lines);
  const QColor martensite = mark_colour(Mark::martensite_lines);
  const Line marks[] = {{"A_s", austenite, Qt::AlignLeft},
                        {"A_f", austenite, Qt::AlignRight},
                        {"M_s", martensite, Qt::AlignRight},
                        {"M_f", martensite, Qt::AlignLeft}};
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    auto* m = new QwtPlotMarker;
    m->setLineStyle(QwtPlotMarker::VLine);
    m->setLinePen(QPen(marks[i].colour, 1.2, Qt::DashLine));
    m->setLabel(note_text(marks[i].name, marks[i].colour.darker(130)));
    m->setLabelAlignment(marks[i].side | Qt::AlignTop);
    m->setVisible(false);
    m->attach(plot);
    lines_[i] = m;
  }
}

void TransformationMarks::place(const TransformationTemperatures& heating,
                                const TransformationTemperatures& cooling) {
  const double at_C[] = {heating.A_s_C, heating.A_f_C, cooling.M_s_C, cooling.M_f_C};
  for (std::size_t i = 0; i < lines_.size(); ++i) lines_[i]->setXValue(at_C[i]);
}

void TransformationMarks::set_visible(bool visible) {
  for (QwtPlotMarker* m : lines_) m->setVisible(visible);
}

}  // namespace smarm::ui
