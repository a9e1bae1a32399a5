// The figure plug-in `smarm` loads when a figure is asked for (core/figure_plugin.hpp): the
// workbench's plots drawn on Qt's offscreen platform, so no display is needed.
#include <QApplication>

#include "core/figure_plugin.hpp"
#include "ui/figure.hpp"

namespace {

std::vector<std::string> render(const std::vector<smarm::Sample>& samples,
                                const smarm::Scenario& scenario,
                                const std::vector<smarm::FigureRequest>& requests) {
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
  std::vector<std::string> out;
  for (const smarm::FigureRequest& r : requests) {
    smarm::ui::FigureOptions o;
    o.width_px = r.width_px;
    o.height_px = r.height_px;
    o.layout = r.layout;
    o.only = r.only_time_plot;
    o.title = QString::fromStdString(r.title);
    o.caption = QString::fromStdString(r.caption);
    const QByteArray bytes = smarm::ui::render_figure(samples, scenario, r.format, o);
    out.emplace_back(bytes.constData(), static_cast<std::size_t>(bytes.size()));
  }
  return out;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) smarm::FigureRenderer smarm_figure_renderer() {
  return &render;
}
