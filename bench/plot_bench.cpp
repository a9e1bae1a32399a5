// Speed of the plot panel redrawing a long run offscreen (docs/performance.md): ten minutes
// at 100 Hz, 60,000 samples a curve, the four time plots and the X–Y plot.
// Run: ./build/bench/smarm_plot_bench  (Release build; no display needed)
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <cmath>
#include <vector>

#include "core/sim/run_history.hpp"
#include "ui/plots/plot_panel.hpp"

#include <qwt_plot.h>

namespace {

smarm::RunHistory ten_minutes() {
  smarm::RunHistory h;
  std::vector<smarm::Sample> s(60000);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double t = 0.01 * static_cast<double>(i);
    s[i].t_s = t;
    s[i].theta_ref_deg = 30.0 + 15.0 * std::sin(2.0 * M_PI * t / 60.0);
    s[i].theta_deg = s[i].theta_ref_deg - 0.5 * std::sin(t);
    s[i].error_deg = s[i].theta_ref_deg - s[i].theta_deg;
    s[i].voltage_V = 2.0 + std::sin(0.3 * t) + 0.2 * std::sin(7.0 * t);
    s[i].temperature_C = 100.0 + 20.0 * std::sin(0.1 * t);
    s[i].martensite = 0.5 + 0.4 * std::sin(0.1 * t);
    s[i].stress_MPa = 150.0;
  }
  h.append(s);
  return h;
}

// The panel of the window's size over ten minutes, and images to paint it into.
struct TenMinutesPanel {
  smarm::RunHistory history = ten_minutes();
  smarm::ui::PlotPanel panel{&history};
  QImage plots;
  QImage xy;

  TenMinutesPanel() {
    panel.resize(1000, 860);
    panel.xy_widget()->resize(460, 320);
    panel.set_whole_run(true);
    plots = QImage(panel.size(), QImage::Format_ARGB32_Premultiplied);
    xy = QImage(panel.xy_widget()->size(), QImage::Format_ARGB32_Premultiplied);
  }
  void paint() {
    QPainter p(&plots);
    panel.render(&p);
    QPainter q(&xy);
    panel.xy_widget()->render(&q);
  }
};

// refresh() (ranges, decimation, bands) and a full paint of every plot into an image.
void BM_RedrawTenMinutes(benchmark::State& state) {
  TenMinutesPanel t;
  for (auto _ : state) {
    t.panel.refresh();
    t.paint();
  }
  state.counters["points_per_curve"] = static_cast<double>(t.history.size());
  state.counters["canvas_px"] = t.panel.plot(0)->canvas()->width();
}

// The two halves of it: refresh() alone, and the paint alone (of what one refresh() set up).
void BM_RefreshTenMinutes(benchmark::State& state) {
  TenMinutesPanel t;
  for (auto _ : state) t.panel.refresh();
}

void BM_PaintTenMinutes(benchmark::State& state) {
  TenMinutesPanel t;
  t.panel.refresh();
  for (auto _ : state) t.paint();
}

}  // namespace

BENCHMARK(BM_RedrawTenMinutes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RefreshTenMinutes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaintTenMinutes)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
