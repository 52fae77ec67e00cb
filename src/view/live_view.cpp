#include "view/live_view.h"

#include <GLFW/glfw3.h>
#include <dirent.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <cstdio>
#include <exception>
#include <thread>

#include "render/png_writer.h"
#include "render/renderer.h"
#include "scenario/video_capture.h"

namespace teletwin::view {
namespace {

using Clock = std::chrono::steady_clock;

// the view yields to the trial: its threads (this one and the window's GL threads, llvmpipe's
// rasterisers among them) run at nice +10, so on a busy machine drawing never delays the paced
// loop (Linux: a thread's nice value is its own; raising it needs no privilege)
constexpr int kViewNice = 10;

std::set<long> Tasks() {
  std::set<long> out;
  if (DIR* d = opendir("/proc/self/task")) {
    while (const dirent* e = readdir(d))
      if (e->d_name[0] != '.') out.insert(std::strtol(e->d_name, nullptr, 10));
    closedir(d);
  }
  return out;
}

int Renice(long tid) { return setpriority(PRIO_PROCESS, static_cast<id_t>(tid), kViewNice) == 0 ? 1 : 0; }

double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// mouse and keys, as MuJoCo's `simulate` maps them: left drag rotates (shift: about the vertical),
// right drag moves (shift: horizontally), middle drag and the wheel zoom; ] and [ cycle the
// cameras; Esc ends the trial
struct Input {
  struct Move {
    mjtMouse action;
    double dx, dy;  // relative to the window's height
  };
  bool left = false, right = false, middle = false;
  double x = 0, y = 0;
  std::vector<Move> moves;
  int camera_step = 0;
  bool escape = false;
};

Input& InputOf(GLFWwindow* w) { return *static_cast<Input*>(glfwGetWindowUserPointer(w)); }

void OnKey(GLFWwindow* w, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  Input& in = InputOf(w);
  if (key == GLFW_KEY_ESCAPE) in.escape = true;
  if (key == GLFW_KEY_RIGHT_BRACKET) ++in.camera_step;
  if (key == GLFW_KEY_LEFT_BRACKET) --in.camera_step;
}

void OnButton(GLFWwindow* w, int, int, int) {
  Input& in = InputOf(w);
  in.left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  in.right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  in.middle = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  glfwGetCursorPos(w, &in.x, &in.y);
}

void OnCursor(GLFWwindow* w, double x, double y) {
  Input& in = InputOf(w);
  const double dx = x - in.x, dy = y - in.y;
  in.x = x, in.y = y;
  if (!in.left && !in.right && !in.middle) return;
  int width = 0, height = 0;
  glfwGetWindowSize(w, &width, &height);
  if (height <= 0) return;
  const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  mjtMouse action = mjMOUSE_ZOOM;
  if (in.right) action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
  else if (in.left) action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
  in.moves.push_back({action, dx / height, dy / height});
}

void OnScroll(GLFWwindow* w, double, double yoffset) { InputOf(w).moves.push_back({mjMOUSE_ZOOM, 0, -0.05 * yoffset}); }

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

// ---- the loop's side

void ViewFeed::Attach(Trial& trial) {
  const mjModel* m = trial.Model();
  model_.reset(mj_copyModel(nullptr, m));
  if (!model_) throw ViewError("live view: mj_copyModel failed (out of memory?)");
  const double dt = trial.Config().timestep_s;
  const double ticks = std::max(1.0, std::round(1.0 / (options_.fps * dt)));
  period_s_ = ticks * dt;
  const std::vector<Plugin*> plugins = trial.Plugins();
  sources_ = OverlaySources(plugins);
  viewpoint_ = FirstViewpointSource(plugins);
  operator_ = trial.Operator();
  events_ = &trial.Events();
  scenario_name_ = trial.Config().name;
  cameras_ = {"free"};
  for (int i = 0; i < m->ncam; ++i)
    if (const char* name = mj_id2name(m, mjOBJ_CAMERA, i)) cameras_.push_back(name);
  if (viewpoint_) cameras_.push_back("operator");
  staging_.qpos.reserve(m->nq);
  mailbox_.qpos.reserve(m->nq);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    attached_ = true;
  }
  cv_.notify_all();
  glfwPostEmptyEvent();
}

std::string ViewFeed::StatusLine() {
  std::string s = "t " + Fixed(staging_.time_s, 2) + " s";
  if (!operator_) return s;
  // the device's rate: distinct frames it handed out per second of wall time, over >= 1 s
  const auto now = Clock::now();
  const size_t n = operator_->Frames().size();
  const double span = std::chrono::duration<double>(now - rate_t0_).count();
  if (rate_t0_ == Clock::time_point{}) {
    rate_t0_ = now, rate_n0_ = n;
  } else if (span >= 1.0) {
    rate_hz_ = static_cast<double>(n - rate_n0_) / span;
    rate_t0_ = now, rate_n0_ = n;
  }
  s += "   operator " + operator_->Name() + ": " + Fixed(rate_hz_, 0) + " Hz";
  const double age = operator_->SampleAgeS();
  s += std::isfinite(age) ? ", age " + Fixed(age * 1e3, 1) + " ms" : ", no sample yet";
  s += std::string(", ") + ToString(operator_->LastStatus());
  return s;
}

void ViewFeed::Publish(const mjData* d, bool ended) {
  staging_.time_s = d->time;
  staging_.qpos.assign(d->qpos, d->qpos + model_->nq);
  CollectFrameOverlays(sources_, scenario_name_, events_, &staging_.overlays);
  staging_.viewpoint = viewpoint_ ? viewpoint_->OperatorViewpoint() : std::nullopt;
  staging_.status = StatusLine();
  staging_.ended = ended;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::swap(mailbox_, staging_);
    fresh_ = true;
  }
  // no glfwPostEmptyEvent here: it takes Xlib's display lock, which the drawing thread (at a
  // lower priority) holds while it swaps, so the paced loop would wait on it; the window polls
  // at its frame rate instead
}

