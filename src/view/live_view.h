#pragma once
// The live view of a running trial (`teletwin run SCENARIO --view`): a window that draws the twin
// with the same Renderer, cameras and overlays as the trial's videos (render/renderer.h,
// scenario/video_capture.h), with MuJoCo's camera controls and a status line.
//
// Threads: the window and all its GL work live in the calling (main) thread, as GLFW requires;
// the trial runs in a worker thread. ViewFeed, an observer plugin on the trial's loop, hands the
// window a snapshot (qpos, overlays, operator viewpoint, status) at the view's frame rate through
// a mailbox (latest wins); drawing never blocks the loop, which stays paced by the clock. Esc (or
// closing the window) asks the feed to end the trial: its next Update returns kStopped, so the
// trial ends the normal way (reason "stopped:view", event `view_stop`), every file written.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "plugins/overlay_source.h"
#include "render/image.h"
#include "render/overlay.h"
#include "scenario/trial.h"
#include "twin/mujoco_model.h"
#include "view/glfw_window.h"

namespace teletwin::view {

struct ViewOptions {
  int width = 1280;                 // window size, pixels
  int height = 720;
  double fps = 60;                  // snapshots per second of simulated time (= wall time, paced)
  std::string screenshot_path;      // PNG of the first frame drawn, read from the window (empty: none)
  double ready_timeout_s = 20;      // the trial waits at most this long for the window's first frame
};

// one frame's content, from the loop thread to the window
struct ViewSnapshot {
  double time_s = 0;
  std::vector<double> qpos;                          // nq
  render::OverlayList overlays;                      // the plugins' overlays, as in a video frame
  std::optional<render::CameraSpec> viewpoint;       // the operator's viewpoint (camera "operator")
  std::string status;                                // the loop's part of the status line
  bool ended = false;                                // the trial ended: last snapshot
};

// the observer plugin on the trial's loop (runs in the trial's thread)
class ViewFeed : public Plugin {
 public:
  explicit ViewFeed(const ViewOptions& options) : options_(options) {}
  // before Trial::Run, in the trial's thread: what to show (the model is copied for the window)
  void Attach(Trial& trial);
  std::string Name() const override { return "view"; }
  double PeriodS() const override { return period_s_; }
  // publishes the initial state and waits (at most ready_timeout_s) until the window drew it, so a
  // person sees the twin before the clock starts
  void Start(TickContext& ctx) override;
  PluginStatus Update(TickContext& ctx) override;
  PluginStatus AfterStep(TickContext& ctx) override;
  void End(TickContext& ctx) override;
  std::string StatusReason() const override { return stop_reason_; }

  // ---- the window's side (main thread)
  // the model copy, once Attach ran (nullptr before)
  const mjModel* Model() const { return attached_.load() ? model_.get() : nullptr; }
  // the cameras the view cycles through: "free", the model's cameras, "operator" with a viewpoint
  const std::vector<std::string>& CameraNames() const { return cameras_; }
  const std::string& ScenarioName() const { return scenario_name_; }
  // takes the latest snapshot into *out when there is a new one (swap: no copy, no allocation)
  bool TakeSnapshot(ViewSnapshot* out);
  // the window drew its first frame (releases Start)
  void FirstFrameDrawn();
  // asks the trial to end (Esc, window closed, the window failed); the first reason is kept
  void RequestStop(const std::string& reason);
  bool StopRequested() const { return stop_.load(); }

 private:
  void Publish(const mjData* d, bool ended);
  std::string StatusLine();

  ViewOptions options_;
  double period_s_ = 1.0 / 60;
  ModelPtr model_;
  std::atomic<bool> attached_{false};
  std::vector<std::string> cameras_;
  std::vector<const OverlaySource*> sources_;
  const ViewpointSource* viewpoint_ = nullptr;
  const RecordingOperator* operator_ = nullptr;
  const EventLog* events_ = nullptr;
  std::string scenario_name_;
  ViewSnapshot staging_;  // filled in the loop thread, swapped into mailbox_

  std::mutex mutex_;
  std::condition_variable cv_;
  ViewSnapshot mailbox_;
  bool fresh_ = false;
  bool first_drawn_ = false;
  std::atomic<bool> stop_{false};
  std::string stop_request_;  // under mutex_
  std::string stop_reason_;   // the loop thread's copy

  // the device's rate over the last second of wall time
  std::chrono::steady_clock::time_point rate_t0_{};
  size_t rate_n0_ = 0;
  double rate_hz_ = 0;
};

// what the view did (printed by the CLI, not written to result.json: it is wall-clock)
struct ViewStats {
  int64_t frames = 0;          // frames drawn
  double seconds = 0;          // wall time from the first to the last frame
  double fps = 0;              // frames / seconds
  std::string gl_renderer;
  std::string screenshot;      // the file written ("" when none)
  double screenshot_time_s = -1;  // the simulation time of the screenshot's frame
  int threads_reniced = 0;     // the view's threads lowered to nice +10 (the window's GL threads, the drawing thread)
  std::string Summary() const;
};

class LiveView {
 public:
  // opens the window now (before the trial is built): no display is a ViewError naming DISPLAY
  explicit LiveView(ViewOptions options);
  ~LiveView();
  ViewFeed& Feed() { return feed_; }
  // runs `trial_body` (build the trial, feed.Attach, add the feed as an observer, Run, write the
  // files) in a worker thread while this thread shows it; returns when the body returned and
  // rethrows what it threw (or the window's own error, after the trial ended and wrote its files)
  void Run(const std::function<void()>& trial_body);
  const ViewStats& Stats() const { return stats_; }

 private:
  void DrawLoop(const std::atomic<bool>& body_done);
  ViewOptions options_;
  std::unique_ptr<GlfwWindow> window_;
  ViewFeed feed_;
  ViewStats stats_;
};

}  // namespace teletwin::view
