// The OpenXR driver through Debian's loader against the tests' minimal runtime (registered with
// XR_RUNTIME_JSON): instance, headless session (preferred where offered), the Vive profile's
// actions, poses and inputs into the frame; a stopped session is a fault; a missing runtime is an
// error naming XR_RUNTIME_JSON. A runtime without headless gets a session with OpenGL graphics,
// run under a private Xvfb: the frame loop advances on the driver's thread while Read stays
// short, the images carry the clear colour, the poses arrive, and the session ends the way the
// spec says (xrRequestExitSession, STOPPING, xrEndSession); without DISPLAY, or with neither
// extension offered, a clear error.

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <optional>

#include "common/xvfb.h"
#include "devices/drivers/openxr_device.h"
#include "scenario/scenario.h"
#include "scenario/trial.h"
#include "tests/devices/device_test_support.h"
#include "tests/devices/xr_runtime/test_runtime.h"

namespace teletwin {
namespace {

using test::TempDir;
using test::WaitFor;

// XR_RUNTIME_JSON pointing at a manifest in the test's folder
std::string Manifest(const TempDir& dir, const std::string& library) {
  const std::string p = dir / "runtime.json";
  std::ofstream(p) << R"({"file_format_version": "1.0.0", "runtime": {"library_path": ")" << library << R"("}})";
  return p;
}

// the test runtime's controls, through dlopen of the library the loader opens
struct Runtime {
  void* lib = dlopen(TELETWIN_TEST_XR_RUNTIME, RTLD_NOW);
  TeletwinXrTestOffer offer = Sym<TeletwinXrTestOffer>("teletwin_xr_test_offer");
  TeletwinXrTestSetFramePeriod set_frame_period = Sym<TeletwinXrTestSetFramePeriod>("teletwin_xr_test_set_frame_period");
  TeletwinXrTestGetStats get_stats = Sym<TeletwinXrTestGetStats>("teletwin_xr_test_stats");
  TeletwinXrTestIgnoreExit ignore_exit = Sym<TeletwinXrTestIgnoreExit>("teletwin_xr_test_ignore_exit");
  void (*set_grip)(int, const float*, const float*, int) = Sym<void (*)(int, const float*, const float*, int)>("teletwin_xr_test_set_grip");
  void (*set_head)(const float*) = Sym<void (*)(const float*)>("teletwin_xr_test_set_head");
  ~Runtime() {
    if (lib) dlclose(lib);
  }
  bool Ok() const { return lib && offer && set_frame_period && get_stats && ignore_exit && set_grip && set_head; }
  TeletwinXrTestStats Stats() const {
    TeletwinXrTestStats st{};
    get_stats(&st);
    return st;
  }
  template <typename F>
  F Sym(const char* name) const {
    return lib ? reinterpret_cast<F>(dlsym(lib, name)) : nullptr;
  }
};

// DISPLAY set (or unset) for one test, restored after
class DisplayEnv {
 public:
  explicit DisplayEnv(const std::optional<std::string>& value) {
    if (const char* d = std::getenv("DISPLAY")) saved_ = d;
    if (value) setenv("DISPLAY", value->c_str(), 1);
    else unsetenv("DISPLAY");
  }
  ~DisplayEnv() {
    if (saved_) setenv("DISPLAY", saved_->c_str(), 1);
    else unsetenv("DISPLAY");
  }