void ViewFeed::Start(TickContext& ctx) {
  Publish(ctx.d, false);
  // the clock starts when the person sees the twin (bounded: a window that draws nothing stops it)
  std::unique_lock<std::mutex> lock(mutex_);
  const bool drawn = cv_.wait_for(lock, std::chrono::duration<double>(options_.ready_timeout_s),
                                  [&] { return first_drawn_ || stop_.load(); });
  if (!drawn) {
    stop_request_ = "the live view drew no frame within " + Fixed(options_.ready_timeout_s, 0) + " s";
    stop_ = true;
  }
}

PluginStatus ViewFeed::Update(TickContext& ctx) {
  if (!stop_.load()) return PluginStatus::kContinue;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_reason_ = stop_request_;
  }
  if (ctx.events) ctx.events->Add(ctx.time_s, "view_stop", "view", stop_reason_);
  return PluginStatus::kStopped;
}

PluginStatus ViewFeed::AfterStep(TickContext& ctx) {
  Publish(ctx.d, false);
  return PluginStatus::kContinue;
}

void ViewFeed::End(TickContext& ctx) { Publish(ctx.d, true); }

bool ViewFeed::TakeSnapshot(ViewSnapshot* out) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fresh_) return false;
  std::swap(*out, mailbox_);
  fresh_ = false;
  return true;
}

void ViewFeed::FirstFrameDrawn() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    first_drawn_ = true;
  }
  cv_.notify_all();
}

void ViewFeed::RequestStop(const std::string& reason) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_.load()) return;
    stop_request_ = reason;
    stop_ = true;
  }
  cv_.notify_all();
}

// ---- the window's side

std::string ViewStats::Summary() const {
  std::string s = "live view: " + std::to_string(frames) + " frames in " + Fixed(seconds, 1) + " s (" + Fixed(fps, 1) +
                  " fps), " + gl_renderer;
  s += "; " + std::to_string(threads_reniced) + " view threads at nice +10";
  if (!screenshot.empty()) s += "; screenshot " + screenshot + " at t=" + Fixed(screenshot_time_s, 3) + " s";
  return s;
}

LiveView::LiveView(ViewOptions options) : options_(std::move(options)), feed_(options_) {
  if (!(options_.fps >= 1 && options_.fps <= 240))
    throw ViewError("live view: fps " + std::to_string(options_.fps) + " is outside 1..240");
  WindowOptions w;
  w.width = options_.width;
  w.height = options_.height;
  w.title = "teletwin";
  const std::set<long> before = Tasks();
  window_ = std::make_unique<GlfwWindow>(w);
  stats_.gl_renderer = window_->info().renderer;
  // the threads the window's GL made (the trial's thread does not exist yet)
  for (long tid : Tasks())
    if (!before.count(tid)) stats_.threads_reniced += Renice(tid);
}

LiveView::~LiveView() = default;

void LiveView::Run(const std::function<void()>& trial_body) {
  std::atomic<bool> done{false};
  std::exception_ptr body_error, view_error;
  std::thread worker([&] {
    try {
      trial_body();
    } catch (...) {
      body_error = std::current_exception();
    }
    done = true;
    glfwPostEmptyEvent();
  });
  // this thread draws; the trial's thread, made above, keeps its priority
  stats_.threads_reniced += Renice(syscall(SYS_gettid));
  try {
    DrawLoop(done);
  } catch (const std::exception& e) {
    view_error = std::current_exception();
    feed_.RequestStop(std::string("the live view failed: ") + e.what());
  }
  worker.join();
  if (body_error) std::rethrow_exception(body_error);
  if (view_error) std::rethrow_exception(view_error);
}

