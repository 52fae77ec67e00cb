#pragma once
// The high-level API the CLI uses (`teletwin run --video`, `teletwin render`): a trial video
// captured from the simulation loop at a fixed frame rate in simulation time, rendered in the
// calling thread and encoded on a second thread.

#include <cstdint>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "core/camera_spec.h"
#include "render/frame_scheduler.h"
#include "render/overlay.h"
#include "render/renderer.h"
#include "render/video_encoder.h"

namespace teletwin::render {

// what to record
struct VideoOptions {
  std::string path;                          // output .mp4
  int width = 640;                           // pixels, even
  int height = 480;                          // pixels, even
  int fps = 30;                              // frames per simulated second
  CameraSpec camera = CameraSpec::ModelDefault();
  bool shadows = true;                       // mjRND_SHADOW
  bool reflections = true;                   // mjRND_REFLECTION
  int multisamples = -1;                     // -1: the model's offsamples
  int shadow_size = -1;                      // shadow map pixels; -1: the model's shadowsize
  bool time_stamp = true;                    // "t = 1.234 s" in the top-left corner
  int crf = 23;                              // x264 quality
  std::string preset = "veryfast";           // x264 preset
  // encode on a second thread; off by default because on 2 cores the encoder thread steals CPU
  // from llvmpipe's rasteriser threads and was slower (bench_render_fps, docs/RENDERING.md)
  bool pipelined = false;
};

// what a result file records about a video
struct RenderInfo {
  std::string path;
  int width = 0;                  // pixels
  int height = 0;                 // pixels
  int fps = 0;                    // frames per second
  int64_t frames = 0;             // frames written so far
  int64_t renders = 0;            // images rendered (a frame repeated on one tick renders once)
  int64_t overlay_geoms_dropped = 0;  // overlay geoms that did not fit into the scene
  std::string encoder;            // e.g. "libx264 crf 23 veryfast yuv420p"
  GlInfo gl;                      // the OpenGL implementation that drew the frames
  bool closed = false;
};

// records one trial; construct after the model is loaded, call MaybeCapture after every physics
// tick (and once for the initial state), Close at the end
class TrialVideo {
 public:
  // creates the renderer and opens the encoder; throws RenderError naming the file / option
  TrialVideo(const mjModel* m, const VideoOptions& options);
  ~TrialVideo();
  TrialVideo(const TrialVideo&) = delete;
  TrialVideo& operator=(const TrialVideo&) = delete;

  // renders and queues the frames due at sim_time_s (see frame_scheduler.h for the rule);
  // returns how many frames were written (0 on most ticks)
  int MaybeCapture(const mjData& d, double sim_time_s, const OverlayList& overlays = {});
  // the camera of the next frames (e.g. the operator's moving viewpoint)
  void SetCamera(const CameraSpec& camera) { options_.camera = camera; }
  // whether a frame is due at sim_time_s (lets the caller skip preparing overlays otherwise)
  bool FrameDue(double sim_time_s) const { return !info_.closed && scheduler_.Due(sim_time_s); }
  // figures for the result file
  RenderInfo Info() const;
  // finishes the file (atomic rename); rethrows an encoder error
  void Close();

 private:
  VideoOptions options_;
  FrameScheduler scheduler_;
  Renderer renderer_;
  std::unique_ptr<AsyncVideoEncoder> async_;
  std::unique_ptr<VideoEncoder> sync_;
  Image frame_;
  OverlayList with_stamp_;  // the caller's overlays plus the time stamp
  RenderInfo info_;
};

}  // namespace teletwin::render
