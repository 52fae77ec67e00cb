// Frames per second of a recorded trial (physics + render + H.264 encode) for a robot-sized model
// at 640x480 and 1280x720, against MuJoCo's own `mujoco-record` sample (GLFW under Xvfb, raw RGB
// output) on the same model, resolution and frame count, measured in the same run.
//
// mujoco-record's start-up (Xvfb, GLFW, model compile) is removed by running it with N and N/4
// frames: rate = (N - N/4) / (t_N - t_N/4). teletwin's capture loop is timed directly (context and
// encoder set up before the clock starts; the encoder queue drains inside it). On a shared
// machine every figure is the best of TELETWIN_BENCH_REPS runs (default 3).
// mujoco-record always reads depth back too and writes 3 bytes per pixel to disk; teletwin
// encodes H.264 instead. Its frame rule differs (a frame when more than 1/fps has passed), so
// teletwin is run until it has produced exactly the frame count mujoco-record wrote.
//
//   ./build/bench/bench_render_fps            (TELETWIN_BENCH_FRAMES=N to change N, default 60)

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "render/trial_video.h"
#include "twin/mujoco_model.h"

namespace {

namespace fs = std::filesystem;
using teletwin::render::CameraSpec;
using teletwin::render::TrialVideo;
using teletwin::render::VideoOptions;

constexpr const char* kModel = "/usr/share/mujoco/model/humanoid/humanoid.xml";
constexpr int kFps = 30;

int Repetitions() {
  const char* env = std::getenv("TELETWIN_BENCH_REPS");
  return env ? std::max(1, std::atoi(env)) : 3;
}

int FrameCount() {
  const char* env = std::getenv("TELETWIN_BENCH_FRAMES");
  return env ? std::max(8, std::atoi(env)) : 60;
}

fs::path WorkDir() {
  fs::path dir = fs::temp_directory_path() / ("teletwin_bench_render_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// a copy of the model whose off-screen buffer is width x height (mujoco-record renders at it)
std::string SizedModel(int width, int height) {
  std::ifstream in(kModel);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  if (xml.empty()) return {};
  if (std::regex_search(xml, std::regex(R"(offwidth=")"))) {
    xml = std::regex_replace(xml, std::regex(R"(offwidth="\d+")"), "offwidth=\"" + std::to_string(width) + "\"");
    xml = std::regex_replace(xml, std::regex(R"(offheight="\d+")"), "offheight=\"" + std::to_string(height) + "\"");
  } else {
    xml = std::regex_replace(xml, std::regex(R"((<mujoco[^>]*>))"),
                             "$1<visual><global offwidth=\"" + std::to_string(width) + "\" offheight=\"" +
                                 std::to_string(height) + "\"/></visual>",
                             std::regex_constants::format_first_only);
  }
  const fs::path path = WorkDir() / ("humanoid_" + std::to_string(width) + "x" + std::to_string(height) + ".xml");
  std::ofstream(path) << xml;
  return path.string();
}

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// runs mujoco-record for `duration` simulated seconds; returns wall time and frames written
struct RecordRun {
  double seconds = 0;
  int64_t frames = 0;
};
RecordRun RunMujocoRecord(const std::string& model, double duration, int width, int height) {
  const fs::path out = WorkDir() / "record.rgb";
  fs::remove(out);
  const std::string cmd = "xvfb-run -a mujoco-record '" + model + "' " + std::to_string(duration) + " " +
                          std::to_string(kFps) + " '" + out.string() + "' > /dev/null 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  // mujoco-record 2.2 exits with status 1 even after a successful recording: judge by the file
  (void)std::system(cmd.c_str());
  const auto t1 = std::chrono::steady_clock::now();
  RecordRun run;
  if (!fs::exists(out)) return run;
  run.seconds = Seconds(t0, t1);
  run.frames = static_cast<int64_t>(fs::file_size(out) / (static_cast<uint64_t>(width) * height * 3));
  fs::remove(out);
  return run;
}

// the teletwin settings compared
struct Variant {
  const char* name;
  bool effects;  // shadows and reflections as mujoco-record
  bool msaa;     // the model's off-screen multisampling (4x) as mujoco-record
  bool pipelined;
  int shadow_size = -1;  // -1: the model's (4096 for the humanoid, as mujoco-record)
};
constexpr Variant kVariants[] = {
    {"same_effects_pipelined", true, true, true},
    {"same_effects_sync", true, true, false},
    {"no_msaa_pipelined", true, false, true},  // shadows and reflections kept
    {"fast_pipelined", false, false, true},    // no shadows, no reflections, no MSAA
    {"shadow1024_pipelined", true, true, true, 1024},  // all effects, 1024^2 shadow maps
    {"fast_sync", false, false, false},
    // teletwin's default `video.quality: fast`: shadows and reflections kept, MSAA off, 1024^2
    // shadow maps (enough for a 640x480 or 1280x720 frame), encoding in the render thread
    {"teletwin_quality_fast", true, false, false, 1024},
};

// runs a trial of the model until `frames` frames are written; returns the capture loop time
double RunTeletwin(const std::string& model_path, int width, int height, int64_t frames, const Variant& v,
                   teletwin::render::RenderInfo* info) {
  auto m = teletwin::LoadModel(model_path);
  auto d = teletwin::MakeData(m.get());
  VideoOptions o;
  o.path = (WorkDir() / "trial.mp4").string();
  o.width = width;
  o.height = height;
  o.fps = kFps;
  o.camera = CameraSpec::ModelDefault();
  o.pipelined = v.pipelined;
  o.shadows = v.effects;
  o.reflections = v.effects;
  if (!v.msaa) o.multisamples = 0;
  o.shadow_size = v.shadow_size;
  TrialVideo video(m.get(), o);
  mj_forward(m.get(), d.get());
  const auto t0 = std::chrono::steady_clock::now();
  int64_t written = video.MaybeCapture(*d, d->time);
  while (written < frames) {
    mj_step(m.get(), d.get());
    written += video.MaybeCapture(*d, d->time);
  }
  video.Close();  // the encoder queue drains inside the timed region
  const auto t1 = std::chrono::steady_clock::now();
  *info = video.Info();
  fs::remove(o.path);
  return Seconds(t0, t1);
}

std::map<std::string, double> g_fps;  // "name/WxH" -> steady-state frames per second
std::map<int, int64_t> g_frames;      // width -> frames mujoco-record wrote
std::string g_gl_renderer;

void BM_MujocoRecord(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const std::string model = SizedModel(w, h);
  const int n = FrameCount();
  for (auto _ : state) {
    // durations for n and n/4 frames at mujoco-record's rule (a frame every ceil(1/fps/dt)+ ticks)
    RecordRun longer, shorter;
    for (int r = 0; r < Repetitions(); ++r) {
      const RecordRun l = RunMujocoRecord(model, n / static_cast<double>(kFps) * 1.05, w, h);
      const RecordRun s = RunMujocoRecord(model, n / 4.0 / kFps * 1.05, w, h);
      if (l.frames == 0 || s.frames == 0 || l.frames <= s.frames) {
        state.SkipWithError("mujoco-record under xvfb-run failed (is xvfb / libmujoco-samples installed?)");
        return;
      }
      if (r == 0 || l.seconds < longer.seconds) longer = l;
      if (r == 0 || s.seconds < shorter.seconds) shorter = s;
    }
    const double rate = (longer.frames - shorter.frames) / (longer.seconds - shorter.seconds);
    state.SetIterationTime(longer.seconds - shorter.seconds);
    state.counters["fps"] = rate;
    state.counters["frames"] = static_cast<double>(longer.frames);
    state.counters["end_to_end_fps"] = longer.frames / longer.seconds;
    g_fps["mujoco-record/" + std::to_string(w)] = rate;
    g_frames[w] = longer.frames;
  }
}

void BM_Teletwin(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const Variant& v = kVariants[state.range(2)];
  const std::string model = SizedModel(w, h);
  // the frame count mujoco-record wrote when it ran, else n
  const int64_t n = g_frames.count(w) ? g_frames[w] : FrameCount();
  for (auto _ : state) {
    teletwin::render::RenderInfo info;
    double best = 0;
    for (int r = 0; r < Repetitions(); ++r) {
      const double t = RunTeletwin(model, w, h, n, v, &info);
      if (r == 0 || t < best) best = t;
    }
    const double rate = n / best;
    state.SetIterationTime(best);
    state.counters["fps"] = rate;
    state.counters["frames"] = static_cast<double>(n);
    g_fps[std::string(v.name) + "/" + std::to_string(w)] = rate;
    g_gl_renderer = info.gl.renderer;
  }
}

// mujoco-record first, so teletwin can match its frame counts
BENCHMARK(BM_MujocoRecord)->Args({640, 480})->Args({1280, 720})->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Teletwin)
    ->ArgsProduct({{640}, {480}, {0, 1, 2, 3, 4, 5, 6}})
    ->ArgsProduct({{1280}, {720}, {0, 1, 2, 3, 4, 5, 6}})
    ->ArgNames({"w", "h", "variant"})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\nmodel %s, %d fps video, GL renderer: %s\n", kModel, kFps, g_gl_renderer.c_str());
  std::printf("variants: 0 = %s, 1 = %s, 2 = %s (MSAA off), 3 = %s (shadows, reflections, MSAA off), 4 = %s, 5 = %s, "
              "6 = %s (MSAA off, 1024 px shadows)\n",
              kVariants[0].name, kVariants[1].name, kVariants[2].name, kVariants[3].name, kVariants[4].name,
              kVariants[5].name, kVariants[6].name);
  for (int w : {640, 1280}) {
    const auto base = g_fps.find("mujoco-record/" + std::to_string(w));
    if (base == g_fps.end()) continue;
    std::printf("%4d px wide: mujoco-record %.2f fps (%lld frames)\n", w, base->second,
                static_cast<long long>(g_frames[w]));
    for (const auto& v : kVariants) {
      const auto it = g_fps.find(std::string(v.name) + "/" + std::to_string(w));
      if (it == g_fps.end()) continue;
      std::printf("      teletwin %-24s %.2f fps  ratio %.2fx (goal >= 1.5x)\n", v.name, it->second,
                  it->second / base->second);
    }
  }
  std::error_code ec;
  fs::remove_all(WorkDir(), ec);
  return 0;
}
