// Frames per second of the live view's window (`teletwin run --view`) beside the off-screen
// renderer of the videos, both at 1280x720, in the same run, with the same Renderer, scene,
// camera and settings (the view's: MSAA off, 1024 px shadow maps, shadows and reflections on).
// A window frame is Draw + SwapBuffers (what the view does per frame); an off-screen frame is
// Draw + ReadPixels (what a video frame costs before encoding). Physics is stepped between frames.
// Needs an X display with room for the window, e.g.:
//
//   xvfb-run -a -s "-screen 0 1920x1080x24" ./build/bench/bench_live_view_fps
//
// TELETWIN_BENCH_FRAMES=N frames per measurement (default 120), best of TELETWIN_BENCH_REPS (3).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#include "render/renderer.h"
#include "twin/mujoco_model.h"
#include "view/glfw_window.h"

namespace {

using teletwin::render::CameraSpec;
using teletwin::render::Image;
using teletwin::render::Renderer;
using teletwin::render::RenderOptions;
using Clock = std::chrono::steady_clock;

constexpr int kW = 1280, kH = 720;
const std::string kModel = std::string(TELETWIN_SOURCE_DIR_STR) + "/models/scenes/ur5_pick_place_a.xml";

int Env(const char* name, int fallback, int min) {
  const char* env = std::getenv(name);
  return env ? std::max(min, std::atoi(env)) : fallback;
}

std::map<std::string, double> g_fps;
std::string g_gl_window, g_gl_offscreen;

RenderOptions ViewSettings() {
  RenderOptions o;
  o.width = kW;
  o.height = kH;
  o.multisamples = 0;
  o.shadow_size = 1024;
  return o;
}

// seconds for n frames (3 warm-up frames first), physics stepped 16 ms between frames
template <typename Frame>
double TimeFrames(const mjModel* m, mjData* d, int n, Frame frame) {
  for (int i = 0; i < 3; ++i) frame();
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 16; ++k) mj_step(m, d);
    frame();
  }
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void BM_Offscreen(benchmark::State& state) {
  teletwin::ModelPtr m = teletwin::LoadModel(kModel);
  teletwin::DataPtr d = teletwin::MakeData(m.get());
  mj_forward(m.get(), d.get());
  Renderer r(m.get(), ViewSettings());
  g_gl_offscreen = r.gl_info().renderer;
  Image img;
  const int n = Env("TELETWIN_BENCH_FRAMES", 120, 8);
  for (auto _ : state) {
    double best = 0;
    for (int rep = 0; rep < Env("TELETWIN_BENCH_REPS", 3, 1); ++rep) {
      const double t = TimeFrames(m.get(), d.get(), n, [&] { r.Render(*d, CameraSpec::ModelDefault(), {}, &img); });
      if (rep == 0 || t < best) best = t;
    }
    state.SetIterationTime(best);
    state.counters["fps"] = n / best;
    g_fps["offscreen"] = n / best;
  }
}

void BM_Window(benchmark::State& state) {
  teletwin::ModelPtr m = teletwin::LoadModel(kModel);
  teletwin::DataPtr d = teletwin::MakeData(m.get());
  mj_forward(m.get(), d.get());
  teletwin::view::WindowOptions wo;
  wo.width = kW;
  wo.height = kH;
  wo.title = "teletwin bench";
  teletwin::view::GlfwWindow window(wo);
  const mjrRect vp = window.Viewport();
  if (vp.width != kW || vp.height != kH) {
    state.SkipWithError(("the window's framebuffer is " + std::to_string(vp.width) + "x" + std::to_string(vp.height) +
                         ", not 1280x720: give the X server a larger screen (xvfb-run -s \"-screen 0 1920x1080x24\")")
                            .c_str());
    return;
  }
  RenderOptions o = ViewSettings();
  o.make_context = teletwin::view::LendContext(window);
  Renderer r(m.get(), o);
  g_gl_window = r.gl_info().renderer;
  const int n = Env("TELETWIN_BENCH_FRAMES", 120, 8);
  for (auto _ : state) {
    double best = 0;
    for (int rep = 0; rep < Env("TELETWIN_BENCH_REPS", 3, 1); ++rep) {
      const double t = TimeFrames(m.get(), d.get(), n, [&] {
        r.Draw(*d, CameraSpec::ModelDefault(), {}, vp);
        window.SwapBuffers();
        window.PollEvents(0);
      });
      if (rep == 0 || t < best) best = t;
    }
    state.SetIterationTime(best);
    state.counters["fps"] = n / best;
    g_fps["window"] = n / best;
  }
}

BENCHMARK(BM_Offscreen)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Window)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (const std::string why = teletwin::view::NoDisplayReason(); !why.empty()) {
    std::fprintf(stderr, "bench_live_view_fps: %s\n", why.c_str());
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\nmodel %s at %dx%d (MSAA off, 1024 px shadows)\n", kModel.c_str(), kW, kH);
  std::printf("GL: window %s, off-screen %s\n", g_gl_window.c_str(), g_gl_offscreen.c_str());
  if (g_fps.count("window") && g_fps.count("offscreen"))
    std::printf("live view window %.2f fps, off-screen renderer %.2f fps, ratio window/off-screen %.2f\n", g_fps["window"],
                g_fps["offscreen"], g_fps["window"] / g_fps["offscreen"]);
  return 0;
}
