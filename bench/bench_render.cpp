// Headless pictures (issue 4's target: recording 640x480 at 30 frames per second faster
// than real time, i.e. under 33 ms per frame including the simulation between frames):
// one frame rendered through OSMesa, and one frame rendered and piped to ffmpeg. And what
// software GL pays for in the studio's view (docs/user-guide.md, "Frame rate"): the
// background alone at 1280x800, as MuJoCo's skybox or as render/backdrop.h's box, and
// MuJoCo's glBitmap text per character.
#include <cstdio>
#include <string>

#include "render/backdrop.h"
#include "render/offscreen_context.h"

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

// The ankle's MJCF in a 1280x800 OSMesa context, with its scene and MuJoCo context.
struct RawView {
  static constexpr int kWidth = 1280, kHeight = 800;
  OffscreenContext gl{kWidth, kHeight};
  ModelPtr m{mj_copyModel(nullptr, ankle_model())};
  DataPtr d{mj_makeData(m.get())};
  mjvScene scn;
  mjrContext con;
  mjvOption opt;
  mjvCamera cam;
  RawView() {
    m->vis.global.offwidth = kWidth;
    m->vis.global.offheight = kHeight;
    m->vis.quality.offsamples = 0;
    mj_forward(m.get(), d.get());
    mjv_defaultScene(&scn);
    mjv_makeScene(m.get(), &scn, 100);
    mjr_defaultContext(&con);
    mjr_makeContext(m.get(), &con, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &con);
    mjv_defaultOption(&opt);
    mjv_defaultCamera(&cam);
    cam.type = mjCAMERA_FREE;
    cam.distance = 4.0;
  }
  ~RawView() {
    mjr_freeContext(&con);
    mjv_freeScene(&scn);
  }
};

// range(0): 0 MuJoCo's skybox, 1 the backdrop. No geoms: the background is every pixel.
void BM_ViewBackground(benchmark::State& state) {
  RawView v;
  const auto sky = skybox_mean_rgb(v.m.get());
  const mjrRect viewport{0, 0, RawView::kWidth, RawView::kHeight};
  for (auto _ : state) {
    mjv_updateScene(v.m.get(), v.d.get(), &v.opt, nullptr, &v.cam, mjCAT_ALL, &v.scn);
    v.scn.ngeom = 0;
    if (state.range(0) == 1) {
      v.scn.flags[mjRND_SKYBOX] = 0;
      add_backdrop(&v.scn, static_cast<double>(viewport.width) / viewport.height, backdrop_rgba(&v.scn, *sky));
    }
    mjr_render(viewport, &v.scn, &v.con);
    mjr_finish();  // llvmpipe rasterises on its own threads: wait for it
  }
}

// range(0) characters of MuJoCo's normal font with mjr_label, one call per iteration: the
// difference between 50 and 1 characters over 49 is the cost of a character.
void BM_MujocoText(benchmark::State& state) {
  RawView v;
  const std::string text(static_cast<std::size_t>(state.range(0)), 'm');
  for (auto _ : state) {
    mjr_label({20, 20, 1200, 40}, mjFONT_NORMAL, text.c_str(), 1, 1, 1, 0, 1, 1, 1, &v.con);
    mjr_finish();
  }
}

BENCHMARK(BM_ViewBackground)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MujocoText)->Arg(1)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderFrame)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RecordFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace
}  // namespace has::bench
