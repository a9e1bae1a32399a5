#include "ui/panels/model_view.hpp"

#include <QRegularExpression>
#include <QScreen>
#include <QScrollBar>
#include <QTextBrowser>
#include <QTextDocumentFragment>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/widgets/spacing_accents.hpp"

namespace smarm::ui {
namespace {

// Qt's text layout places a combining accent beside an upright letter (a hat after β, a dot
// under θ). In the sans-serif text an italic letter takes it over itself; in the equations'
// serif the italic loses it, so there the spacing accent follows the letter instead (β̂ as
// βˆ, ui/widgets/spacing_accents.hpp).
QString serif_accents(const QString& text) { return spacing_accents(text); }

QString sans_accents(QString text) {
  static const QRegularExpression kAccented("(.[\\x{0302}\\x{0307}])");
  text.replace(kAccented, "<i>\\1</i>");
  return text;
}

// The markup as HTML for the equations' serif (an equation, a symbol).
QString html(const std::string& markup) {
  return serif_accents(QString::fromStdString(equation_html(markup)));
}

// The markup as HTML for the sans-serif text (a note, a description).
QString sans_html(const std::string& markup) {
  return sans_accents(QString::fromStdString(equation_html(markup)));
}

QString superscript(const QString& digits) {
  static const QString kSup = "⁰¹²³⁴⁵⁶⁷⁸⁹";
  QString out;
  for (const QChar c : digits) {
    if (c == '-') {
      out += "⁻";
    } else if (c.isDigit()) {
      out += kSup[c.digitValue()];
    }
  }
  return out;
}

// The tables' descriptions are sentences ("Specific heat"), the derived ones phrases ("wire
// mass, m_w l0"): side by side, each starts with a capital. A description that starts with a
// symbol (θ_d − θ, e, r) keeps it as it is.
QString capitalized(QString text) {
  int word = 0;
  while (word < text.size() && text[word] >= 'a' && text[word] <= 'z') ++word;
  const bool ends_word = word == text.size() || !text[word].isLetterOrNumber();
  if (word >= 2 && ends_word) text[0] = text[0].toUpper();
  return text;
}

// The core's derived quantities describe themselves in the equations' markup. The tables'
// descriptions are plain text that may name a key (beta_hat, v_min_V), left as it is, or a
// Greek letter's subscript (θ_d), written as in the equations; and the CSV's "nan" is the
// view's "—".
QString description_html(const Quantity& q) {
  if (q.source == QuantitySource::derived) return capitalized(sans_html(q.description));
  static const QRegularExpression kGreekSubscript("([\\x{0370}-\\x{03FF}])_([A-Za-z0-9]+)");
  static const QRegularExpression kNan("\\bnan\\b");
  QString d = QString::fromStdString(q.description).toHtmlEscaped();
  d.replace(kGreekSubscript, "\\1<sub>\\2</sub>");
  d.replace(kNan, "—");
  return capitalized(sans_accents(d));
}

QString unit_html(const std::string& unit) {
  return unit.empty() || unit == "1" ? QString() : html(unit);
}

}  // namespace

QString model_value_text(double v) {
  if (std::isnan(v)) return "—";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  QString t = QString::number(v, 'g', 4);
  const int e = t.indexOf('e');
  if (e >= 0) {
    QString exponent = t.mid(e + 1);
    if (exponent.startsWith('+')) exponent.remove(0, 1);
    while (exponent.startsWith('0') || exponent.startsWith("-0")) {
      exponent.remove(exponent.startsWith('-') ? 1 : 0, 1);
    }
    const QString mantissa = t.left(e);
    t = (mantissa == "1"    ? QString()
         : mantissa == "-1" ? QString("-")
                            : mantissa + "×") +
        "10" + superscript(exponent);
  }
  t.replace('-', "−");
  return t;
}

ModelView::ModelView(Source source, QWidget* parent)
    : QDialog(parent), source_(std::move(source)), shown_t_s_(std::nan("")) {
  setWindowTitle("The model — SMArm Workbench");
  setObjectName("model_view");
  setModal(false);
  // The window's text size (View ▸ Text and line size) reaches this window too.
  setAttribute(Qt::WA_WindowPropagation);
  text_ = new QTextBrowser;
  text_->setOpenLinks(false);
  connect(text_, &QTextBrowser::anchorClicked, this,
          [this](const QUrl& url) { text_->scrollToAnchor(url.fragment()); });
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(text_);
  timer_ = new QTimer(this);
  connect(timer_, &QTimer::timeout, this, &ModelView::refresh);
}

void ModelView::showEvent(QShowEvent* e) {
  if (!sized_) {
    // Room for the widest equation and symbol table at the window's text size, as tall as the
    // screen allows, at its right edge: the Controls tab on the workbench's left stays in
    // view, to change a gain and watch its value here.
    sized_ = true;
    const int line = fontMetrics().height();
    QSize size(46 * line, 48 * line);
    if (const QScreen* screen = parentWidget() ? parentWidget()->screen() : nullptr) {
      const QRect room = screen->availableGeometry();
      size = size.boundedTo(QSize(room.width() * 9 / 10, room.height() * 9 / 10));
      resize(size);
      move(room.right() - size.width() - room.width() / 40, room.top() + room.height() / 20);
    } else {
      resize(size);
    }
  }
  QDialog::showEvent(e);
  refresh();
  timer_->start(kRefreshInterval_ms);
}

void ModelView::hideEvent(QHideEvent* e) {
  timer_->stop();
  QDialog::hideEvent(e);
}

const PhaseMemory& ModelView::memory_at(const RunHistory& h, std::size_t i) {
  if (h.generation() != memory_generation_ || i + 1 < memory_next_) {
    memory_.reset();
    memory_next_ = 0;
    memory_generation_ = h.generation();
  }
  for (; memory_next_ <= i; ++memory_next_) memory_.add(h.samples()[memory_next_].martensite);
  return memory_.memory();
}

void ModelView::refresh() {
  const Scenario& s = source_.scenario();
  const RunHistory& h = source_.history();
  const std::optional<double> cursor = source_.cursor();
  if (shown_scenario_ && *shown_scenario_ == s && shown_generation_ == h.generation() &&
      shown_size_ == h.size() && shown_cursor_ == cursor) {
    return;
  }
  shown_scenario_ = s;
  shown_generation_ = h.generation();
  shown_size_ = h.size();
  shown_cursor_ = cursor;

  Sample sample;
  PhaseMemory memory;
  bool have = false;
  if (!h.empty()) {
    std::size_t i = h.size() - 1;
    if (cursor) i = std::min(i, h.lower_index(*cursor - 1e-9));  // as the 3D view shows it
    sample = h.samples()[i];
    memory = memory_at(h, i);
    have = true;
  } else {
    // Nothing run yet: the start of the run, without a time.
    sample.temperature_C = s.plant.T_amb_C;
    sample.martensite = 1.0;
    sample.theta_ref_deg = std::numeric_limits<double>::quiet_NaN();
    sample.error_deg = sample.theta_ref_deg;
  }
  ModelReadout r;
  try {
    r = model_readout(s, sample, memory);
  } catch (const std::exception& e) {  // a controller type without a law: say so, not crash
    text_->setPlainText(QString("The model cannot be shown: %1").arg(e.what()));
    return;
  }
  shown_t_s_ = have ? sample.t_s : std::nan("");
  const int scrolled = text_->verticalScrollBar()->value();
  text_->setHtml(html_of(r, sample, cursor.has_value()));
  text_->verticalScrollBar()->setValue(scrolled);
}

QString ModelView::html_of(const ModelReadout& r, const Sample& s, bool scrubbed) {
  plant_values_.clear();
  law_values_.clear();
  plant_units_.clear();
  law_units_.clear();
  law_title_ = QString::fromStdString(r.control.title);
  QString out =
      "<style>"
      "td.eq { font-family: serif; font-size: large; padding: 2px 8px 0px 0px; "
      "white-space: nowrap; }"
      "td.no { color: #555; padding-left: 12px; }"
      "td.note { color: #555; font-style: italic; padding-bottom: 6px; }"
      "td.sym { font-family: serif; padding-right: 6px; }"
      "td.val { padding-right: 10px; white-space: nowrap; }"
      "td.what { color: #444; }"
      "h3 { margin-top: 14px; margin-bottom: 4px; }"
      "</style>";
  const QString when =
      std::isnan(shown_t_s_)
          ? QString("at the start of the run (no sample yet)")
          : QString("at <b>t&nbsp;=&nbsp;%1&nbsp;s</b>, %2")
                .arg(model_value_text(s.t_s),
                     scrubbed ? "the time scrubbed to in the history" : "the latest sample");
  out += QString(
             "<p>The equations SMArm Workbench integrates (docs/model.md), with the values "
             "%1. Parameters are the scenario's, in the units of its keys.</p>")
             .arg(when);
  // Contents: one link per group.
  std::vector<const EquationGroup*> groups;
  for (const EquationGroup& g : r.plant) groups.push_back(&g);
  groups.push_back(&r.control);
  out += "<p>";
  for (std::size_t i = 0; i < groups.size(); ++i) {
    out += QString("%1<a href=\"#g%2\">%3</a>")
               .arg(i ? " · " : "")
               .arg(i)
               .arg(QString::fromStdString(groups[i]->title).toHtmlEscaped());
  }
  out += "</p>";
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const EquationGroup& g = *groups[i];
    const bool law = &g == &r.control;
    out += QString("<h3><a name=\"g%1\"></a>%2 <small>(%3)</small></h3>")
               .arg(i)
               .arg(QString::fromStdString(g.title).toHtmlEscaped(),
                    QString::fromStdString(g.section).toHtmlEscaped());
    if (law && r.other_law_at_sample) {
      out +=
          "<p><i>At this time another law ran: its states are not this law's, and show "
          "as —.</i></p>";
    }
    out += "<table cellspacing=\"0\">";
    std::vector<std::string> listed;
    for (const Equation& e : g.equations) {
      // An equation is never broken across lines: the window is sized to the widest.
      out += QString("<tr><td class=\"eq\">%1</td><td class=\"no\">%2</td></tr>")
                 .arg(html(e.text), QString::fromStdString(e.number));
      if (!e.note.empty()) {
        out += QString("<tr><td class=\"note\" colspan=\"2\">%1</td></tr>").arg(sans_html(e.note));
      }
      for (const std::string& sym : e.symbols) {
        if (std::find(listed.begin(), listed.end(), sym) == listed.end()) listed.push_back(sym);
      }
    }
    out += "</table><table cellspacing=\"0\">";
    for (const std::string& sym : listed) {
      const Quantity* q = law ? r.control_symbol(sym) : r.plant_symbol(sym);
      const QString value = q ? model_value_text(q->value) : QString("—");
      const QString unit = q ? unit_html(q->unit) : QString();
      (law ? law_values_ : plant_values_).insert(QString::fromStdString(sym), value);
      (law ? law_units_ : plant_units_).insert(QString::fromStdString(sym), unit);
      out += QString(
                 "<tr><td class=\"sym\">%1</td><td class=\"val\">= %2%3</td>"
                 "<td class=\"what\">%4</td></tr>")
                 .arg(html(sym), value, unit.isEmpty() ? QString() : "&nbsp;" + unit,
                      q ? description_html(*q) : QString());
    }
    out += "</table>";
  }
  return out;
}

QString ModelView::shown_value(const QString& symbol, bool law) const {
  return (law ? law_values_ : plant_values_).value(symbol);
}

QString ModelView::shown_unit(const QString& symbol, bool law) const {
  return QTextDocumentFragment::fromHtml((law ? law_units_ : plant_units_).value(symbol))
      .toPlainText();
}

}  // namespace smarm::ui
