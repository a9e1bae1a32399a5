// What a frame of a live recording costs (docs/recording.md): drawing the part of the window
// the recording shows, and encoding it. Needs an X server for the 3D view:
//   xvfb-run -a -s '-screen 0 1600x1000x24' ./build/bench/smarm_record_bench
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest/QtTest>
#include <cstdio>
#include <memory>

#include "core/scenario/presets.hpp"
#include "ui/media/video_encoder.hpp"
#include "ui/window/main_window.hpp"

namespace {

// The window at a projector's size, paused on the paper run at t = 60 s.
smarm::ui::MainWindow& window() {
  static std::unique_ptr<smarm::ui::MainWindow> w = [] {
    auto made =
        std::make_unique<smarm::ui::MainWindow>(smarm::load_preset("paper-tracking"), false);
    made->resize(1280, 720);
    made->show();
    if (!QTest::qWaitForWindowExposed(made.get())) std::fprintf(stderr, "window not exposed\n");
    made->run_until(60.0);
    QApplication::processEvents();
    return made;
  }();
  return *w;
}

void grab(benchmark::State& state, smarm::ui::RecordPart part) {
  smarm::ui::MainWindow& w = window();
  for (auto _ : state) {
    QImage image = w.render_part(part);
    benchmark::DoNotOptimize(image.constBits());
  }
}
void BM_GrabWindow720p(benchmark::State& state) { grab(state, smarm::ui::RecordPart::window); }
void BM_GrabPlots720p(benchmark::State& state) { grab(state, smarm::ui::RecordPart::plots); }
void BM_GrabScene720p(benchmark::State& state) { grab(state, smarm::ui::RecordPart::scene); }

// Encoding the window's frame to MP4 (H.264), the frame changing a little each time.
void BM_EncodeWindowFrame720p(benchmark::State& state) {
  QImage frame = window().render_part(smarm::ui::RecordPart::window);
  QTemporaryDir dir;
  smarm::ui::VideoEncoder video(dir.filePath("bench.mp4"), frame.size(), 30);
  int n = 0;
  for (auto _ : state) {
    frame.setPixel(n % frame.width(), 0, qRgb(n % 255, 0, 0));
    video.add_frame(frame);
    ++n;
  }
}

}  // namespace

BENCHMARK(BM_GrabWindow720p)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GrabPlots720p)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GrabScene720p)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodeWindowFrame720p)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
