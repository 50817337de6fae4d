// Headless pictures (issue 4's target: recording 640x480 at 30 frames per second faster
// than real time, i.e. under 33 ms per frame including the simulation between frames):
// one frame rendered through OSMesa, and one frame rendered and piped to ffmpeg.
#include <cstdio>

#include "bench_common.h"
#include "render/frame_renderer.h"
#include "render/video_writer.h"

namespace has::bench {
namespace {

struct Scene {
  DataPtr data{mj_makeData(ankle_model())};
  OverlayInfo overlay;
  std::vector<double> ghosts{-0.6, -0.45, -0.3, -0.15, -0.05};
  Scene() {
    write_state(ankle_model(), State(-0.7, 0.4, 0.3, 0.1, 0.5), data.get());
    overlay.title = "case1 - hybrid - feedback";
    overlay.cost = 3.6e-5;
    for (int k = 0; k < 100; ++k) {
      overlay.history_t.push_back(0.01 * k);
      overlay.history_tau_a.push_back(0.05 * k);
      overlay.history_tau_m.push_back(-1.0 + 0.02 * k);
    }
    overlay.time = 0.99;
  }
};

void BM_RenderFrame(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  AnkleRenderer renderer(ankle_model(), width, height);
  Scene scene;
  for (auto _ : state) {
    Image frame = renderer.render(scene.data.get(), &scene.overlay, scene.ghosts);
    benchmark::DoNotOptimize(frame.rgb.data());
  }
}

void BM_RecordFrame(benchmark::State& state) {
  AnkleRenderer renderer(ankle_model(), 640, 480);
  Scene scene;
  const std::string path = "/tmp/has_bench_record.mp4";
  VideoWriter video(path, 640, 480, 30.0);
  for (auto _ : state) video.add_frame(renderer.render(scene.data.get(), &scene.overlay, scene.ghosts));
  video.finish();
  std::remove(path.c_str());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_RenderFrame)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RecordFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace
}  // namespace has::bench