 private:
  std::optional<std::string> saved_;
};

// the message of the error constructing the driver throws ("" if it does not throw)
std::string OpenError(const OpenXrConfig& c) {
  try {
    OpenXrDevice d(c, nullptr);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// the test runtime registered with XR_RUNTIME_JSON, offering what the test chooses
struct RegisteredRuntime {
  TempDir dir;
  Runtime rt;
  RegisteredRuntime(int headless, int opengl) {
    setenv("XR_RUNTIME_JSON", Manifest(dir, TELETWIN_TEST_XR_RUNTIME).c_str(), 1);
    if (rt.Ok()) rt.offer(headless, opengl);
  }
};
// and a private Xvfb as DISPLAY, for a session with graphics
struct RuntimeOnXvfb {
  test::Xvfb x{TELETWIN_XVFB};
  DisplayEnv display{x.Display()};
  RegisteredRuntime registered{0, 1};
  Runtime& rt = registered.rt;
};

TEST(OpenXr, ViveControllersAndHeadsetThroughTheLoader) {
  ASSERT_TRUE(OpenXrAvailable()) << "built without the OpenXR loader (deps: libopenxr-dev)";
  TempDir dir;
  setenv("XR_RUNTIME_JSON", Manifest(dir, TELETWIN_TEST_XR_RUNTIME).c_str(), 1);
  // the runtime the loader opens is this library: its controls are reached through dlopen
  void* rt = dlopen(TELETWIN_TEST_XR_RUNTIME, RTLD_NOW);
  ASSERT_NE(rt, nullptr) << dlerror();
  auto set_grip = reinterpret_cast<void (*)(int, const float*, const float*, int)>(dlsym(rt, "teletwin_xr_test_set_grip"));
  auto set_head = reinterpret_cast<void (*)(const float*)>(dlsym(rt, "teletwin_xr_test_set_head"));
  auto set_inputs = reinterpret_cast<void (*)(int, float, float, float, int, int, int)>(dlsym(rt, "teletwin_xr_test_set_inputs"));
  auto stop = reinterpret_cast<void (*)()>(dlsym(rt, "teletwin_xr_test_stop"));
  ASSERT_TRUE(set_grip && set_head && set_inputs && stop);
  Runtime controls;
  ASSERT_TRUE(controls.Ok());
  controls.offer(1, 1);  // both offered: headless is preferred (nothing to draw)
  const float pr[3] = {0.3f, 1.1f, -0.4f}, ql[4] = {0.70710678f, 0, 0.70710678f, 0}, pl[3] = {-0.2f, 1.0f, -0.3f}, q1[4] = {1, 0, 0, 0};
  const float ph[3] = {0, 1.7f, 0};
  set_grip(1, pr, q1, 1);
  set_grip(0, pl, ql, 1);
  set_head(ph);
  set_inputs(1, 0.75f, 0.5f, -0.25f, 1, 1, 0);
  set_inputs(0, 0.0f, 0, 0, 0, 0, 1);
  EventLog events;
  OpenXrConfig c;
  c.timeout_s = 0.1;
  OpenXrDevice d(c, &events);
  EXPECT_EQ(d.RuntimeName(), "teletwin test runtime");
  EXPECT_TRUE(d.Headless());
  OperatorFrame f;
  // the session goes idle, ready (begun), synchronized, visible, focused
  ASSERT_TRUE(WaitFor(5, [&] { return d.Read(0, f) == DeviceStatus::kOk; }));
  ASSERT_TRUE(f.Valid(Tracked::kRightHand) && f.Valid(Tracked::kLeftHand) && f.Valid(Tracked::kHead));
  EXPECT_NEAR(f.Point(Tracked::kRightHand).translation().x(), 0.3, 1e-6);
  EXPECT_NEAR(f.Point(Tracked::kRightHand).translation().z(), -0.4, 1e-6);
  EXPECT_NEAR(f.Point(Tracked::kHead).translation().y(), 1.7, 1e-6);
  // the left grip turned 90 degrees about y: its x axis along -z
  EXPECT_NEAR((f.Point(Tracked::kLeftHand).linear() * Vec3::UnitX()).z(), -1.0, 1e-6);
  EXPECT_NEAR(f.trigger_right, 0.75, 1e-6);
  EXPECT_EQ(f.trigger_left, 0.0);
  EXPECT_NEAR(f.axes[0], 0.5, 1e-6);
  EXPECT_NEAR(f.axes[1], -0.25, 1e-6);
  EXPECT_TRUE(f.buttons & kButtonRightMenu);
  EXPECT_FALSE(f.buttons & kButtonLeftMenu);
  EXPECT_TRUE(f.buttons & (kButtonDevice0 << 1));  // right squeeze
  EXPECT_TRUE(f.buttons & (kButtonDevice0 << 2));  // left trackpad click
  // a controller that loses tracking is invalid in the frame
  set_grip(0, pl, ql, 0);
  ASSERT_EQ(d.Read(0, f), DeviceStatus::kOk);
  EXPECT_FALSE(f.Valid(Tracked::kLeftHand));
  EXPECT_TRUE(f.Valid(Tracked::kRightHand));
  // the runtime stops the session: after the timeout a fault
  stop();
  ASSERT_TRUE(WaitFor(5, [&] { return d.Read(0, f) == DeviceStatus::kFault; }));
  EXPECT_GE(events.Count("device_lost"), 1u);
  EXPECT_EQ(events.Count("device_timeout"), 1u);
  EXPECT_EQ(d.FramesSubmitted(), 0u);
  const TeletwinXrTestStats st = controls.Stats();
  EXPECT_EQ(st.requirements_calls, 0);
  EXPECT_EQ(st.gl_sessions, 0);
  EXPECT_EQ(st.errors, 0) << st.first_error;
  dlclose(rt);
}

// a runtime like SteamVR or Monado with its compositor: no XR_MND_headless, OpenGL offered
TEST(OpenXr, AGraphicsSessionRunsItsFrameLoopOnItsOwnThread) {
  ASSERT_TRUE(OpenXrAvailable());
  RuntimeOnXvfb setup;
  ASSERT_FALSE(setup.x.Display().empty()) << "Xvfb did not start";
  ASSERT_TRUE(setup.rt.Ok());
  Runtime& rt = setup.rt;
  // a slow display (20 Hz): a Read that waited on the frame loop would take tens of ms
  constexpr double kFramePeriodS = 0.05;
  // a Read that waited for the frame loop would wait half a period on average; a loaded machine
  // may deschedule a few reads for longer, so the bound is on the 90th percentile
  constexpr double kReadP90BoundS = 0.01;
  rt.set_frame_period(kFramePeriodS);
  const float pr[3] = {0.3f, 1.1f, -0.4f}, q1[4] = {1, 0, 0, 0}, ph[3] = {0.1f, 1.6f, 0.2f};
  rt.set_grip(1, pr, q1, 1);
  rt.set_grip(0, pr, q1, 1);
  rt.set_head(ph);
  EventLog events;
  OpenXrConfig c;
  c.timeout_s = 0.5;
  auto device = std::make_unique<OpenXrDevice>(c, &events);
  OpenXrDevice& d = *device;
  EXPECT_FALSE(d.Headless());
  EXPECT_FALSE(d.GlDescription().empty());
  // focused only once frames are submitted (as a compositor does): the poses then arrive
  OperatorFrame f;
  ASSERT_TRUE(WaitFor(5, [&] { return d.Read(0, f) == DeviceStatus::kOk; })) << rt.Stats().first_error;
  ASSERT_TRUE(f.Valid(Tracked::kRightHand) && f.Valid(Tracked::kHead));
  EXPECT_NEAR(f.Point(Tracked::kRightHand).translation().x(), 0.3, 1e-6);
  EXPECT_NEAR(f.Point(Tracked::kHead).translation().y(), 1.6, 1e-6);
  // the frame loop advances while Read stays short
  const uint64_t f0 = d.FramesSubmitted();
  std::vector<double> read_s;
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 0.5 && read_s.size() < 100000) {
    const auto r0 = std::chrono::steady_clock::now();
    EXPECT_EQ(d.Read(0, f), DeviceStatus::kOk);
    read_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count());
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_GE(read_s.size(), 20u);
  std::sort(read_s.begin(), read_s.end());
  const double p90_s = read_s[read_s.size() * 9 / 10];
  EXPECT_LT(p90_s, kReadP90BoundS) << read_s.size() << " reads, longest " << read_s.back() << " s";
  RecordProperty("read_p90_us", static_cast<int>(p90_s * 1e6));
  RecordProperty("read_max_us", static_cast<int>(read_s.back() * 1e6));
  RecordProperty("reads", static_cast<int>(read_s.size()));
  RecordProperty("gl", d.GlDescription());
  ASSERT_TRUE(WaitFor(5, [&] { return d.FramesSubmitted() >= f0 + 5; })) << d.FramesSubmitted() << " frames";
  std::map<std::string, double> m;
  d.ReportMetrics(m);
  EXPECT_GE(m["operator.frames"], 5.0);
  EXPECT_EQ(m["operator.frame_errors"], 0.0);
  const TeletwinXrTestStats running = rt.Stats();
  EXPECT_EQ(running.requirements_calls, 1);
  EXPECT_EQ(running.gl_sessions, 1);
  EXPECT_GE(running.layers, 5);
  EXPECT_EQ(running.swapchains_live, 2);  // one per eye
  // the images carry the clear colour (RGBA8 of kOpenXrClearRgba, rounded)
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(running.pixel[i], std::lround(kOpenXrClearRgba[i] * 255), 1) << "channel " << i;
  // the end of the trial: the session ends
  const auto e0 = std::chrono::steady_clock::now();
  device.reset();
  const double end_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - e0).count();
  EXPECT_LT(end_s, kOpenXrExitWaitS);  // the runtime said STOPPING: no wait for the deadline
  const TeletwinXrTestStats st = rt.Stats();
  EXPECT_EQ(st.exit_requests, 1);
  EXPECT_EQ(st.ended_at_stopping, 1);
  EXPECT_EQ(st.sessions_destroyed, 1);
  EXPECT_EQ(st.swapchains_live, 0);
  EXPECT_EQ(st.errors, 0) << st.first_error;
  EXPECT_EQ(events.Count("device_lost"), 0u);
}

// seed 003's pick and place with a person at a Vive through a runtime that needs graphics: the
// scenario as CI runs it, its operator map replaced by the driver (`--set 'operator={driver:
// openxr}'`: a scenario names a model or a driver, not both), one second paced
TEST(OpenXr, Seed003RunsWithAGraphicsSession) {
  RuntimeOnXvfb setup;
  ASSERT_FALSE(setup.x.Display().empty()) << "Xvfb did not start";
  ASSERT_TRUE(setup.rt.Ok());
  unsetenv("TELETWIN_DATA_DIR");
  const float pr[3] = {0.3f, 1.1f, -0.4f}, q1[4] = {1, 0, 0, 0};
  setup.rt.set_grip(1, pr, q1, 1);
  setup.rt.set_grip(0, pr, q1, 1);
  const ScenarioConfig s = LoadScenario(DataPath("scenarios/vr_pick_place_a.yaml"),
                                        {"duration_s=1.0", "operator={driver: openxr}", "expect_termination=any"});
  TrialResult r;
  {
    Trial trial(s);
    r = trial.Run();
  }
  // the whole second without an operator fault; the task's monitor then says its time ran out
  // (nobody carried the cube)
  EXPECT_EQ(r.outcome.reason, "failed:task") << r.outcome.detail;
  EXPECT_EQ(r.outcome.detail, "timeout");
  EXPECT_GT(r.metrics.at("operator.samples"), 0);
  // at the runtime's 90 Hz about 90 frames in the second; a loaded machine gives fewer
  EXPECT_GE(r.metrics.at("operator.frames"), 10);
  RecordProperty("frames", static_cast<int>(r.metrics.at("operator.frames")));
  RecordProperty("samples", static_cast<int>(r.metrics.at("operator.samples")));
  EXPECT_EQ(r.metrics.at("operator.frame_errors"), 0);
  const TeletwinXrTestStats st = setup.rt.Stats();
  EXPECT_EQ(st.gl_sessions, 1);
  EXPECT_EQ(st.ended_at_stopping, 1);
  EXPECT_EQ(st.sessions_destroyed, 1);
  EXPECT_EQ(st.errors, 0) << st.first_error;
}

// a runtime that never says STOPPING after xrRequestExitSession: the driver ends the session
// after kOpenXrExitWaitS anyway (the runtime refuses that, as the spec lets it) and never hangs
TEST(OpenXr, AGraphicsSessionEndsWhenTheRuntimeNeverSaysStopping) {
  RuntimeOnXvfb setup;
  ASSERT_FALSE(setup.x.Display().empty()) << "Xvfb did not start";
  ASSERT_TRUE(setup.rt.Ok());
  auto device = std::make_unique<OpenXrDevice>(OpenXrConfig{}, nullptr);
  EXPECT_GE(device->FramesSubmitted(), 1u);  // the factory returned after the first frame
  setup.rt.ignore_exit(1);
  const auto e0 = std::chrono::steady_clock::now();
  device.reset();
  const double end_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - e0).count();
  constexpr double kSlackS = 1.5;  // the frame loop's last frame and the teardown, on a loaded machine
  EXPECT_GE(end_s, kOpenXrExitWaitS);
  EXPECT_LT(end_s, kOpenXrExitWaitS + kSlackS);
  const TeletwinXrTestStats st = setup.rt.Stats();
  EXPECT_EQ(st.exit_requests, 1);
  EXPECT_EQ(st.ended_at_stopping, 0);
  EXPECT_EQ(st.sessions_destroyed, 1);
  EXPECT_EQ(st.swapchains_live, 0);
}

// the end of a trial with a headless session: asked to exit, ended at STOPPING, no graphics
TEST(OpenXr, AHeadlessSessionEndsAtStopping) {
  RegisteredRuntime registered(1, 0);
  ASSERT_TRUE(registered.rt.Ok());
  {
    OpenXrDevice d(OpenXrConfig{}, nullptr);
    EXPECT_TRUE(d.Headless());
    OperatorFrame f;
    ASSERT_TRUE(WaitFor(5, [&] { return d.Read(0, f) == DeviceStatus::kOk; }));
  }
  const TeletwinXrTestStats st = registered.rt.Stats();
  EXPECT_EQ(st.exit_requests, 1);
  EXPECT_EQ(st.ended_at_stopping, 1);
  EXPECT_EQ(st.sessions_destroyed, 1);
  EXPECT_EQ(st.frames, 0);
  EXPECT_EQ(st.errors, 0) << st.first_error;
}

TEST(OpenXr, AGraphicsSessionWithoutDisplayNamesDisplay) {
  DisplayEnv display(std::nullopt);
  RegisteredRuntime registered(0, 1);
  ASSERT_TRUE(registered.rt.Ok());
  Runtime& rt = registered.rt;
  const std::string e = OpenError(OpenXrConfig{});
  EXPECT_NE(e.find("DISPLAY is not set"), std::string::npos) << e;
  EXPECT_NE(e.find("XR_MND_headless"), std::string::npos) << e;
  EXPECT_EQ(rt.Stats().gl_sessions, 0);
}

TEST(OpenXr, ARuntimeWithNeitherHeadlessNorOpenGlIsAClearError) {
  RegisteredRuntime registered(0, 0);
  ASSERT_TRUE(registered.rt.Ok());
  Runtime& rt = registered.rt;
  const std::string e = OpenError(OpenXrConfig{});
  EXPECT_NE(e.find("neither XR_MND_headless"), std::string::npos) << e;
  EXPECT_NE(e.find("XR_KHR_opengl_enable"), std::string::npos) << e;
  EXPECT_NE(e.find("teletwin test runtime"), std::string::npos) << e;
  // refused before any session: nothing for the runtime to refuse
  EXPECT_EQ(rt.Stats().requirements_calls, 0);
  EXPECT_EQ(rt.Stats().errors, 0) << rt.Stats().first_error;
}

// an injected context whose binding misses its context handle: the runtime refuses the session
// (as real runtimes do) and the driver's error names the call
TEST(OpenXr, ABindingWithANullFieldIsRefused) {
  RuntimeOnXvfb setup;
  ASSERT_FALSE(setup.x.Display().empty()) << "Xvfb did not start";
  ASSERT_TRUE(setup.rt.Ok());
  Runtime& rt = setup.rt;
  struct NoContextHandle : XrGlContext {
    std::unique_ptr<XrGlContext> real = MakeGlxContext();
    void MakeCurrent() override { real->MakeCurrent(); }
    XrGlBinding Binding() const override {
      XrGlBinding b = real->Binding();
      b.glx_context = nullptr;
      return b;
    }
    int GlVersion() const override { return real->GlVersion(); }
    std::string Describe() const override { return real->Describe(); }
    void ClearImage(uint32_t t, int w, int h, const float c[4]) override { real->ClearImage(t, w, h, c); }
  };
  OpenXrConfig c;
  c.make_gl_context = [] { return std::make_unique<NoContextHandle>(); };
  const std::string e = OpenError(c);
  EXPECT_NE(e.find("xrCreateSession (OpenGL, Xlib binding)"), std::string::npos) << e;
  const TeletwinXrTestStats st = rt.Stats();
  EXPECT_EQ(st.requirements_calls, 1);
  EXPECT_EQ(st.gl_sessions, 0);
  EXPECT_EQ(st.errors, 1);
  EXPECT_NE(std::string(st.first_error).find("null field"), std::string::npos) << st.first_error;
}

TEST(OpenXr, AMissingRuntimeNamesXrRuntimeJson) {
  TempDir dir;
  setenv("XR_RUNTIME_JSON", (dir / "no_such_runtime.json").c_str(), 1);
  try {
    OpenXrDevice d(OpenXrConfig{}, nullptr);
    FAIL() << "created an instance without a runtime";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("XR_RUNTIME_JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace teletwin
