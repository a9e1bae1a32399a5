// The figure plug-in `smarm` loads when a figure is asked for (core/io/figure_plugin.hpp): the
// workbench's plots drawn on Qt's offscreen platform, so no display is needed.
#include <QApplication>

#include "core/io/figure_plugin.hpp"
#include "ui/plots/figure.hpp"
#include "ui/plots/heat_map_figure.hpp"

namespace {

void ensure_application() {
  if (!QApplication::instance()) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    // Qt's own chatter (runtime folders, paint-engine notes) would break one-line errors.
    qInstallMessageHandler([](QtMsgType, const QMessageLogContext&, const QString&) {});
    static int argc = 1;
    static char name[] = "smarm";
    static char* argv[] = {name, nullptr};
    static QApplication* app = new QApplication(argc, argv);  // lives as long as the process
    (void)app;
  }
}

smarm::ui::FigureOptions options_of(const smarm::FigureRequest& r) {
  smarm::ui::FigureOptions o;
  o.width_px = r.width_px;
  o.height_px = r.height_px;
  o.layout = r.layout;
  o.only = r.only_time_plot;
  o.title = QString::fromStdString(r.title);
  o.caption = QString::fromStdString(r.caption);
  o.no_caption = r.no_caption;
  if (r.no_caption) o.caption.clear();
  return o;
}

std::vector<std::string> render(const std::vector<smarm::Sample>& samples,
                                const smarm::Scenario& scenario,
                                const std::vector<smarm::FigureRequest>& requests) {
  ensure_application();
  std::vector<std::string> out;
  for (const smarm::FigureRequest& r : requests) {
    const QByteArray bytes = smarm::ui::render_figure(samples, scenario, r.format, options_of(r));
    out.emplace_back(bytes.constData(), static_cast<std::size_t>(bytes.size()));
  }
  return out;
}

std::vector<std::string> render_comparison(const std::vector<std::vector<smarm::Sample>>& runs,
                                           const std::vector<std::string>& run_names,
                                           const std::vector<int>& colours,
                                           const smarm::Scenario& scenario,
                                           const std::vector<smarm::FigureRequest>& requests) {
  ensure_application();
  std::vector<QString> names;
  for (const auto& n : run_names) names.push_back(QString::fromStdString(n));
  std::vector<std::string> out;
  for (const smarm::FigureRequest& r : requests) {
    const QByteArray bytes = smarm::ui::render_comparison_figure(runs, names, colours, scenario,
                                                                 r.format, options_of(r));
    out.emplace_back(bytes.constData(), static_cast<std::size_t>(bytes.size()));
  }
  return out;
}

std::string render_heat_map(const smarm::HeatMap& map, const smarm::FigureRequest& request) {
  ensure_application();
  const QByteArray bytes = smarm::ui::render_heat_map(map, request.format, options_of(request));
  return std::string(bytes.constData(), static_cast<std::size_t>(bytes.size()));
}

}  // namespace

extern "C" __attribute__((visibility("default"))) smarm::HeatMapRenderer smarm_heat_map_renderer() {
  return &render_heat_map;
}

extern "C" __attribute__((visibility("default"))) smarm::ComparisonFigureRenderer
smarm_comparison_renderer() {
  return &render_comparison;
}

extern "C" __attribute__((visibility("default"))) smarm::FigureRenderer smarm_figure_renderer() {
  return &render;
}
