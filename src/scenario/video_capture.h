#pragma once
// Videos and stills of a trial, taken at simulation times (render/frame_scheduler.h), never at
// wall-clock times. The same FrameRenderer draws a live trial (VideoCapture, an observer on the
// loop) and a recorded one (`teletwin render`): both render from qpos alone on a scratch mjData,
// with the overlays the plugins produced at that frame, so a re-render is frame for frame the
// same video. Live runs log each frame's overlays and operator viewpoint (overlays.jsonl) and make
// the trajectory log hold each frame's state.

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plugins/overlay_source.h"
#include "render/renderer.h"
#include "render/trial_video.h"
#include "render/video_encoder.h"
#include "scenario/scenario.h"
#include "scenario/trajectory_log.h"
#include "twin/mujoco_model.h"

namespace teletwin {

// a still image at a simulation time

// the file a camera's video or still goes to: `path` for the first camera, path's stem + _camera
// for the others (e.g. trial.mp4, trial_top.mp4)
std::string CameraFilePath(const std::string& path, const std::string& camera, bool first);

class FrameRenderer {
 public:
  // checks camera names against the model; throws ConfigError naming the camera. video_path may be
  // empty (stills only).
  FrameRenderer(const mjModel* m, VideoSettings settings, std::string video_path, std::vector<StillRequest> stills);
  ~FrameRenderer();
  // true when a video frame or a still is due at simulation time t_s
  bool Due(double t_s) const;
  // renders what is due at t_s from qpos (nq); `viewpoint` is the operator camera for this frame
  void Capture(const double* qpos, double t_s, const render::OverlayList& overlays,
               const std::optional<render::CameraSpec>& viewpoint);
  // finishes the videos (atomic rename)
  void Close();
  // the stills whose time never came
  std::vector<StillRequest> Missed() const;
  // videos, stills, GL renderer and version, encoder (for result.json)
  nlohmann::json Info() const;
  const VideoSettings& Settings() const { return settings_; }

 private:
  render::CameraSpec Resolve(const std::string& camera, const std::optional<render::CameraSpec>& viewpoint) const;
  render::RenderOptions Options() const;
  const mjModel* m_;
  VideoSettings settings_;
  std::string video_path_;
  std::vector<StillRequest> stills_;
  std::vector<bool> still_done_;
  DataPtr scratch_;
  std::vector<std::unique_ptr<render::TrialVideo>> videos_;  // one per camera (empty: stills only)
  std::unique_ptr<render::Renderer> still_renderer_;
  std::vector<std::string> still_files_;
  std::string gl_renderer_, gl_version_;
};

// the live capture: an observer plugin on the trial's loop
class VideoCapture : public Plugin {
 public:
  VideoCapture(const mjModel* m, VideoSettings settings, std::string video_path, std::vector<StillRequest> stills,
               std::vector<const OverlaySource*> sources, const ViewpointSource* viewpoint, TrajectoryRecorder* recorder,
               std::string scenario_name, const EventLog* events = nullptr);
  std::string Name() const override { return "video"; }
  double PeriodS() const override { return 0; }
  void Start(TickContext& ctx) override { CaptureIfDue(ctx.d); }
  PluginStatus Update(TickContext&) override { return PluginStatus::kContinue; }
  PluginStatus AfterStep(TickContext& ctx) override {
    CaptureIfDue(ctx.d);
    return PluginStatus::kContinue;
  }
  void End(TickContext& ctx) override;
  // overlays.jsonl: one JSON object per captured tick: t, overlays, viewpoint (if any)
  std::string OverlayLog() const;
  nlohmann::json Info() const { return frames_.Info(); }
  // why rendering stopped during the trial ("" when it did not)
  const std::string& Error() const { return error_; }
  std::vector<StillRequest> MissedStills() const { return frames_.Missed(); }

 private:
  void CaptureIfDue(const mjData* d);
  FrameRenderer frames_;
  std::vector<const OverlaySource*> sources_;
  const ViewpointSource* viewpoint_;
  TrajectoryRecorder* recorder_;
  std::string scenario_name_;
  const EventLog* events_;
  render::OverlayList overlays_;
  std::string log_;
  std::string error_;
};

// what a frame of a trial shows beside the scene, the same in a video and in the live view
// (src/view/): the plugins' overlays, the scenario's name (top right) and the latest safety stop
// or refused command the robot end recorded (bottom right); *out is cleared first
void CollectFrameOverlays(const std::vector<const OverlaySource*>& sources, const std::string& scenario_name,
                          const EventLog* events, render::OverlayList* out);
// the renderer options of a trial's video settings (size; `quality: fast` turns MSAA off and
// shadow maps to 1024 px)
render::RenderOptions RenderOptionsFor(const VideoSettings& settings);
// a camera name of `video.cameras` (default, operator, track:BODY, a model camera) as a camera;
// "operator" without a viewpoint is the model's default view
render::CameraSpec ResolveCamera(const std::string& camera, const std::optional<render::CameraSpec>& viewpoint);

// the operator viewpoint sources and overlay sources among a trial's plugins
std::vector<const OverlaySource*> OverlaySources(const std::vector<Plugin*>& plugins);
const ViewpointSource* FirstViewpointSource(const std::vector<Plugin*>& plugins);

// the video settings a run recorded in its result.json (`render`: cameras, size, fps, quality)
// into s; false when there is no such file or it has no `render`. Every field is checked (type
// and range, the limits of render/video_encoder.h); throws std::runtime_error naming file and key.
inline constexpr uintmax_t kMaxResultJsonBytes = 256u << 20;
bool ReadRecordedVideoSettings(const std::string& result_json, VideoSettings& s);

// one frame of overlays.jsonl
struct OverlayEntry {
  double time_s = 0;
  render::OverlayList overlays;
  std::optional<render::CameraSpec> viewpoint;
};
inline constexpr size_t kMaxOverlayLineBytes = 16u << 20;
inline constexpr size_t kMaxOverlayLines = 10'000'000;
// the overlays.jsonl reader's limits (the constants above unless a test lowers them)
struct OverlayReadLimits {
  size_t lines = kMaxOverlayLines;
  size_t line_bytes = kMaxOverlayLineBytes;  // a longer line is refused before more of it is read
};
// reads overlays.jsonl strictly (every field: presence, type, range; times increasing; ghosts
// with nq positions); throws std::runtime_error naming file, line and field
std::vector<OverlayEntry> ReadOverlayLog(const std::string& path, int nq, const OverlayReadLimits& limits = {});
// the same from a stream; `path` names it in errors
std::vector<OverlayEntry> ReadOverlayLog(std::istream& in, const std::string& path, int nq, const OverlayReadLimits& limits = {});

// re-renders a recorded trial: DIR/trajectory.csv (+ overlays.jsonl beside it) into videos/stills;
// returns the renderer's info. The log's columns must be its model's, every still within the log.
nlohmann::json RenderTrajectory(const std::string& trajectory_csv, const VideoSettings& settings,
                                const std::string& video_path, const std::vector<StillRequest>& stills);

}  // namespace teletwin
