#include "render/trial_video.h"

#include <cstdio>

#include "render/render_error.h"

namespace teletwin::render {
namespace {

RenderOptions ToRenderOptions(const VideoOptions& o) {
  RenderOptions r;
  r.width = o.width;
  r.height = o.height;
  r.shadows = o.shadows;
  r.reflections = o.reflections;
  r.multisamples = o.multisamples;
  r.shadow_size = o.shadow_size;
  return r;
}

VideoEncoderOptions ToEncoderOptions(const VideoOptions& o) {
  VideoEncoderOptions e;
  e.path = o.path;
  e.width = o.width;
  e.height = o.height;
  e.fps = o.fps;
  e.crf = o.crf;
  e.preset = o.preset;
  return e;
}

}  // namespace

TrialVideo::TrialVideo(const mjModel* m, const VideoOptions& options)
    : options_(options),
      scheduler_(options.fps, m ? m->opt.timestep : 0.0),
      renderer_(m, ToRenderOptions(options)) {
  // check the camera names now rather than in the loop
  if (options.camera.kind == CameraSpec::Kind::kFixed &&
      mj_name2id(m, mjOBJ_CAMERA, options.camera.name.c_str()) < 0) {
    throw RenderError("video '" + options.path + "': the model has no camera named '" +
                      options.camera.name + "'");
  }
  if (options.camera.kind == CameraSpec::Kind::kTracking &&
      mj_name2id(m, mjOBJ_BODY, options.camera.name.c_str()) < 0) {
    throw RenderError("video '" + options.path + "': the model has no body named '" +
                      options.camera.name + "' to track");
  }
  const VideoEncoderOptions enc = ToEncoderOptions(options);
  if (options.pipelined) {
    async_ = std::make_unique<AsyncVideoEncoder>(enc);
  } else {
    sync_ = std::make_unique<VideoEncoder>(enc);
  }
  frame_.Resize(options.width, options.height);
  info_.path = options.path;
  info_.width = options.width;
  info_.height = options.height;
  info_.fps = options.fps;
  info_.encoder = "libx264 crf " + std::to_string(options.crf) + " " + options.preset + " yuv420p";
  info_.gl = renderer_.gl_info();
}

TrialVideo::~TrialVideo() = default;

int TrialVideo::MaybeCapture(const mjData& d, double sim_time_s, const OverlayList& overlays) {
  if (info_.closed) return 0;
  const int due = scheduler_.FramesDue(sim_time_s);
  if (due == 0) return 0;
  const OverlayList* list = &overlays;
  if (options_.time_stamp) {
    // copy into a member list so its capacity is reused from frame to frame
    with_stamp_ = overlays;
    char stamp[64];
    std::snprintf(stamp, sizeof(stamp), "t = %.3f s", sim_time_s);
    with_stamp_.texts.push_back({OverlayText::Corner::kTopLeft, stamp, {}});
    list = &with_stamp_;
  }
  info_.overlay_geoms_dropped += renderer_.Render(d, options_.camera, *list, &frame_);
  ++info_.renders;
  if (async_) {
    async_->Push(frame_, due);
  } else {
    for (int i = 0; i < due; ++i) sync_->Push(frame_);
  }
  info_.frames += due;
  return due;
}

RenderInfo TrialVideo::Info() const { return info_; }

void TrialVideo::Close() {
  if (info_.closed) return;
  info_.closed = true;
  if (async_) async_->Close();
  if (sync_) sync_->Close();
}

}  // namespace teletwin::render