void LiveView::DrawLoop(const std::atomic<bool>& done) {
  Input input;
  GLFWwindow* w = window_->Handle();
  glfwSetWindowUserPointer(w, &input);
  glfwSetKeyCallback(w, OnKey);
  glfwSetMouseButtonCallback(w, OnButton);
  glfwSetCursorPosCallback(w, OnCursor);
  glfwSetScrollCallback(w, OnScroll);
  const auto handle_stop_keys = [&] {
    if (input.escape) feed_.RequestStop("Esc pressed in the live view");
    if (window_->CloseRequested()) feed_.RequestStop("the live view's window was closed");
  };
  // the trial is being built in the worker: wait for its model (or its end, e.g. a bad scenario)
  while (!done.load() && !feed_.Model()) {
    window_->PollEvents(0.05);
    handle_stop_keys();
  }
  const mjModel* m = feed_.Model();
  if (!m) return;
  const std::string title = "teletwin: " + feed_.ScenarioName();
  glfwSetWindowTitle(w, title.c_str());

  render::RenderOptions ro;
  ro.width = options_.width;
  ro.height = options_.height;
  ro.multisamples = 0;     // the window's own framebuffer draws (see WindowOptions::samples)
  ro.shadow_size = 1024;   // as a video's `quality: fast` (docs/RENDERING.md)
  ro.make_context = LendContext(*window_);
  render::Renderer renderer(m, ro);
  DataPtr scratch = MakeData(m);
  mjvCamera free_camera;
  mjv_defaultFreeCamera(m, &free_camera);
  const std::vector<std::string>& cameras = feed_.CameraNames();
  int camera = 0, titled_camera = 0;

  ViewSnapshot snap;
  bool have = false, dirty = false, drawn_once = false;
  const double frame_s = 1.0 / options_.fps;
  Clock::time_point first_frame{}, last_draw{};
  // the view's own frame rate over the last second, for the status line
  Clock::time_point fps_t0 = Clock::now();
  int64_t fps_n0 = 0;
  double fps_now = 0;
  while (!done.load()) {
    // the loop does not wake the window (ViewFeed::Publish): it looks for a snapshot every frame
    const double wait = drawn_once ? std::clamp(frame_s - SecondsSince(last_draw), 0.001, frame_s) : 0.005;
    window_->PollEvents(wait);
    handle_stop_keys();
    if (input.camera_step != 0) {
      const int n = static_cast<int>(cameras.size());
      camera = ((camera + input.camera_step) % n + n) % n;
      input.camera_step = 0;
      dirty = true;
    }
    if (!input.moves.empty()) {
      // a drag on another camera takes the free camera
      if (drawn_once) {
        if (camera != 0) camera = 0;
        for (const Input::Move& mv : input.moves)
          mjv_moveCamera(m, mv.action, mv.dx, mv.dy, &renderer.scene(), &free_camera);
        dirty = true;
      }
      input.moves.clear();
    }
    if (camera != titled_camera) {
      glfwSetWindowTitle(w, (title + " (camera " + cameras[camera] + ")").c_str());
      titled_camera = camera;
    }
    if (feed_.TakeSnapshot(&snap)) have = dirty = true;
    if (!have || !dirty || (drawn_once && SecondsSince(last_draw) < frame_s)) continue;

    // the frame's state from qpos alone, as a video frame is drawn
    std::copy(snap.qpos.begin(), snap.qpos.end(), scratch->qpos);
    scratch->time = snap.time_s;
    mj_fwdPosition(m, scratch.get());
    render::CameraSpec spec;
    if (cameras[camera] == "free")
      spec = render::CameraSpec::Free(Vec3(free_camera.lookat[0], free_camera.lookat[1], free_camera.lookat[2]),
                                      free_camera.distance, free_camera.azimuth * kDegToRad,
                                      free_camera.elevation * kDegToRad);
    else
      spec = ResolveCamera(cameras[camera], snap.viewpoint);
    snap.overlays.texts.push_back({render::OverlayText::Corner::kBottomLeft,
                                   snap.status + "   camera " + cameras[camera] + " ([ ])   " + Fixed(fps_now, 0) +
                                       " fps   Esc ends the trial",
                                   {}});
    const mjrRect viewport = window_->Viewport();
    renderer.Draw(*scratch, spec, snap.overlays, viewport);
    snap.overlays.texts.pop_back();
    if (!drawn_once && !options_.screenshot_path.empty()) {
      // the window's own framebuffer (its back buffer, before the swap)
      render::Image shot;
      renderer.ReadPixels(viewport, &shot);
      render::WritePng(options_.screenshot_path, shot);
      stats_.screenshot = options_.screenshot_path;
      stats_.screenshot_time_s = snap.time_s;
    }
    window_->SwapBuffers();
    last_draw = Clock::now();
    if (!drawn_once) {
      first_frame = last_draw;
      drawn_once = true;
      feed_.FirstFrameDrawn();
    }
    ++stats_.frames;
    dirty = false;
    if (const double span = SecondsSince(fps_t0); span >= 1.0) {
      fps_now = static_cast<double>(stats_.frames - fps_n0) / span;
      fps_t0 = Clock::now(), fps_n0 = stats_.frames;
    }
  }
  stats_.seconds = std::chrono::duration<double>(last_draw - first_frame).count();
  stats_.fps = stats_.frames > 1 && stats_.seconds > 0 ? static_cast<double>(stats_.frames - 1) / stats_.seconds : 0;
}

}  // namespace teletwin::view
